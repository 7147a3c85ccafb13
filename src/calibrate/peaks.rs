//! Periods read from peaks, like with like (issue 11 §2.3).
//!
//! Table 5's periods other than Y2 (a decay test) were read from peaks of test 532: the
//! vertical and torsional ones from the displacement and rotation RAOs (paper Fig. 5, "RAOs
//! based on long-crested irregular waves"), Y3 from the response spectra (§4.1). The model's
//! value of such an observation is therefore the peak of the same quantity in the same test: the
//! RAO estimate S_r(ω)/S_η(ω) for Z and RX modes, the response spectrum S_r(ω) for Y modes, summed
//! over the girder positions Pos1–Pos5 of the mode's direction (ZG, RXG, YG), the peak taken as
//! the local maximum nearest the labelled mode's damped pole within the mode's band, a factor
//! 1 + max(2ζ, [`MIN_BAND`]) in ω (at most [`WINDOW`]; parabolic refinement on the grid): a
//! maximum farther from the pole than twice its half-power half-width belongs to another mode
//! or to the wave spectrum's shape, not to this mode. Where the model's curve has no local maximum there (a
//! heavily damped mode seen only as a shoulder), the reading is the pole itself with the pole's
//! half-power width 2ζω_d, and the report says the model shows no peak.
//!
//! Identification uncertainty of a peak reading (one σ, in ω), from the peak's half-power width
//! Δω (the full width where the curve is above half its peak value; where a neighbouring peak
//! intervenes before half power is reached, twice the distance to the valley on that side) and
//! the spectral resolution δω of the measured estimate:
//!
//!   σ_ω² = (Δω/4)² + δω²/12,
//!
//! i.e. a broad peak can be placed to within about a quarter of its half-power width (half its
//! half-width: overlapping modes with 15–20 % damping shift the apparent maximum by that much),
//! and a resolution cell contributes its uniform-distribution variance. δω = 2π·[`SEGMENTS`]/T
//! for a record of duration T averaged over [`SEGMENTS`] segments (an assumption: the paper
//! does not state how its spectra were estimated). σ_T = T_peak σ_ω/ω_peak. The reading's own
//! accuracy ([`READING`] of T) is added in quadrature.
//!
//! Mirror symmetry. On a bridge whose positions come in pairs mirrored about its middle (s and
//! −s, plus any at s = 0), the summed curve splits exactly into a symmetric part, Σ S((r_s +
//! r_−s)/√2) + S(r_0), and an antisymmetric part, Σ S((r_s − r_−s)/√2), where S(r) is the
//! response spectrum of r (the cross-spectra cancel from the sum in any sea, long- or
//! short-crested). A mode whose shape at those positions is
//! symmetric or antisymmetric ([`Parity`], |p| ≥ [`PARITY_MIN`]) is read from the part of its own
//! symmetry: on a mirror-symmetric bridge a mode's resonance can only show there, and a maximum
//! in the other part belongs to another mode. In a sea from −90° a symmetric bridge has no
//! antisymmetric response, so an antisymmetric mode (Y2, Z2, RX2) shows no peak and its pole is
//! the reading; the summed curve would instead offer the nearest symmetric mode's maximum (e.g.
//! Y3's torsion inside RX2's band). A mode of mixed parity, or a layout of positions that is not
//! mirrored, is read from the whole sum.

use super::evaluate::{find_mode, modes_for_labels};
use super::measured::{Kind, Observation, parse_label};
use crate::error::{Error, Result};
use crate::frequency::response::{self, Quantity, Response, Term};
use crate::hydro::PontoonHydro;
use crate::statistics::sea_response::{self, DragOptions};
use crate::structure::Bridge;
use crate::waves::SeaState;
use std::f64::consts::TAU;

/// Segments assumed in the measured spectral estimate (Welch averaging).
pub const SEGMENTS: f64 = 16.0;
/// Relative accuracy of reading a period off a plotted peak.
pub const READING: f64 = 0.01;

/// A peak read from a curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Frequency of the maximum [rad/s].
    pub omega: f64,
    /// Its period \[s\].
    pub period: f64,
    /// Half-power width [rad/s] (see the module doc for an unresolved side).
    pub half_power_width: f64,
    /// Both half-power points found without a neighbouring peak in between.
    pub resolved: bool,
    /// A local maximum was found within [`WINDOW`] of the mode; false: the curve shows no peak
    /// there and the reading is the pole itself (width 2ζω_d of the pole).
    pub visible: bool,
    /// The symmetry part of the curve it was read from ([`Parity::Mixed`]: the whole sum).
    pub parity: Parity,
}

/// Largest ratio between a peak's frequency and the labelled mode's pole frequency.
pub const WINDOW: f64 = 1.25;

