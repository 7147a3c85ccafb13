//! The `pontoon_layout` effect: the arc positions of the pontoons, kept symmetric about the
//! middle of the bridge, and the mass-balance prior that goes with them.
//!
//! The paper gives the pontoon positions only in its Fig. 1; the default ones of
//! `inputs/bridge.toml` were derived from a mass balance ([`crate::structure::layout`]) whose
//! slack is the rounding of the paper's Tables 2–3, about ±40 t. The effect fits the positions
//! of the pontoons of the positive half (s > 0, e.g. P5..P8); the negative half mirrors them, so
//! the layout stays symmetric and the order is kept.
//!
//! Rules (stated in the effect's description and in the model file's comments):
//! * **Ballast on a pontoon** (`on_pontoon = true`, at the same s as a pontoon in the input
//!   model, e.g. Ballast 1–8) moves with its pontoon.
//! * **Span ballast** (off-pontoon point masses at the midpoint of a span between consecutive
//!   supports End1, P1, …, P8, End2 in the input model, e.g. Ballast 9–17) stays at the midpoint
//!   of its span. Other point masses stay where they are.
//! * **Bounds and clearance.** Pontoon width along the girder w = X_P extent
//!   = `pontoon_type.drag.area[1]` / draft (22 m for the paper's pontoon: the Y_P-flow area is
//!   X_P width × draft). Two neighbouring pontoons keep a centre distance of at least
//!   2w (one width of open water between the hulls) and a pontoon centre stays at least
//!   w/2 + 1 m from an abutment. Each fitted position may move up to the midpoint towards its
//!   nominal neighbour minus w + 1 m (the innermost towards its mirror image at −s), the
//!   outermost up to the abutment minus w/2 + 1 m; so any point inside the bounds keeps the
//!   neighbours ≥ 2w + 2 m apart. [`PontoonLayout::validate`] checks any layout against the
//!   clearance rules (order, spacing ≥ 2w, abutment ≥ w/2 + 1 m) with a clear error.
//! * **Prior.** Each position ~ N(nominal, (10 m)²): about a tenth of a span, a generous
//!   reading error of a drawing; the mass balance (below) is the strong constraint.
//! * **Mass-balance prior.** A layout changes what each support carries with the girder on level
//!   rigid supports. The tables' rounding (±40 t) is carried as pseudo-residuals
//!   (End reaction − 0)/40 t and, for each pontoon pair, (carried − target)/40 t
//!   ([`mass_balance_residuals`]), added to the fit's objective ([`super::fit`]). A pontoon that
//!   carries Δm more than its target floats deeper by Δm/(ρ A_wp), A_wp = k_heave/(ρ g).
//! * **With the interaction.** The scattering interaction (`hydrodynamic_interaction`) is
//!   computed from the single pontoon's far field for the positions of the bridge being built, so
//!   every layout the fit tries gets its own (the evaluator caches analyses by their overrides,
//!   which contain the positions). With the interaction on, the vertical periods depend strongly
//!   and non-linearly on the layout (Z1 of the synthetic truth of `tests/calibrate/layout.rs`:
//!   6.21 s without, 5.70 s with interaction; at the nominal layout 6.20 / 6.36 s), and the
//!   greedy selection does not recover a synthetic truth that has both a moved layout and the
//!   interaction (it does recover the interaction with the layout as a competing candidate).

use crate::error::{Error, Result};
use crate::model::BridgeModel;
use crate::report::output::fmt_f64;
use crate::structure::Bridge;
use crate::structure::layout::support_loads;
use serde::Serialize;
use std::fmt::Write as _;

/// Rounding of the paper's Tables 2–3 carried as the σ of the mass-balance prior \[t\].
pub const MASS_BALANCE_SIGMA_T: f64 = 40.0;
/// Prior σ of each fitted pontoon position \[m\].
pub const POSITION_PRIOR_SIGMA_M: f64 = 10.0;
/// Margin added to the clearance rules \[m\].
pub const MARGIN_M: f64 = 1.0;
/// Positions closer than this are "the same" when identifying ballast \[m\].
const SAME_S: f64 = 0.05;

