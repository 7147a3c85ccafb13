//! The model side of every observation, for any combination of effects.
//!
//! Observations are grouped by the analysis that produces them: one modal analysis for all
//! periods, one static solve per load case, one RAO solve for all RAO points, one irregular-sea
//! analysis per test (and declared direction). A group is evaluated only with the overrides of
//! the effects that can influence it, and its result is cached under that override list, so
//! e.g. changing the drag never re-runs the modal analysis. Groups are evaluated in parallel.
//!
//! Like with like:
//! * period from a decay test (empty `case`): the damped pole period 2π/ω_d of the mode with the
//!   observation's label ([`crate::frequency::modal::Mode::damped_period`]); the undamped
//!   eigenperiod is not used.
//! * period read from a peak of a test (`case` named): the model's peak of the same quantity in
//!   the same test ([`super::peaks`]).
//! * std: the standard deviation of the response spectrum in the test's sea state, the direction
//!   offset by (declared − sea-state) direction; section forces are taken where the gauge sits
//!   (`positions.force_s`).
//! * rao: |H| at the observation's period and direction; static: K u = F at the named node.

use super::effects::Effect;
use super::measured::{Kind, Observation, parse_label};
use crate::error::{Error, Result};
use crate::frequency::modal::{self, HydroAttachment, ModalOptions, Mode};
use crate::frequency::response::{self, Response};
use crate::frequency::solve;
use crate::hydro::PontoonHydro;
use crate::model::ModelFile;
use crate::statistics::sea_response::{self, DragOptions, SeaResponse};
use crate::structure::Bridge;
use crate::waves::{SeaState, SeaStates};
use rayon::prelude::*;
use std::collections::{BTreeSet, HashMap};
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// The input model and the data the analyses need.
#[derive(Debug, Clone)]
pub struct Setup {
    /// Path of the input model file.
    pub model_path: PathBuf,
    /// The user's own overrides (`--set`), applied before any effect.
    pub overrides: Vec<String>,
    /// The sea states (test cases) the response observations refer to.
    pub seastates: SeaStates,
    /// Modes computed for the period observations.
    pub n_modes: usize,
}

impl Setup {
    /// Loads the input model with `extra` overrides after the user's.
    pub fn load(&self, extra: &[String]) -> Result<ModelFile> {
        let all: Vec<String> = self.overrides.iter().chain(extra).cloned().collect();
        ModelFile::load(&self.model_path, &all)
    }
}

/// Analysis settings of an evaluator: extra overrides (e.g. a coarser frequency grid for the
/// fit) and the drag-linearisation options.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Overrides applied after the user's (`analysis.n_omega=…` etc.).
    pub overrides: Vec<String>,
    /// Drag-linearisation options of the sea-state analyses.
    pub drag: DragOptions,
}

/// Effect values: `None` = off (the input model), `Some(p)` = on with physical parameters `p`
/// (empty for a switch). Indexed like the effect list.
pub type State = Vec<Option<Vec<f64>>>;

/// An analysis producing a group of observations.
#[derive(Debug, Clone, PartialEq)]
pub enum Group {
    /// Natural periods from the modal analysis.
    Modal,
    /// Periods read from peaks of one test's RAOs / response spectra ([`super::peaks`]).
    Peak {
        /// Sea-state case (test) name.
        case: String,
        /// Wave-direction offset of the test from its nominal heading \[deg\].
        offset_deg: f64,
    },
    /// Static responses (displacements, forces) of the static analysis.
    Static,
    /// Response amplitude operators from the frequency-domain analysis.
    Rao,
    /// Response standard deviations of one test in irregular sea.
    Std {
        /// Sea-state case (test) name.
        case: String,
        /// Wave-direction offset of the test from its nominal heading \[deg\].
        offset_deg: f64,
        /// Whether the test includes current (selects the current-influence flag of effects).
        current: bool,
    },
}

impl Group {
    /// Short label of the group, e.g. `modal`, `peak <case> <offset>`, `std <case> <offset>`.
    pub fn name(&self) -> String {
        match self {
            Group::Modal => "modal".into(),
            Group::Peak { case, offset_deg } => format!("peak {case} {offset_deg:+}"),
            Group::Static => "static".into(),
            Group::Rao => "rao".into(),
            Group::Std { case, offset_deg, .. } => format!("std {case} {offset_deg:+}"),
        }
    }

    fn influenced_by(&self, e: &Effect) -> bool {
        let i = e.influence;
        match self {
            Group::Modal => i.modal,
            Group::Peak { .. } => i.modal || i.std_still,
            Group::Static => i.statics,
            Group::Rao => i.rao,
            Group::Std { current, .. } => {
                if *current {
                    i.std_current
                } else {
                    i.std_still
                }
            }
        }
    }
}