/// Smallest relative band around a pole in which its peak is looked for (the grid and the
/// wave spectrum's pull on a lightly damped mode's response-spectrum peak).
pub const MIN_BAND: f64 = 0.05;

/// Smallest |parity| for which a mode counts as symmetric or antisymmetric (module doc).
pub const PARITY_MIN: f64 = 0.9;

/// Smallest share of the whole summed curve that a symmetry part must carry at a frequency to
/// count there; below it the part is zero (a symmetric bridge in a symmetric sea leaves only
/// round-off in its antisymmetric part, whose local maxima are not peaks). 1e-6 in power is
/// 1e-3 in amplitude, far below what any record shows.
pub const VISIBLE_SHARE: f64 = 1e-6;

/// Mirror parity of a mode about the bridge's middle, seen in the quantity it is read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Parity {
    /// Even in s: read from the symmetric part.
    Symmetric,
    /// Odd in s: read from the antisymmetric part.
    Antisymmetric,
    /// Neither (or the positions are not mirrored): read from the whole sum.
    Mixed,
}

impl Parity {
    /// The part of the summed curve a mode of this parity is read from, for reports.
    pub fn part(self) -> &'static str {
        match self {
            Parity::Symmetric => "symmetric part",
            Parity::Antisymmetric => "antisymmetric part",
            Parity::Mixed => "whole sum",
        }
    }
}

/// Measurement positions as mirror pairs about s = 0 (node indices) and those on it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mirror {
    /// Pairs (node at s, node at −s).
    pub pairs: Vec<(usize, usize)>,
    /// Nodes at s = 0.
    pub centre: Vec<usize>,
}

impl Mirror {
    /// Pairs the nodes `nodes` of `bridge` by arc position; `None` if any node has no mirror.
    pub fn of(bridge: &Bridge, nodes: &[usize]) -> Option<Mirror> {
        let s = |n: usize| bridge.nodes[n].s;
        let tol = 0.1 + 1e-9 * bridge.nodes.last().map_or(0.0, |n| n.s.abs());
        let mut m = Mirror { pairs: Vec::new(), centre: Vec::new() };
        for &a in nodes {
            if s(a).abs() <= tol {
                m.centre.push(a);
            } else if s(a) < 0.0 {
                let b = *nodes.iter().find(|&&b| (s(a) + s(b)).abs() <= tol)?;
                m.pairs.push((a, b));
            } else {
                nodes.iter().find(|&&b| (s(a) + s(b)).abs() <= tol)?;
            }
        }
        Some(m)
    }

    /// Parity p ∈ [−1, 1] of the values `value(node)`: +1 even, −1 odd in s.
    pub fn parity_index(&self, value: impl Fn(usize) -> f64) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for &(a, b) in &self.pairs {
            let (x, y) = (value(a), value(b));
            num += 2.0 * x * y;
            den += x * x + y * y;
        }
        for &c in &self.centre {
            let x = value(c);
            num += x * x;
            den += x * x;
        }
        if den > 0.0 { num / den } else { 0.0 }
    }

    /// The parity class of a mode `shape` seen in quantity `q`.
    pub fn parity(&self, q: Quantity, shape: &[f64]) -> Parity {
        let p = self.parity_index(|n| response::displacement(q, "", n).evaluate_static(shape));
        if p >= PARITY_MIN {
            Parity::Symmetric
        } else if p <= -PARITY_MIN {
            Parity::Antisymmetric
        } else {
            Parity::Mixed
        }
    }

    /// The probe responses of quantity `q`: per pair (r_s + r_−s)/√2 (symmetric) and
    /// (r_s − r_−s)/√2 (antisymmetric), and r_0 (symmetric) at the centre.
    pub fn probes(&self, q: Quantity) -> Vec<(Response, Parity)> {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let mut out = Vec::new();
        for &(a, b) in &self.pairs {
            for (sign, class) in [(1.0, Parity::Symmetric), (-1.0, Parity::Antisymmetric)] {
                let (ra, rb) = (response::displacement(q, "", a), response::displacement(q, "", b));
                let scaled = |r: Response, f: f64| {
                    r.terms.into_iter().map(move |t| Term { dof: t.dof, k: f * t.k, m: f * t.m, c: f * t.c })
                };
                let terms = scaled(ra, h).chain(scaled(rb, sign * h)).collect();
                let name = format!("N{a}{}N{b}", if sign > 0.0 { "+" } else { "-" });
                out.push((Response { quantity: q, position: name, node: a, terms }, class));
            }
        }
        for &c in &self.centre {
            out.push((response::displacement(q, "", c), Parity::Symmetric));
        }
        out
    }
}

/// The ratio within which a mode's peak is looked for: 1 + max(2ζ, [`MIN_BAND`]), at most
/// [`WINDOW`].
pub fn band(damping_ratio: f64) -> f64 {
    (1.0 + (2.0 * damping_ratio).max(MIN_BAND)).min(WINDOW)
}