/// The symmetric layout of the input model and the rules that move pontoons and ballast.
#[derive(Debug, Clone, PartialEq)]
pub struct PontoonLayout {
    /// Pontoon indices (into [`BridgeModel::pontoons`]) of the positive half, in increasing s.
    pub positive: Vec<usize>,
    /// Mirror partner (index) of each pontoon of `positive`.
    pub mirror: Vec<usize>,
    /// Nominal arc positions of `positive` \[m\].
    pub nominal: Vec<f64>,
    /// Names of the pontoons of `positive`.
    pub names: Vec<String>,
    /// Arc position of the abutment End2 (End1 is at −abutment) \[m\].
    pub abutment: f64,
    /// Pontoon width along the girder (X_P extent) \[m\].
    pub width: f64,
    /// Ballast riding on a pontoon: (point-mass index, pontoon index).
    pub riders: Vec<(usize, usize)>,
    /// Span ballast: (point-mass index, span index); span k lies between support k and k + 1 of
    /// End1, the pontoons in increasing s, End2.
    pub span_ballast: Vec<(usize, usize)>,
}

impl PontoonLayout {
    /// The layout of `m`, if it is symmetric (every pontoon has a mirror partner at −s within
    /// 5 cm, none at s = 0) and has at least one pontoon on each side; otherwise `None`.
    pub fn of_model(m: &BridgeModel) -> Option<PontoonLayout> {
        let n = m.pontoons.len();
        if n < 2 || !n.is_multiple_of(2) {
            return None;
        }
        let mut positive: Vec<usize> = (0..n).filter(|&i| m.pontoons[i].s > SAME_S).collect();
        positive.sort_by(|&a, &b| m.pontoons[a].s.total_cmp(&m.pontoons[b].s));
        if 2 * positive.len() != n {
            return None;
        }
        let mut mirror = Vec::new();
        for &i in &positive {
            let j = (0..n).find(|&j| (m.pontoons[j].s + m.pontoons[i].s).abs() < SAME_S)?;
            mirror.push(j);
        }
        let abutment = 0.5 * m.girder.arc_length;
        let width = m.pontoon_type.drag.area[1] / m.pontoon_type.draft;
        // Supports in increasing s: End1, pontoons, End2.
        let mut supports: Vec<f64> = m.pontoons.iter().map(|p| p.s).collect();
        supports.sort_by(f64::total_cmp);
        supports.insert(0, -abutment);
        supports.push(abutment);
        let mut riders = Vec::new();
        let mut span_ballast = Vec::new();
        for (k, pm) in m.point_masses.iter().enumerate() {
            if pm.on_pontoon {
                if let Some(i) = (0..n).find(|&i| (m.pontoons[i].s - pm.s).abs() < SAME_S) {
                    riders.push((k, i));
                }
            } else if let Some(span) =
                (0..supports.len() - 1).find(|&j| (0.5 * (supports[j] + supports[j + 1]) - pm.s).abs() < SAME_S)
            {
                span_ballast.push((k, span));
            }
        }
        Some(PontoonLayout {
            nominal: positive.iter().map(|&i| m.pontoons[i].s).collect(),
            names: positive.iter().map(|&i| m.pontoons[i].name.clone()).collect(),
            positive,
            mirror,
            abutment,
            width,
            riders,
            span_ballast,
        })
    }

    /// Smallest centre distance between neighbouring pontoons: 2w \[m\].
    pub fn min_spacing(&self) -> f64 {
        2.0 * self.width
    }

    /// Smallest distance of a pontoon centre from an abutment: w/2 + margin \[m\].
    pub fn end_clearance(&self) -> f64 {
        0.5 * self.width + MARGIN_M
    }