/// Evaluates the model side of a fixed set of observations.
pub struct Evaluator<'a> {
    setup: &'a Setup,
    effects: &'a [Effect],
    obs: &'a [Observation],
    grid: Grid,
    /// The analyses producing the observations.
    pub groups: Vec<Group>,
    /// Observation indices of each group.
    pub members: Vec<Vec<usize>>,
    /// Group of each observation.
    pub group_of: Vec<usize>,
    cache: Mutex<HashMap<String, Arc<Vec<f64>>>>,
    runs: AtomicUsize,
    notes: Mutex<BTreeSet<String>>,
    /// Per observation: the nominal reference-grid value and this grid's nominal value, whose
    /// difference is subtracted from every evaluation ([`Evaluator::set_reference`]).
    offsets: Option<Vec<(f64, f64)>>,
    /// Factor on the model-derived prior pseudo-residuals, f64 bits ([`Evaluator::set_prior_weight`]).
    prior_weight: AtomicU64,
}

impl<'a> Evaluator<'a> {
    /// Groups the observations and checks that every case, response and position exists in
    /// the nominal model (errors name the observation's file and line).
    pub fn new(setup: &'a Setup, effects: &'a [Effect], obs: &'a [Observation], grid: Grid) -> Result<Evaluator<'a>> {
        let bridge = Bridge::build(&setup.load(&grid.overrides)?)?;
        let set = response::standard_set(&bridge);
        let mut groups: Vec<Group> = Vec::new();
        let mut group_of = Vec::with_capacity(obs.len());
        for o in obs {
            let g = group_for(o, setup, &bridge, &set)?;
            let gi = match groups.iter().position(|x| *x == g) {
                Some(i) => i,
                None => {
                    groups.push(g);
                    groups.len() - 1
                }
            };
            group_of.push(gi);
        }
        let mut members = vec![Vec::new(); groups.len()];
        for (i, g) in group_of.iter().enumerate() {
            members[*g].push(i);
        }
        Ok(Evaluator {
            setup,
            effects,
            obs,
            grid,
            groups,
            members,
            group_of,
            cache: Mutex::new(HashMap::new()),
            runs: AtomicUsize::new(0),
            notes: Mutex::new(BTreeSet::new()),
            offsets: None,
            prior_weight: AtomicU64::new(1.0f64.to_bits()),
        })
    }

    /// Subtracts the nominal fine-minus-coarse offset from every later evaluation: `reference`
    /// are the nominal model's values on the reporting grid, `own` the same on this evaluator's
    /// grid (both for every observation). An evaluation m on this grid becomes
    /// (m + ε)·(ref + ε)/(own + ε) − ε for amplitudes (ε the instrument floor, so the residual's own
    /// log scale is shifted by a constant) and m + ref − own for signed static values. The nominal
    /// model then has exactly the reporting grid's residuals, and a coarse fit grid cannot create
    /// an effect out of its own discretisation bias; what remains is the change of that bias with
    /// the parameters, second order in the parameter change.
    pub fn set_reference(&mut self, reference: &[f64], own: &[f64]) {
        let ok = reference.len() == self.obs.len() && own.len() == self.obs.len();
        self.offsets = ok.then(|| reference.iter().copied().zip(own.iter().copied()).collect());
    }

    fn corrected(&self, i: usize, m: f64) -> f64 {
        let Some((r, c)) = self.offsets.as_ref().map(|o| o[i]) else { return m };
        if !(r.is_finite() && c.is_finite() && m.is_finite()) {
            return m;
        }
        let o = &self.obs[i];
        if o.kind.log_scale() {
            let eps = o.floor();
            if c + eps <= 0.0 || r + eps <= 0.0 {
                return m;
            }
            (m.max(0.0) + eps) * (r + eps) / (c + eps) - eps
        } else {
            m + r - c
        }
    }

    /// Number of analyses actually run (cache misses).
    pub fn runs(&self) -> usize {
        self.runs.load(Ordering::Relaxed)
    }

    /// Warnings collected while evaluating (e.g. a mode label matched by nearest period).
    pub fn notes(&self) -> Vec<String> {
        self.notes.lock().map(|n| n.iter().cloned().collect()).unwrap_or_default()
    }

    /// Groups that contain at least one observation with `mask` true.
    pub fn needed(&self, mask: &[bool]) -> Vec<bool> {
        self.members.iter().map(|m| m.iter().any(|&i| mask[i])).collect()
    }

    /// Overrides of `state` relevant to `group`, and whether the modal analysis uses A(ω); an
    /// error if an effect's parameters are invalid ([`Effect::check`]).
    fn overrides_for(&self, state: &State, group: &Group) -> Result<(Vec<String>, bool)> {
        let mut ov = Vec::new();
        let mut freq_dep = true;
        for (e, v) in self.effects.iter().zip(state) {
            let Some(p) = v else { continue };
            if !group.influenced_by(e) {
                continue;
            }
            e.check(p)?;
            if let Some(on) = e.modal_frequency_dependent() {
                freq_dep = on;
            }
            ov.extend(e.overrides(p));
        }
        Ok((ov, freq_dep))
    }

    /// Model-derived prior pseudo-residuals of `state`: for every `pontoon_layout` effect that is
    /// on, the mass balance of the bridge built with the state's overrides
    /// ([`super::layout::mass_balance_residuals`]; a static solve, cached like the analyses).
    /// Empty when no such effect is on.
    pub fn model_prior(&self, state: &State) -> Result<Vec<f64>> {
        let w = f64::from_bits(self.prior_weight.load(Ordering::Relaxed));
        Ok(self.model_prior_unweighted(state)?.into_iter().map(|r| w * r).collect())
    }

    /// Multiplies every model-derived prior pseudo-residual by `w` (√ĉ of the quasi-likelihood:
    /// with the data overdispersed by ĉ, a prior counts ĉ times more against them).
    pub fn set_prior_weight(&self, w: f64) {
        self.prior_weight.store(w.to_bits(), Ordering::Relaxed);
    }

    fn model_prior_unweighted(&self, state: &State) -> Result<Vec<f64>> {
        let layouts: Vec<&super::layout::PontoonLayout> =
            self.effects.iter().zip(state).filter(|(_, v)| v.is_some()).filter_map(|(e, _)| e.layout()).collect();
        if layouts.is_empty() {
            return Ok(Vec::new());
        }
        let (ov, _) = self.overrides_for(state, &Group::Static)?;
        let key = format!("mass balance|{}", ov.join(";"));
        if let Some(v) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(v.to_vec());
        }
        let extra: Vec<String> = self.grid.overrides.iter().chain(&ov).cloned().collect();
        let bridge = Bridge::build(&self.setup.load(&extra)?)?;
        let mut out = Vec::new();
        for l in layouts {
            out.extend(super::layout::mass_balance_residuals(&bridge, l)?);
        }
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, Arc::new(out.clone()));
        }
        Ok(out)
    }

    /// Model values of every observation (NaN in groups not `needed`).
    pub fn evaluate(&self, state: &State, needed: &[bool]) -> Result<Vec<f64>> {
        let results: Vec<Result<Option<Arc<Vec<f64>>>>> = (0..self.groups.len())
            .into_par_iter()
            .map(|g| if needed[g] { self.group(state, g).map(Some) } else { Ok(None) })
            .collect();
        let mut out = vec![f64::NAN; self.obs.len()];
        for (g, r) in results.into_iter().enumerate() {
            if let Some(vals) = r? {
                for (k, &i) in self.members[g].iter().enumerate() {
                    out[i] = self.corrected(i, vals[k]);
                }
            }
        }
        Ok(out)
    }

    fn group(&self, state: &State, g: usize) -> Result<Arc<Vec<f64>>> {
        let group = &self.groups[g];
        let (ov, freq_dep) = self.overrides_for(state, group)?;
        let key = format!("{}|{}|{}", group.name(), ov.join(";"), freq_dep);
        if let Some(v) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(v);
        }
        let extra: Vec<String> = self.grid.overrides.iter().chain(&ov).cloned().collect();
        let bridge = Bridge::build(&self.setup.load(&extra)?)?;
        let members: Vec<&Observation> = self.members[g].iter().map(|&i| &self.obs[i]).collect();
        // Read only by the groups that need it, once each (a peak group's modes and sea response
        // share one reading).
        let hydro = || PontoonHydro::load(&bridge);
        let vals = match group {
            Group::Modal => self.modal_values(&bridge, &hydro()?, &members, freq_dep)?,
            Group::Peak { case, offset_deg } => super::peaks::readings(
                &bridge,
                &hydro()?,
                self.setup.seastates.case(case)?,
                self.setup.n_modes,
                *offset_deg,
                &members,
                &self.grid.drag,
            )?
            .iter()
            .map(|p| p.period)
            .collect(),
            Group::Static => static_values(&bridge, &members)?,
            Group::Rao => rao_values(&bridge, &members)?,
            Group::Std { case, offset_deg, .. } => {
                let r = std_analysis(
                    &bridge,
                    &hydro()?,
                    self.setup.seastates.case(case)?,
                    *offset_deg,
                    &members,
                    &self.grid.drag,
                )?;
                r.stats.iter().map(|s| s.std).collect()
            }
        };
        self.runs.fetch_add(1, Ordering::Relaxed);
        let vals = Arc::new(vals);
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, vals.clone());
        }
        Ok(vals)
    }

    fn modal_values(
        &self,
        bridge: &Bridge,
        hydro: &PontoonHydro,
        members: &[&Observation],
        freq_dep: bool,
    ) -> Result<Vec<f64>> {
        let labels: Vec<&str> = members.iter().map(|o| o.label.as_str()).collect();
        let modes = modes_for_labels(bridge, hydro, self.setup.n_modes, freq_dep, &labels)?;
        members
            .iter()
            .map(|o| {
                let (m, exact) = find_mode(&modes, &o.label, o.value).ok_or_else(|| Error::input(&o.source, "label", format!("no mode of type {} among the first {} modes", o.label, modes.len())))?;
                if let (false, Ok(mut n)) = (exact, self.notes.lock()) {
                    n.insert(format!("mode {} not found by label in some evaluations; matched the {} mode nearest to the measured period", o.label, m.label));
                }
                Ok(m.damped_period)
            })
            .collect()
    }
}