impl Peak {
    /// One-σ identification uncertainty of the period \[s\] for a record of `duration_s`.
    pub fn period_sigma(&self, duration_s: f64) -> f64 {
        let d_omega = TAU * SEGMENTS / duration_s;
        let s_omega = ((self.half_power_width / 4.0).powi(2) + d_omega * d_omega / 12.0).sqrt();
        (self.period * s_omega / self.omega).hypot(READING * self.period)
    }
}

/// The local maximum of `curve` on `omegas` nearest `guess` (in ln ω, within a factor
/// `window` > 1), refined by a parabola through its neighbours, with its half-power width.
/// `None` without an interior maximum in the window.
pub fn read_peak(omegas: &[f64], curve: &[f64], guess: f64, window: f64) -> Option<Peak> {
    let n = omegas.len().min(curve.len());
    let maxima: Vec<usize> = (1..n.saturating_sub(1))
        .filter(|&i| curve[i] > 0.0 && curve[i] >= curve[i - 1] && curve[i] > curve[i + 1])
        .filter(|&i| (omegas[i] / guess).ln().abs() <= window.ln())
        .collect();
    let i =
        *maxima.iter().min_by(|&&a, &&b| (omegas[a] / guess).ln().abs().total_cmp(&(omegas[b] / guess).ln().abs()))?;
    let (y0, y1, y2) = (curve[i - 1], curve[i], curve[i + 1]);
    let h = omegas[i + 1] - omegas[i];
    let den = y0 - 2.0 * y1 + y2;
    let shift = if den < 0.0 { (0.5 * (y0 - y2) / den).clamp(-0.5, 0.5) } else { 0.0 };
    let omega = omegas[i] + shift * h;
    let top = y1 - 0.25 * (y0 - y2) * shift;
    let half = 0.5 * top;
    let side = |step: isize| -> (f64, bool) {
        let mut j = i as isize;
        loop {
            let k = j + step;
            if k < 0 || k >= n as isize {
                return ((omegas[j as usize] - omega).abs(), false);
            }
            let (a, b) = (curve[j as usize], curve[k as usize]);
            if b <= half {
                let t = (a - half) / (a - b);
                let w = omegas[j as usize] + t * (omegas[k as usize] - omegas[j as usize]);
                return ((w - omega).abs(), true);
            }
            if b > a {
                // A neighbouring peak rises before half power: the valley bounds this side.
                return (2.0 * (omegas[j as usize] - omega).abs(), false);
            }
            j = k;
        }
    };
    let ((lo, ok_lo), (hi, ok_hi)) = (side(-1), side(1));
    Some(Peak {
        omega,
        period: TAU / omega,
        half_power_width: lo + hi,
        resolved: ok_lo && ok_hi,
        visible: true,
        parity: Parity::Mixed,
    })
}

/// The girder quantity a mode type is read from.
fn quantity_of(label: &str) -> Option<(Quantity, bool)> {
    match parse_label(label)?.0 {
        "Z" => Some((Quantity::ZG, true)),
        "RX" => Some((Quantity::RXG, true)),
        "Y" => Some((Quantity::YG, false)),
        _ => None,
    }
}

/// True for a period read from a peak (a test is named) rather than a decay test.
pub fn is_peak(o: &Observation) -> bool {
    o.kind == Kind::Period && !o.case.is_empty()
}