    /// Bounds (lower, upper) of each fitted position \[m\] (rule in the module doc).
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        let h = 0.5 * self.min_spacing() + MARGIN_M;
        let n = self.nominal.len();
        (0..n)
            .map(|k| {
                let below = if k == 0 { 0.0 } else { 0.5 * (self.nominal[k - 1] + self.nominal[k]) };
                let above = if k + 1 == n {
                    self.abutment - self.end_clearance()
                } else {
                    0.5 * (self.nominal[k] + self.nominal[k + 1]) - h
                };
                (below + h, above)
            })
            .collect()
    }

    /// Checks a layout given by the positive-half positions `half` \[m\]: one value per pontoon
    /// of the half, increasing, the innermost ≥ w from the middle (2w from its mirror image),
    /// neighbours ≥ 2w apart and the outermost ≥ w/2 + 1 m from the abutment.
    pub fn validate(&self, half: &[f64]) -> Result<()> {
        let bad = |msg: String| Err(Error::Usage(format!("pontoon_layout: {msg}")));
        if half.len() != self.nominal.len() {
            return bad(format!("{} positions given, the layout has {} pontoon pairs", half.len(), self.nominal.len()));
        }
        if let Some(v) = half.iter().find(|v| !v.is_finite()) {
            return bad(format!("position {v} is not finite"));
        }
        let d = self.min_spacing();
        if half[0] < 0.5 * d {
            return bad(format!(
                "{} at s = {:.2} m is {:.2} m from its mirror image; at least {d:.1} m (two pontoon widths) needed",
                self.names[0],
                half[0],
                2.0 * half[0]
            ));
        }
        for k in 1..half.len() {
            let gap = half[k] - half[k - 1];
            if gap <= 0.0 {
                return bad(format!(
                    "the order of the pontoons must be kept: {} at s = {:.2} m is not beyond {} at s = {:.2} m",
                    self.names[k],
                    half[k],
                    self.names[k - 1],
                    half[k - 1]
                ));
            }
            if gap < d {
                return bad(format!(
                    "{} and {} are {gap:.2} m apart; at least {d:.1} m (two pontoon widths of {:.1} m) needed",
                    self.names[k - 1],
                    self.names[k],
                    self.width
                ));
            }
        }
        let last = half[half.len() - 1];
        let to_end = self.abutment - last;
        if to_end < self.end_clearance() {
            return bad(format!(
                "{} at s = {last:.2} m is {to_end:.2} m from the abutment at {:.1} m; at least {:.1} m (half a width + {MARGIN_M} m) needed",
                self.names[half.len() - 1],
                self.abutment,
                self.end_clearance()
            ));
        }
        Ok(())
    }

    /// Arc positions of all pontoons (model order) for the positive-half positions `half`.
    pub fn positions(&self, half: &[f64]) -> Vec<f64> {
        let n = 2 * self.positive.len();
        let mut s = vec![0.0; n];
        for (k, (&i, &j)) in self.positive.iter().zip(&self.mirror).enumerate() {
            s[i] = half[k];
            s[j] = -half[k];
        }
        s
    }

    /// Supports in increasing s (End1, pontoons, End2) for the positive-half positions `half`.
    pub fn supports(&self, half: &[f64]) -> Vec<f64> {
        let mut s = self.positions(half);
        s.sort_by(f64::total_cmp);
        s.insert(0, -self.abutment);
        s.push(self.abutment);
        s
    }

    /// Model-file overrides of the layout `half`: every pontoon's `s`, the riding ballast with
    /// its pontoon, the span ballast at the new span midpoints.
    pub fn overrides(&self, half: &[f64]) -> Vec<String> {
        let s = self.positions(half);
        let sup = self.supports(half);
        let mut out: Vec<String> =
            s.iter().enumerate().map(|(i, v)| format!("pontoons.{i}.s={}", fmt_f64(*v))).collect();
        for &(k, i) in &self.riders {
            out.push(format!("point_masses.{k}.s={}", fmt_f64(s[i])));
        }
        for &(k, span) in &self.span_ballast {
            out.push(format!("point_masses.{k}.s={}", fmt_f64(0.5 * (sup[span] + sup[span + 1]))));
        }
        out
    }
}