/// Modes enough to contain every label: starts with `n` modes, adds four at a time (up to 30)
/// while a label is missing, and backs off by two when the highest modes lie above the
/// hydrodynamic database's frequency range.
pub fn modes_for_labels(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    n: usize,
    frequency_dependent: bool,
    labels: &[&str],
) -> Result<Vec<Mode>> {
    let mut n = n.max(2);
    let mut got = loop {
        match modes(bridge, hydro, n, frequency_dependent) {
            Ok(m) => break m,
            Err(_) if n > 4 => n -= 2,
            Err(e) => return Err(e),
        }
    };
    while n < 30 && labels.iter().any(|l| !got.iter().any(|m| m.label == *l)) {
        n += 4;
        match modes(bridge, hydro, n, frequency_dependent) {
            Ok(m) => got = m,
            Err(_) => break,
        }
    }
    Ok(got)
}

/// Modes whose damped poles use A(ω), B(ω) at the pole's own frequency (`frequency_dependent`)
/// or the constant A∞ with B(ω). In the first case the undamped stage starts from A∞ without the
/// per-mode added-mass iteration: the damped pole iterates A and B to its own frequency anyway
/// (the damped periods agree with the iterated analysis to 1e-4 s) and this is faster and cannot
/// fail on closely spaced modes.
///
/// `hydro` is the bridge's pontoon hydrodynamics, as [`PontoonHydro::load`] gives them.
pub fn modes(bridge: &Bridge, hydro: &PontoonHydro, n_modes: usize, frequency_dependent: bool) -> Result<Vec<Mode>> {
    if frequency_dependent {
        return modal::analyse_bridge_with(bridge, hydro, n_modes, false);
    }
    let a_inf = hydro
        .added_mass_inf()
        .ok_or_else(|| Error::Numerical("the hydrodynamic database has no infinite-frequency added mass".into()))?;
    let rad = |w: f64| hydro.radiation(w).map(|r| (a_inf.clone(), r.damping));
    let att = HydroAttachment { nodes: hydro.nodes.clone(), radiation: &rad, a_inf: Some(a_inf.clone()) };
    modal::analyse(bridge, &att, &ModalOptions { n_modes, frequency_dependent: false, ..Default::default() })
}