/// The model's peak readings for the period observations `members` of test `case` (all read
/// from that test; see the module doc).
pub fn readings(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    sea: &SeaState,
    n_modes: usize,
    offset_deg: f64,
    members: &[&Observation],
    drag: &DragOptions,
) -> Result<Vec<Peak>> {
    let labels: Vec<&str> = members.iter().map(|o| o.label.as_str()).collect();
    let modes = modes_for_labels(bridge, hydro, n_modes, true, &labels)?;
    let nodes: Vec<usize> = (1..=5).filter_map(|i| bridge.named_node(&format!("Pos{i}"))).collect();
    let mirror = Mirror::of(bridge, &nodes);
    let mut probes: Vec<(Response, Parity)> = Vec::new();
    for q in [Quantity::YG, Quantity::ZG, Quantity::RXG] {
        match &mirror {
            Some(m) => probes.extend(m.probes(q)),
            None => probes.extend(nodes.iter().map(|&n| (response::displacement(q, "", n), Parity::Mixed))),
        }
    }
    let responses: Vec<Response> = probes.iter().map(|(r, _)| r.clone()).collect();
    let r = sea_response::analyse(bridge, hydro, &responses, sea, &sea_response::omega_grid(bridge), offset_deg, drag)?;
    let wave_max = r.wave_spectrum.iter().copied().fold(0.0, f64::max);
    let curve = |q: Quantity, class: Parity, rao: bool| -> Vec<f64> {
        let part = |k: usize, class: Parity| -> f64 {
            probes
                .iter()
                .zip(&r.spectra)
                .filter(|((p, c), _)| p.quantity == q && (class == Parity::Mixed || *c == class))
                .map(|(_, sp)| sp[k])
                .sum()
        };
        (0..r.omegas.len())
            .map(|k| {
                let s = part(k, class);
                let s = if s >= VISIBLE_SHARE * part(k, Parity::Mixed) { s } else { 0.0 };
                if !rao {
                    s
                } else if r.wave_spectrum[k] > 1e-4 * wave_max {
                    s / r.wave_spectrum[k]
                } else {
                    0.0
                }
            })
            .collect()
    };
    members
        .iter()
        .map(|o| {
            let (q, rao) = quantity_of(&o.label)
                .ok_or_else(|| Error::input(&o.source, "label", format!("no peak quantity for mode `{}`", o.label)))?;
            let (m, _) = find_mode(&modes, &o.label, o.value).ok_or_else(|| {
                Error::input(
                    &o.source,
                    "label",
                    format!("no mode of type {} among the first {} modes", o.label, modes.len()),
                )
            })?;
            let w = TAU / m.damped_period;
            let class = mirror.as_ref().map_or(Parity::Mixed, |mi| mi.parity(q, m.shape.as_slice()));
            let pole = Peak {
                omega: w,
                period: m.damped_period,
                half_power_width: 2.0 * m.damping_ratio * w,
                resolved: false,
                visible: false,
                parity: class,
            };
            Ok(read_peak(&r.omegas, &curve(q, class, rao), w, band(m.damping_ratio))
                .map_or(pole, |p| Peak { parity: class, ..p }))
        })
        .collect()
}

/// A period observation read from a peak, with the identification uncertainty derived at the
/// nominal model.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PeakReport {
    /// Mode label.
    pub label: String,
    /// Test the period was read from.
    pub case: String,
    /// Measured period \[s\].
    pub measured: f64,
    /// Uncertainty stated in the measured file \[s\].
    pub stated_sigma: f64,
    /// Derived identification uncertainty used instead \[s\] (module doc).
    pub sigma: f64,
    /// The nominal model's peak \[s\] and its half-power width \[rad/s\].
    pub model_peak: f64,
    /// Half-power width of the model's peak [rad/s].
    pub half_power_width: f64,
    /// Both half-power points found.
    pub resolved: bool,
    /// The model shows a peak near the mode (false: no local maximum, the pole is used).
    pub visible: bool,
    /// The symmetry part of the summed curve the mode is read from.
    pub parity: Parity,
}

/// Replaces the uncertainty of every period read from a peak by the identification uncertainty
/// of the nominal model's peak of the same reading (evaluated with the model of `setup` and the
/// drag options `drag`); the measured peak is assumed as broad as the model's. Returns the
/// observations and one report per peak observation.
pub fn with_identification(
    setup: &super::evaluate::Setup,
    extra: &[String],
    obs: &[Observation],
    drag: &DragOptions,
) -> Result<(Vec<Observation>, Vec<PeakReport>)> {
    let mut out = obs.to_vec();
    let mut reports = Vec::new();
    let mut cases: Vec<&str> = obs.iter().filter(|o| is_peak(o)).map(|o| o.case.as_str()).collect();
    cases.sort_unstable();
    cases.dedup();
    if cases.is_empty() {
        return Ok((out, reports));
    }
    let bridge = Bridge::build(&setup.load(extra)?)?;
    let hydro = PontoonHydro::load(&bridge)?;
    for case in cases {
        let idx: Vec<usize> = (0..obs.len()).filter(|&i| is_peak(&obs[i]) && obs[i].case == case).collect();
        let members: Vec<&Observation> = idx.iter().map(|&i| &obs[i]).collect();
        let sea = setup.seastates.case(case)?;
        let peaks = readings(&bridge, &hydro, sea, setup.n_modes, 0.0, &members, drag)?;
        let duration = sea.duration_s;
        for (&i, p) in idx.iter().zip(&peaks) {
            let o = &obs[i];
            // The relative uncertainty of the model's reading, applied to the measured period.
            let sigma = p.period_sigma(duration) / p.period * o.value;
            reports.push(PeakReport {
                label: o.label.clone(),
                case: case.to_string(),
                measured: o.value,
                stated_sigma: o.uncertainty,
                sigma,
                model_peak: p.period,
                half_power_width: p.half_power_width,
                resolved: p.resolved,
                visible: p.visible,
                parity: p.parity,
            });
            out[i].uncertainty = sigma;
        }
    }
    Ok((out, reports))
}