/// What a layout implies for the mass balance ([`support_loads`] on the built bridge).
#[derive(Debug, Clone, Serialize)]
pub struct MassBalance {
    /// Static end reaction (End1, = End2 for a symmetric model) \[t\].
    pub end_reaction_t: f64,
    /// Per pontoon pair of the positive half (name of the positive one): carried − target \[t\]
    /// (the mean of the pair).
    pub excess_t: Vec<(String, f64)>,
    /// The same as a draft difference Δm/(ρ A_wp) \[mm\] (positive: floats deeper than its
    /// design draft).
    pub draft_mm: Vec<(String, f64)>,
}

/// The mass balance of `bridge` grouped by the pontoon pairs of `layout`.
pub fn mass_balance(bridge: &Bridge, layout: &PontoonLayout) -> Result<MassBalance> {
    let loads = support_loads(bridge)?;
    let m = bridge.model();
    let n = bridge.pontoons.len();
    let end = 0.5 * (loads[0].carried + loads[n + 1].carried);
    let rho = m.environment.rho;
    let mut excess_t = Vec::new();
    let mut draft_mm = Vec::new();
    for (k, (&i, &j)) in layout.positive.iter().zip(&layout.mirror).enumerate() {
        let ex = |p: usize| loads[p + 1].carried - loads[p + 1].target;
        let e = 0.5 * (ex(i) + ex(j));
        let k_heave = m.pontoons[i].heave_stiffness.unwrap_or(m.pontoon_type.heave_stiffness);
        let a_wp = k_heave / (rho * m.environment.g);
        excess_t.push((layout.names[k].clone(), e));
        draft_mm.push((layout.names[k].clone(), 1e3 * e / (rho * a_wp)));
    }
    Ok(MassBalance { end_reaction_t: end, excess_t, draft_mm })
}

/// The mass-balance prior pseudo-residuals of `bridge`: (End reaction − 0)/40 t and, per pontoon
/// pair, (carried − target)/40 t.
pub fn mass_balance_residuals(bridge: &Bridge, layout: &PontoonLayout) -> Result<Vec<f64>> {
    let mb = mass_balance(bridge, layout)?;
    let mut r = vec![mb.end_reaction_t / MASS_BALANCE_SIGMA_T];
    r.extend(mb.excess_t.iter().map(|(_, e)| e / MASS_BALANCE_SIGMA_T));
    Ok(r)
}

/// The layout section of a calibration report.
#[derive(Debug, Clone, Serialize)]
pub struct LayoutReport {
    /// `chosen` (accepted effect) or `rejected` (the candidate's best fit, not in the model).
    pub status: String,
    /// Names of the pontoons of the positive half.
    pub names: Vec<String>,
    /// Nominal positive-half positions \[m\].
    pub nominal: Vec<f64>,
    /// Positive-half positions found \[m\].
    pub found: Vec<f64>,
    /// One-σ uncertainties of `found` \[m\] (NaN where not available, e.g. at a bound).
    pub uncertainty: Vec<f64>,
    /// All pontoon positions found, model order \[m\].
    pub all_positions: Vec<f64>,
    /// End span (abutment − outermost pontoon), nominal and found \[m\].
    pub end_span: (f64, f64),
    /// Mass balance of the nominal layout.
    pub nominal_balance: MassBalance,
    /// Mass balance of the layout found.
    pub found_balance: MassBalance,
}

impl LayoutReport {
    /// Builds the section for `found` (with its uncertainties) on the model `nominal_bridge` was
    /// built from; `found_bridge` is the bridge with the layout's overrides.
    pub fn new(
        layout: &PontoonLayout,
        status: &str,
        found: &[f64],
        uncertainty: &[f64],
        nominal_bridge: &Bridge,
        found_bridge: &Bridge,
    ) -> Result<LayoutReport> {
        let last = layout.nominal.len() - 1;
        Ok(LayoutReport {
            status: status.into(),
            names: layout.names.clone(),
            nominal: layout.nominal.clone(),
            found: found.to_vec(),
            uncertainty: uncertainty.to_vec(),
            all_positions: layout.positions(found),
            end_span: (layout.abutment - layout.nominal[last], layout.abutment - found[last]),
            nominal_balance: mass_balance(nominal_bridge, layout)?,
            found_balance: mass_balance(found_bridge, layout)?,
        })
    }