/// The mode with `label` (the longest-period one if repeated); otherwise the mode of the same
/// type (Y, Z, RX) whose damped period is nearest `period` (second value false).
pub fn find_mode<'m>(modes: &'m [Mode], label: &str, period: f64) -> Option<(&'m Mode, bool)> {
    if let Some(m) = modes.iter().find(|m| m.label == label) {
        return Some((m, true));
    }
    let (dom, _) = parse_label(label)?;
    modes
        .iter()
        .filter(|m| m.dominant.name() == dom)
        .min_by(|a, b| (a.damped_period - period).abs().total_cmp(&(b.damped_period - period).abs()))
        .map(|m| (m, false))
}

fn group_for(o: &Observation, setup: &Setup, bridge: &Bridge, set: &[Response]) -> Result<Group> {
    let need_response = |o: &Observation| -> Result<()> {
        let q = o.response.ok_or_else(|| Error::input(&o.source, "response", "missing"))?;
        let ok = if o.kind == Kind::Static {
            bridge.named_node(&o.position).is_some()
        } else {
            response::find(set, q, &o.position).is_some()
        };
        if ok {
            Ok(())
        } else {
            Err(Error::input(&o.source, "position", format!("the model has no {} at `{}`", q.name(), o.position)))
        }
    };
    Ok(match o.kind {
        Kind::Period if super::peaks::is_peak(o) => {
            let sea = setup.seastates.case(&o.case).map_err(|e| Error::input(&o.source, "case", e.to_string()))?;
            if sea.current.is_some_and(|c| c.speed_m_s > 0.0) {
                return Err(Error::input(
                    &o.source,
                    "case",
                    "periods are read from peaks of tests without current only",
                ));
            }
            Group::Peak { case: o.case.clone(), offset_deg: 0.0 }
        }
        Kind::Period => Group::Modal,
        Kind::Static => {
            need_response(o)?;
            Group::Static
        }
        Kind::Rao => {
            need_response(o)?;
            Group::Rao
        }
        Kind::Std => {
            need_response(o)?;
            let sea = setup.seastates.case(&o.case).map_err(|e| Error::input(&o.source, "case", e.to_string()))?;
            let declared = o.direction_deg.unwrap_or(sea.direction_deg);
            Group::Std {
                case: o.case.clone(),
                offset_deg: declared - sea.direction_deg,
                current: sea.current.is_some_and(|c| c.speed_m_s > 0.0),
            }
        }
    })
}