    /// The section as Markdown.
    pub fn markdown(&self) -> String {
        let mut s = String::from("## Pontoon layout\n\n");
        let what = if self.status == "chosen" {
            "The calibrated layout (effect `pontoon_layout`, accepted)"
        } else {
            "The best layout of the candidate `pontoon_layout` (rejected: not in the calibrated model)"
        };
        let _ = writeln!(
            s,
            "{what}, symmetric; uncertainties are the posterior 1σ (mirror pontoons share them). Mass balance on level rigid supports (`floatbridge layout`); the prior carries ±{MASS_BALANCE_SIGMA_T} t on the end reaction and on each pair's carried − target.\n"
        );
        let _ = writeln!(
            s,
            "| pontoon pair | nominal s [m] | found s [m] | shift [m] | carried − target, nominal → found [t] | draft difference, nominal → found [mm] |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for k in 0..self.names.len() {
            let u = self.uncertainty.get(k).copied().unwrap_or(f64::NAN);
            let unc = if u.is_finite() { format!(" ± {u:.1}") } else { String::new() };
            let _ = writeln!(
                s,
                "| {} / mirror | ±{:.1} | ±{:.1}{unc} | {:+.1} | {:+.1} → {:+.1} | {:+.0} → {:+.0} |",
                self.names[k],
                self.nominal[k],
                self.found[k],
                self.found[k] - self.nominal[k],
                self.nominal_balance.excess_t[k].1,
                self.found_balance.excess_t[k].1,
                self.nominal_balance.draft_mm[k].1,
                self.found_balance.draft_mm[k].1,
            );
        }
        let _ = writeln!(
            s,
            "\nAll positions: {} m. End spans {:.1} → {:.1} m. Static end reaction {:+.1} → {:+.1} t.\n",
            self.all_positions.iter().map(|v| format!("{v:.1}")).collect::<Vec<_>>().join(", "),
            self.end_span.0,
            self.end_span.1,
            self.nominal_balance.end_reaction_t,
            self.found_balance.end_reaction_t
        );
        s
    }
}

/// The layout section of a calibration report, when `pontoon_layout` was a candidate and was
/// chosen (positions with their posterior 1σ) or fitted/evaluated and rejected (its best fit);
/// `None` otherwise.
pub fn report_section(c: &super::report::Context) -> Result<Option<LayoutReport>> {
    let Some((e, layout)) = c.effects.iter().enumerate().find_map(|(i, e)| e.layout().map(|l| (i, l))) else {
        return Ok(None);
    };
    let sel = c.selection;
    let eff = &c.effects[e];
    let (status, found, unc) = if let Some(p) = sel.chosen.iter().find(|ch| ch.effect == e).and(sel.state[e].clone()) {
        let unc = (0..p.len())
            .map(|k| {
                let (lo, hi) = eff.params[k].internal_bounds();
                let at_bound =
                    (p[k] - lo).abs() < 1e-9 * (1.0 + lo.abs()) || (p[k] - hi).abs() < 1e-9 * (1.0 + hi.abs());
                let i = sel.free.iter().position(|f| f.effect == e && f.param == k);
                match (i, &sel.covariance) {
                    (Some(i), Some(cov)) if !at_bound => cov[(i, i)].max(0.0).sqrt(),
                    _ => f64::NAN,
                }
            })
            .collect();
        ("chosen", p, unc)
    } else if let Some(r) = sel.rejected.iter().find(|r| r.effect == e && r.params.len() == layout.nominal.len()) {
        ("rejected", r.params.clone(), vec![f64::NAN; layout.nominal.len()])
    } else {
        return Ok(None);
    };
    let nominal = Bridge::build(&c.input.setup.load(&[])?)?;
    let moved = Bridge::build(&c.input.setup.load(&eff.overrides(&found))?)?;
    LayoutReport::new(layout, status, &found, &unc, &nominal, &moved).map(Some)
}