fn find_response(set: &[Response], o: &Observation) -> Result<Response> {
    let q = o.response.ok_or_else(|| Error::input(&o.source, "response", "missing"))?;
    response::find(set, q, &o.position)
        .map(|(_, r)| r.clone())
        .ok_or_else(|| Error::input(&o.source, "position", format!("no {} at `{}`", q.name(), o.position)))
}

/// Irregular-sea analysis of the test `sea` for the responses of `members` (in their order), with
/// the waves turned by `offset_deg` \[deg\].
pub fn std_analysis(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    sea: &SeaState,
    offset_deg: f64,
    members: &[&Observation],
    drag: &DragOptions,
) -> Result<SeaResponse> {
    let set = response::standard_set(bridge);
    let responses: Vec<Response> = members.iter().map(|o| find_response(&set, o)).collect::<Result<_>>()?;
    sea_response::analyse(bridge, hydro, &responses, sea, &sea_response::omega_grid(bridge), offset_deg, drag)
}

fn static_values(bridge: &Bridge, members: &[&Observation]) -> Result<Vec<f64>> {
    let mut solved: HashMap<String, Vec<f64>> = HashMap::new();
    members
        .iter()
        .map(|o| {
            if !solved.contains_key(&o.case) {
                let loads = crate::structure::statics::parse_load(&o.case)?;
                let f = crate::structure::statics::load_vector(bridge, &loads)?;
                solved.insert(
                    o.case.clone(),
                    crate::structure::statics::solve(bridge, &f)?.displacement.as_slice().to_vec(),
                );
            }
            let u = &solved[&o.case];
            let node = bridge
                .named_node(&o.position)
                .ok_or_else(|| Error::input(&o.source, "position", format!("unknown position `{}`", o.position)))?;
            let q = o.response.ok_or_else(|| Error::input(&o.source, "response", "missing"))?;
            Ok(response::displacement(q, &o.position, node).evaluate_static(u))
        })
        .collect()
}

fn rao_values(bridge: &Bridge, members: &[&Observation]) -> Result<Vec<f64>> {
    let set = response::standard_set(bridge);
    let responses: Vec<Response> = members.iter().map(|o| find_response(&set, o)).collect::<Result<_>>()?;
    let mut periods: Vec<f64> = members.iter().filter_map(|o| o.period_s).collect();
    periods.sort_by(f64::total_cmp);
    periods.dedup();
    let mut dirs: Vec<f64> = members.iter().filter_map(|o| o.direction_deg).collect();
    dirs.sort_by(f64::total_cmp);
    dirs.dedup();
    let tf = solve::raos(bridge, &responses, &periods, &dirs)?;
    members
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let w = 2.0 * std::f64::consts::PI / o.period_s.unwrap_or(f64::NAN);
            let i = (0..tf.omegas.len())
                .min_by(|&a, &b| (tf.omegas[a] - w).abs().total_cmp(&(tf.omegas[b] - w).abs()))
                .ok_or_else(|| Error::Numerical("empty RAO grid".into()))?;
            let j = dirs
                .iter()
                .position(|d| Some(*d) == o.direction_deg)
                .ok_or_else(|| Error::Numerical("RAO direction lost".into()))?;
            Ok(tf.values[i][(k, j)].norm())
        })
        .collect()
}
