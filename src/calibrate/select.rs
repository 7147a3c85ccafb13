//! Tracing and forward selection of effects, with a pair stage and a backward step.
//!
//! 1. Sensitivity: at the nominal model, the change of every calibration residual for every
//!    effect (one-sided finite difference per parameter, scaled to one prior σ; a switch: its
//!    toggled state).
//! 2. Each round ranks the remaining candidates by the Δχ² they explain on top of the current
//!    model: linearised from the nominal sensitivities, then checked by one real evaluation each
//!    (at the linearised optimum; at the scan values of effects whose first derivative vanishes at
//!    the nominal value by symmetry, such as a direction offset from beam sea; a switch toggled).
//!    The best two are fitted jointly with the effects already chosen (bounded Levenberg–Marquardt,
//!    [`super::fit`]); the better fit is accepted if the criterion improves and it passes the
//!    guards (4.).
//! 3. Pair stage, when no single candidate passes: greedy selection cannot add two effects that
//!    mask each other, each failing alone because the other is missing (a stiffer girder on
//!    heavier pontoons keeps the periods that either alone would move). Pairs whose linearised
//!    Δχ² exceeds the sum of their members' single Δχ² are evaluated (at the linearised optimum
//!    and at half and a quarter of that step), the best [`SelectOptions::pair_fits`] fitted
//!    jointly; a fitted pair must still gain more than its members apart (by
//!    [`PAIR_MIN_SYNERGY`]) — two effects that merely each fall short are not a pair — and then
//!    pass the criterion with two effects' penalty and the same guards. Otherwise the search stops.
//!    Rejected candidates keep the improvement they offered on top of the final model.
//! 4. Criterion: the extended BIC (Chen & Chen 2008, γ = 1),
//!    EBIC = χ² + K ln n + 2 ln C(p, m), with χ² the weighted residual sum of squares of the n
//!    calibration observations, K the fitted parameters (a switch counts 1), m the number of chosen
//!    effects and p the number of candidates: BIC plus a penalty for having searched p
//!    candidates, so that noise alone rarely adds an effect. By default the χ² change is divided
//!    by the overdispersion ĉ = max(1, χ²/(n − K)) of the larger model (quasi-likelihood, as in
//!    QAIC): if the data scatter beyond their stated uncertainties, an effect must explain more than
//!    that scatter to be added ([`criterion_change`]).
//!    Guards on the winner of a round (the next fitted candidate is tried if it fails):
//!    cross-validation — with each group of calibration observations (each test's stds, the
//!    periods) left out in turn and predicted from the others, the larger model must predict
//!    the left-out groups better than the current one, by at least [`CV_MIN_GAIN`] ([`cv_chi2`],
//!    linearised; the periods are one group per mode family); confirmation —
//!    evaluated on the reporting model, it must lower the criterion there too
//!    ([`select_confirmed`]). An effect that one group wants and another refuses thus does not
//!    enter, and a fit grid's bias cannot.
//! 5. Backward step after every acceptance: each earlier effect is refitted out of the model and
//!    removed if keeping it no longer lowers the criterion, so a stand-in that a greedy round took
//!    before the pair it stood in for leaves again.

use super::effects::Effect;

/// Least decrease of the cross-validated χ² (divided by the overdispersion) for a winner to pass
/// the cross-validation guard: one observation's variance.
pub const CV_MIN_GAIN: f64 = 1.0;

/// Least gain of a fitted pair beyond the sum of its members' single gains (divided by the
/// overdispersion) for the pair stage to try it: one observation's variance.
pub const PAIR_MIN_SYNERGY: f64 = 1.0;
use super::evaluate::State;
use super::fit::{Evaluation, FitResult, Free, Problem, covariance_with_prior, linear_prediction};
use crate::error::Result;
use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

/// Selection settings.
#[derive(Debug, Clone)]
pub struct SelectOptions {
    /// Candidates fitted per round (the best by their evaluated Δχ²); the best fit is tested.
    pub fits_per_round: usize,
    /// Most effects added.
    pub max_effects: usize,
    /// |cos| between sensitivity patterns above which two effects are reported as not separable.
    pub alias_threshold: f64,
    /// Print the progress of each round to stderr.
    pub progress: bool,
    /// Divide χ² differences by the overdispersion ĉ in the criterion ([`criterion_change`]).
    pub overdispersion: bool,
    /// Accept an effect only if it also predicts each left-out group of calibration observations
    /// (each test's stds, the periods) better, from the others ([`cv_chi2`]).
    pub cross_validate: bool,
    /// Pairs fitted when no single candidate of a round passes (0: no pair stage). Greedy
    /// forward selection misses two effects that each fail alone but pass together (one masks
    /// the other); the pair stage looks one step further, under the same criterion and guards.
    pub pair_fits: usize,
    /// After every acceptance, remove earlier effects that no longer lower the criterion.
    pub backward: bool,
}

impl Default for SelectOptions {
    fn default() -> Self {
        SelectOptions {
            fits_per_round: 2,
            max_effects: 6,
            alias_threshold: 0.9,
            progress: false,
            overdispersion: true,
            cross_validate: true,
            pair_fits: 2,
            backward: true,
        }
    }
}

/// Sensitivity of the calibration residuals to one effect parameter (or switch).
#[derive(Debug, Clone)]
pub struct Sensitivity {
    /// Index into the effect list.
    pub effect: usize,
    /// Parameter index, `None` for a switch.
    pub param: Option<usize>,
    /// dr/dx per unit internal variable (switch: Δr of the toggle).
    pub column: Vec<f64>,
    /// Change of r for one prior σ (switch: Δr).
    pub per_prior_sigma: Vec<f64>,
}

/// An accepted effect.
#[derive(Debug, Clone)]
pub struct Chosen {
    /// Index into the effect list.
    pub effect: usize,
    /// χ² reduction when it was added (after the joint refit).
    pub delta_chi2: f64,
    /// EBIC change when it was added.
    pub delta_ebic: f64,
    /// EBIC change on the confirming (reporting) model, if there was one.
    pub confirmed_delta_ebic: Option<f64>,
    /// The other member, when it was added as a pair (then Δχ² and ΔEBIC are the pair's).
    pub with: Vec<usize>,
}

/// A candidate that was not accepted, with the best improvement it offered in the last round.
#[derive(Debug, Clone)]
pub struct Rejection {
    /// Index into the effect list.
    pub effect: usize,
    /// Best χ² reduction it offered in the last round.
    pub delta_chi2: f64,
    /// Physical parameters of its best fit (or linearised optimum).
    pub params: Vec<f64>,
    /// "fitted" (joint bounded least squares), "exact" (switch toggled), "one step" (evaluated at
    /// the linearised optimum or the best scan value) or "linearised".
    pub method: &'static str,
    /// Why it was not accepted, as shown in the report.
    pub reason: String,
}

/// One candidate's standing in one round (Δχ² relative to the round's starting model).
#[derive(Debug, Clone)]
pub struct RoundEntry {
    /// Index into the effect list.
    pub effect: usize,
    /// Linearised, from the nominal sensitivities.
    pub predicted: f64,
    /// Best of the real evaluations (linearised optimum, scan values, toggle).
    pub evaluated: Option<f64>,
    /// Joint fit with the effects already chosen.
    pub fitted: Option<f64>,
    /// Physical parameters of the best known point.
    pub params: Vec<f64>,
}

impl RoundEntry {
    /// The best known Δχ².
    pub fn best(&self) -> f64 {
        self.fitted.or(self.evaluated).unwrap_or(self.predicted)
    }
}

/// A round's winner: its effect (the first member of a pair), EBIC change and whether it was
/// accepted.
pub type Winner = (usize, f64, bool);

/// Log of one selection round.
#[derive(Debug, Clone)]
pub struct Round {
    /// χ² of the round's starting model.
    pub chi2_before: f64,
    /// Standing of every candidate examined in the round.
    pub entries: Vec<RoundEntry>,
    /// Winner, its EBIC change and whether it was accepted.
    pub winner: Option<Winner>,
    /// Pairs examined when no single candidate passed (empty otherwise).
    pub pairs: Vec<PairEntry>,
    /// Earlier effects removed by the backward step after this round's acceptance, each with why.
    pub removed: Vec<String>,
}

/// Outcome of tracing and selection.
#[derive(Debug, Clone)]
pub struct Selection {
    /// Effect state of the final model (physical parameters).
    pub state: State,
    /// Evaluation of the final model.
    pub eval: Evaluation,
    /// Evaluation of the input model (all effects off).
    pub nominal: Evaluation,
    /// Accepted effects, in the order they were added.
    pub chosen: Vec<Chosen>,
    /// Candidates that were not accepted.
    pub rejected: Vec<Rejection>,
    /// Sensitivities at the input model, one per effect parameter or switch.
    pub sensitivity: Vec<Sensitivity>,
    /// Log of the selection rounds, in order.
    pub rounds: Vec<Round>,
    /// Free parameters of the final model and their posterior covariance (internal variables,
    /// scaled by the Birge factor²).
    pub free: Vec<Free>,
    /// Posterior covariance of `free` in internal variables (×Birge factor²); `None` if not computed.
    pub covariance: Option<DMatrix<f64>>,
    /// max(1, √(χ²/(n − K))): parameter uncertainties are inflated by it when the residual
    /// scatter exceeds the stated uncertainties.
    pub birge: f64,
    /// Pairs of candidate parameters with |cos| ≥ threshold between their sensitivity patterns.
    pub aliases: Vec<(usize, usize, f64)>,
    /// Evaluations that failed (their sensitivity is reported as zero).
    pub notes: Vec<String>,
    /// χ² of the calibration observations on the confirming model, nominal and final.
    pub confirmed_chi2: Option<(f64, f64)>,
    /// Jacobian of the calibration residuals w.r.t. the internal values of `free` at the final
    /// model (n_cal × k).
    pub jacobian: Option<DMatrix<f64>>,
}

fn ln_choose(p: usize, m: usize) -> f64 {
    (0..m).map(|i| ((p - i) as f64 / (i + 1) as f64).ln()).sum()
}

/// Extended BIC of a model with χ², K parameters and m of p candidate effects, n observations.
pub fn ebic(chi2: f64, k: usize, n: usize, m: usize, p: usize) -> f64 {
    chi2 + k as f64 * (n.max(1) as f64).ln() + 2.0 * ln_choose(p, m.min(p))
}

/// Change of the criterion when a model with (χ², K) = `cur` and `m_cur` effects grows by one
/// effect to `new`. With `overdispersion` the χ² difference is divided
/// by ĉ = max(1, χ²_new/(n − k_new)), the residual scatter of the larger model in units of the
/// stated uncertainties (the quasi-likelihood correction of Burnham & Anderson): when the data
/// scatter more than their uncertainties say, an effect must explain more than that scatter.
pub fn criterion_change(
    cur: (f64, usize),
    new: (f64, usize),
    m_cur: usize,
    n: usize,
    p: usize,
    overdispersion: bool,
) -> f64 {
    criterion_change_by(cur, new, m_cur, 1, n, p, overdispersion)
}

/// [`criterion_change`] for a model that grows by `added` effects at once (a pair: the penalty of
/// its parameters and of having searched C(p, m + 2) instead of C(p, m + 1) models).
pub fn criterion_change_by(
    cur: (f64, usize),
    new: (f64, usize),
    m_cur: usize,
    added: usize,
    n: usize,
    p: usize,
    overdispersion: bool,
) -> f64 {
    let ((chi2_cur, k_cur), (chi2_new, k_new)) = (cur, new);
    let c_hat = if overdispersion && n > k_new { (chi2_new / (n - k_new) as f64).max(1.0) } else { 1.0 };
    let penalty = ebic(0.0, k_new, n, m_cur + added, p) - ebic(0.0, k_cur, n, m_cur, p);
    (chi2_new - chi2_cur) / c_hat + penalty
}

struct Ctx<'p, 'a> {
    prob: &'p Problem<'a>,
    effects: &'a [Effect],
    opts: SelectOptions,
}

impl Ctx<'_, '_> {
    fn say(&self, msg: &str) {
        if self.opts.progress {
            eprintln!("calibrate: {msg}");
        }
    }

    fn free_of(&self, effect: usize) -> Vec<Free> {
        (0..self.effects[effect].params.len()).map(|param| Free { effect, param }).collect()
    }

    fn toggled(&self, base: &State, effect: usize) -> State {
        let mut s = base.clone();
        s[effect] = Some(Vec::new());
        s
    }

    /// Nominal sensitivities of every candidate (all finite differences in parallel). An
    /// evaluation that fails gives a zero column and a note.
    fn sensitivities(&self, nominal: &Evaluation) -> (Vec<Sensitivity>, Vec<String>) {
        let off: State = vec![None; self.effects.len()];
        let mut jobs: Vec<(usize, Option<usize>)> = Vec::new();
        for (e, eff) in self.effects.iter().enumerate() {
            if eff.is_switch() {
                jobs.push((e, None));
            } else {
                jobs.extend((0..eff.params.len()).map(|p| (e, Some(p))));
            }
        }
        let one = |e: usize, p: Option<usize>| -> Result<Vec<f64>> {
            match p {
                None => {
                    let ev = self.prob.evaluate(&self.toggled(&off, e))?;
                    Ok(ev.r.iter().zip(&nominal.r).map(|(a, b)| a - b).collect())
                }
                Some(p) => {
                    let free = [Free { effect: e, param: p }];
                    let x = self.prob.internal(&off, &free);
                    Ok(self.prob.jacobian(&off, &free, &x, nominal)?.column(0).iter().copied().collect())
                }
            }
        };
        let res: Vec<(usize, Option<usize>, Result<Vec<f64>>)> =
            jobs.into_par_iter().map(|(e, p)| (e, p, one(e, p))).collect();
        let mut notes = Vec::new();
        let out = res
            .into_iter()
            .map(|(e, p, r)| {
                let column = r.unwrap_or_else(|err| {
                    notes.push(format!(
                        "sensitivity of {} could not be evaluated ({err}); taken as zero",
                        self.effects[e].name
                    ));
                    vec![0.0; nominal.r.len()]
                });
                let s = p.map_or(1.0, |p| self.effects[e].params[p].prior_sigma);
                Sensitivity { effect: e, param: p, per_prior_sigma: column.iter().map(|v| v * s).collect(), column }
            })
            .collect();
        (out, notes)
    }

    /// Linearised Δχ² of adding `effect` to the current residuals, with its optimum (physical).
    fn predict(&self, sens: &[Sensitivity], effect: usize, r: &[f64]) -> (f64, Vec<f64>) {
        let eff = &self.effects[effect];
        let cols: Vec<&Sensitivity> = sens.iter().filter(|s| s.effect == effect).collect();
        if eff.is_switch() {
            let after: f64 = r.iter().zip(&cols[0].column).map(|(a, d)| (a + d).powi(2)).sum();
            return (r.iter().map(|a| a * a).sum::<f64>() - after, Vec::new());
        }
        let n = r.len();
        let j = DMatrix::from_fn(n, cols.len(), |i, c| cols[c].column[i]);
        let sig: Vec<f64> = eff.params.iter().map(|p| p.prior_sigma).collect();
        let x: Vec<f64> = eff.params.iter().map(|p| p.internal_nominal()).collect();
        let b: Vec<(f64, f64)> = eff.params.iter().map(|p| p.internal_bounds()).collect();
        let (d, step) = linear_prediction(r, &j, &sig, &x, &b);
        (d, eff.params.iter().zip(x.iter().zip(&step)).map(|(p, (x, s))| p.transform.to_physical(x + s)).collect())
    }

    /// Ranks every remaining candidate on top of `state`: the linearised Δχ² from the nominal
    /// sensitivities, checked by real evaluations — at the linearised optimum of the six best
    /// (and at half that step where the full step gains less than half the prediction), at the
    /// scan values, or the toggle of a switch (in parallel). Sorted by the best known Δχ².
    fn rank(&self, state: &State, eval: &Evaluation, sens: &[Sensitivity], chosen: &[usize]) -> Vec<RoundEntry> {
        let mut entries: Vec<RoundEntry> = (0..self.effects.len())
            .filter(|e| !chosen.contains(e))
            .map(|e| {
                let (d, params) = self.predict(sens, e, &eval.r);
                RoundEntry { effect: e, predicted: d, evaluated: None, fitted: None, params }
            })
            .collect();
        let mut by_pred: Vec<usize> = (0..entries.len())
            .filter(|&i| !self.effects[entries[i].effect].is_switch() && entries[i].predicted > 1e-9)
            .collect();
        by_pred.sort_by(|&a, &b| entries[b].predicted.total_cmp(&entries[a].predicted));
        by_pred.truncate(6);
        let mut jobs: Vec<(usize, Vec<f64>)> = Vec::new();
        for (i, en) in entries.iter().enumerate() {
            let eff = &self.effects[en.effect];
            if eff.is_switch() {
                jobs.push((i, Vec::new()));
                continue;
            }
            if by_pred.contains(&i) {
                jobs.push((i, en.params.clone()));
            }
            if eff.params.len() == 1 {
                jobs.extend(eff.params[0].scan.iter().map(|v| (i, vec![*v])));
            }
        }
        self.run_jobs(state, eval, &mut entries, jobs);
        let halves: Vec<(usize, Vec<f64>)> = by_pred
            .iter()
            .filter(|&&i| entries[i].evaluated.is_some_and(|d| d < 0.5 * entries[i].predicted))
            .map(|&i| {
                let en = &entries[i];
                let eff = &self.effects[en.effect];
                let cur: Vec<f64> =
                    state[en.effect].clone().unwrap_or_else(|| eff.params.iter().map(|p| p.nominal).collect());
                let (_, target) = self.predict(sens, en.effect, &eval.r);
                let half = eff
                    .params
                    .iter()
                    .zip(cur.iter().zip(&target))
                    .map(|(p, (a, b))| {
                        p.transform.to_physical(0.5 * (p.transform.to_internal(*a) + p.transform.to_internal(*b)))
                    })
                    .collect();
                (i, half)
            })
            .collect();
        self.run_jobs(state, eval, &mut entries, halves);
        entries.sort_by(|a, b| b.best().total_cmp(&a.best()));
        entries
    }

    /// Evaluates (entry, parameters) points on top of `state` and keeps each entry's best.
    fn run_jobs(&self, state: &State, eval: &Evaluation, entries: &mut [RoundEntry], jobs: Vec<(usize, Vec<f64>)>) {
        let chi2 = eval.chi2();
        let results: Vec<(usize, Vec<f64>, Option<f64>)> = jobs
            .into_par_iter()
            .map(|(i, p)| {
                let mut s = state.clone();
                s[entries[i].effect] = Some(p.clone());
                (i, p, self.prob.evaluate(&s).ok().map(|e| chi2 - e.chi2()))
            })
            .collect();
        for (i, p, d) in results {
            let Some(d) = d else { continue };
            let en = &mut entries[i];
            if en.evaluated.is_none_or(|best| d > best) {
                en.evaluated = Some(d);
                en.params = p;
            }
        }
    }

    /// Joint fit of every continuous parameter of `chosen` on top of `state` (the Jacobian at
    /// the optimum is not refreshed; the final model's is computed once at the end).
    fn joint(&self, state: &State, chosen: &[usize]) -> Result<(Vec<Free>, FitResult)> {
        let free: Vec<Free> = chosen.iter().flat_map(|&e| self.free_of(e)).collect();
        let x = self.prob.internal(state, &free);
        let f = self.prob.fit(state, &free, &x, 12, false)?;
        Ok((free, f))
    }
}

/// A fitted trial model: its free parameters, state and evaluation.
type Trial = (Vec<Free>, State, Evaluation, Option<DMatrix<f64>>);

fn k_of(effects: &[Effect], chosen: &[usize]) -> usize {
    chosen.iter().map(|&e| effects[e].dof()).sum()
}

/// χ² of the calibration observations of a state on the reporting model (for confirmation).
pub type Confirm<'c> = dyn Fn(&State) -> Result<f64> + Sync + 'c;

/// The model a round starts from.
struct Current {
    state: State,
    eval: Evaluation,
    free: Vec<Free>,
    jac: Option<DMatrix<f64>>,
    ids: Vec<usize>,
    /// Its χ² on the reporting model, when there is one.
    confirmed_chi2: Option<f64>,
}

/// A fitted proposal: the effects it adds (one, or a pair), its criterion change, its model.
struct Proposal {
    added: Vec<usize>,
    d_ebic: f64,
    trial: Trial,
}

/// What the guards say of a proposal that lowers the criterion on the fit model.
enum Admission {
    /// Passes: the reporting model's criterion change and χ², if it was confirmed there.
    Accepted(Option<(f64, f64)>),
    /// Fails a guard: the reason shown in the report and the criterion change it failed with.
    Refused(String, f64),
}

impl Ctx<'_, '_> {
    /// Number of writable candidates (the p of the criterion's search penalty).
    fn p(&self) -> usize {
        self.effects.iter().filter(|e| e.writable).count()
    }

    fn names(&self, added: &[usize]) -> String {
        added.iter().map(|&e| self.effects[e].name.as_str()).collect::<Vec<_>>().join(" + ")
    }

    /// Criterion change of growing `cur` by the proposal's effects to χ² `chi2_new`.
    fn change(&self, cur: (f64, &[usize]), added: &[usize], chi2_new: f64) -> f64 {
        let mut ids = cur.1.to_vec();
        ids.extend_from_slice(added);
        let (k_cur, k_new) = (k_of(self.effects, cur.1), k_of(self.effects, &ids));
        let (n, p) = (self.prob.n_cal(), self.p());
        criterion_change_by((cur.0, k_cur), (chi2_new, k_new), cur.1.len(), added.len(), n, p, self.opts.overdispersion)
    }

    /// Parameters of the model `ids` grown by `added`.
    fn k_with(&self, ids: &[usize], added: &[usize]) -> usize {
        k_of(self.effects, ids) + k_of(self.effects, added)
    }

    /// Overdispersion ĉ = max(1, χ²/(n − K)) of a model with χ² `chi2` and K = `k` parameters
    /// (1 without the quasi-likelihood correction), for the guards.
    fn c_hat(&self, chi2: f64, k: usize) -> f64 {
        if self.opts.overdispersion { (chi2 / (self.prob.n_cal() as f64 - k as f64).max(1.0)).max(1.0) } else { 1.0 }
    }

    /// The model `ids` from `state`: every continuous parameter of `ids` fitted jointly, or, when
    /// all of them are switches, `state` evaluated as it is.
    fn refit(&self, state: &State, ids: &[usize]) -> Result<Trial> {
        if ids.iter().any(|&e| !self.effects[e].is_switch()) {
            let (f, r) = self.joint(state, ids)?;
            let j = r.stacked_jacobian();
            Ok((f, r.state, r.eval, Some(j)))
        } else {
            Ok((Vec::new(), state.clone(), self.prob.evaluate(state)?, None))
        }
    }

    /// Fits `added` jointly with the effects already chosen, from `trial` (in parallel over the
    /// proposals); a failed fit is a note.
    fn fit_proposals(&self, cur: &Current, props: Vec<(Vec<usize>, State)>, notes: &mut Vec<String>) -> Vec<Proposal> {
        let fits: Vec<(Vec<usize>, Result<Trial>)> = props
            .into_par_iter()
            .map(|(added, trial)| {
                let mut tids = cur.ids.clone();
                tids.extend_from_slice(&added);
                let r = self.refit(&trial, &tids);
                (added, r)
            })
            .collect();
        let mut out = Vec::new();
        for (added, r) in fits {
            match r {
                Ok(t) => {
                    self.say(&format!("{} fitted: χ² {:.1} → {:.1}", self.names(&added), cur.eval.chi2(), t.2.chi2()));
                    let d_ebic = self.change((cur.eval.chi2(), &cur.ids), &added, t.2.chi2());
                    out.push(Proposal { added, d_ebic, trial: t });
                }
                Err(e) => notes.push(format!("fit with {} failed: {e}", self.names(&added))),
            }
        }
        // In order of the criterion, not of χ²: candidates differ in their number of parameters
        // (a switch 1, `pontoon_layout` 4, a pair two effects), so the best χ² need not be the
        // best criterion.
        out.sort_by(|a, b| a.d_ebic.total_cmp(&b.d_ebic));
        out
    }

    /// The guards on a proposal that lowers the criterion on the fit model: cross-validation over
    /// the groups of calibration observations, then confirmation on the reporting model.
    fn admit(&self, cur: &Current, prop: &Proposal, confirm: Option<&Confirm>) -> Result<Admission> {
        let (tfree, tstate, teval, tjac) = &prop.trial;
        let (folds, fold_names) = self.prob.folds();
        let name = self.names(&prop.added);
        if self.opts.cross_validate && folds.iter().max().is_some_and(|m| *m > 0) {
            let cv_cur = cv_chi2(&cur.eval.r, cur.jac.as_ref(), self.effects, &cur.free, &folds);
            let cv_new = cv_chi2(&teval.r, tjac.as_ref(), self.effects, tfree, &folds);
            // Less than one unit of (overdispersion-scaled) χ² on the left-out groups is no
            // evidence: an effect that only the group it was fitted to informs predicts the
            // others as the current model does, and must not enter on round-off.
            let c_hat = self.c_hat(teval.chi2(), self.k_with(&cur.ids, &prop.added));
            if (cv_cur - cv_new) / c_hat < CV_MIN_GAIN {
                self.say(&format!(
                    "{name} does not predict the left-out groups better (cross-validated χ² {cv_cur:.1} → {cv_new:.1}, ĉ {c_hat:.2}): rejected"
                ));
                let why = format!(
                    "fails cross-validation: ΔEBIC {:+.1}, but with each group ({}) left out in turn and predicted from the others the χ² of the left-out groups goes {cv_cur:.1} → {cv_new:.1} (a gain of less than {CV_MIN_GAIN} × ĉ = {c_hat:.2} is none)",
                    prop.d_ebic,
                    fold_names.join(", ")
                );
                return Ok(Admission::Refused(why, prop.d_ebic));
            }
        }
        let (Some(conf), Some(cur_c)) = (confirm, cur.confirmed_chi2) else { return Ok(Admission::Accepted(None)) };
        let new = conf(tstate)?;
        let d = self.change((cur_c, &cur.ids), &prop.added, new);
        if d < 0.0 {
            return Ok(Admission::Accepted(Some((d, new))));
        }
        self.say(&format!(
            "{name} lowers EBIC by {:.1} on the fit model but not on the reporting model (χ² {cur_c:.1} → {new:.1}, ΔEBIC {d:+.1}): rejected",
            -prop.d_ebic
        ));
        let why = format!(
            "not confirmed on the reporting model: ΔEBIC {:+.1} on the fit grid, but χ² {cur_c:.1} → {new:.1} (ΔEBIC {d:+.1}) on the reporting grid",
            prop.d_ebic
        );
        Ok(Admission::Refused(why, d))
    }

    /// Linearised Δχ² of adding the pair (`a`, `b`) to the current residuals `r`: the switches
    /// toggled, the continuous parameters of both at their joint linearised optimum (from the
    /// nominal sensitivities, as [`Ctx::predict`]). Also returns each member's parameters at
    /// the fraction `f` of that step (internal variables), for every `f` in `fractions`.
    fn predict_pair(
        &self,
        sens: &[Sensitivity],
        pair: [usize; 2],
        r: &[f64],
        fractions: &[f64],
    ) -> (f64, Vec<[Vec<f64>; 2]>) {
        let mut r0 = r.to_vec();
        let mut cols: Vec<&Sensitivity> = Vec::new();
        for e in pair {
            for s in sens.iter().filter(|s| s.effect == e) {
                if self.effects[e].is_switch() {
                    r0.iter_mut().zip(&s.column).for_each(|(x, d)| *x += d);
                } else {
                    cols.push(s);
                }
            }
        }
        let chi2: f64 = r.iter().map(|x| x * x).sum();
        let param = |s: &Sensitivity| &self.effects[s.effect].params[s.param.unwrap_or(0)];
        let j = DMatrix::from_fn(r0.len(), cols.len(), |i, c| cols[c].column[i]);
        let sig: Vec<f64> = cols.iter().map(|s| param(s).prior_sigma).collect();
        let x: Vec<f64> = cols.iter().map(|s| param(s).internal_nominal()).collect();
        let bounds: Vec<(f64, f64)> = cols.iter().map(|s| param(s).internal_bounds()).collect();
        let mut after = DVector::from_column_slice(&r0);
        let mut step = Vec::new();
        if !cols.is_empty() {
            step = linear_prediction(&r0, &j, &sig, &x, &bounds).1;
            after += &j * DVector::from_column_slice(&step);
        }
        let at = |f: f64| {
            [0, 1].map(|m| {
                cols.iter()
                    .zip(x.iter().zip(&step))
                    .filter(|(s, _)| s.effect == pair[m])
                    .map(|(s, (x, d))| param(s).transform.to_physical(x + f * d))
                    .collect()
            })
        };
        (chi2 - after.norm_squared(), fractions.iter().map(|&f| at(f)).collect())
    }

    /// Pairs of remaining candidates worth fitting when no single one passes: every pair whose
    /// linearised Δχ² exceeds the sum of its members' best single Δχ² (each masks the other:
    /// together they explain more than apart), the 3 × [`SelectOptions::pair_fits`] best of them
    /// checked by real evaluations at the linearised optimum and at half and a quarter of that
    /// step (the pair's response is rarely linear that far), sorted by the best evaluation.
    fn pair_candidates(&self, cur: &Current, entries: &[RoundEntry], sens: &[Sensitivity]) -> Vec<PairEntry> {
        const FRACTIONS: [f64; 3] = [1.0, 0.5, 0.25];
        let pool: Vec<&RoundEntry> = entries.iter().filter(|e| self.effects[e.effect].writable).collect();
        let mut pairs: Vec<(PairEntry, Vec<[Vec<f64>; 2]>)> = Vec::new();
        for (i, ea) in pool.iter().enumerate() {
            for eb in &pool[i + 1..] {
                let effects = [ea.effect, eb.effect];
                let (d, points) = self.predict_pair(sens, effects, &cur.eval.r, &FRACTIONS);
                let singles = [ea.best().max(0.0), eb.best().max(0.0)];
                if d > singles[0] + singles[1] + 1e-9 {
                    let pe = PairEntry {
                        effects,
                        singles,
                        predicted: d,
                        evaluated: None,
                        fitted: None,
                        params: points[0].clone(),
                        d_ebic: None,
                        accepted: false,
                    };
                    pairs.push((pe, points));
                }
            }
        }
        pairs.sort_by(|x, y| y.0.predicted.total_cmp(&x.0.predicted));
        pairs.truncate(3 * self.opts.pair_fits);
        let chi2 = cur.eval.chi2();
        let jobs: Vec<(usize, [Vec<f64>; 2])> =
            pairs.iter().enumerate().flat_map(|(i, (_, pts))| pts.iter().map(move |p| (i, p.clone()))).collect();
        let results: Vec<(usize, [Vec<f64>; 2], Option<f64>)> = jobs
            .into_par_iter()
            .map(|(i, pts)| {
                let mut s = cur.state.clone();
                for (m, &e) in pairs[i].0.effects.iter().enumerate() {
                    s[e] = Some(pts[m].clone());
                }
                let d = self.prob.evaluate(&s).ok().map(|ev| chi2 - ev.chi2());
                (i, pts, d)
            })
            .collect();
        for (i, pts, d) in results {
            let pe = &mut pairs[i].0;
            if let Some(d) = d.filter(|d| pe.evaluated.is_none_or(|b| *d > b)) {
                pe.evaluated = Some(d);
                pe.params = pts;
            }
        }
        let mut out: Vec<PairEntry> = pairs.into_iter().map(|(pe, _)| pe).collect();
        out.sort_by(|x, y| {
            y.evaluated.unwrap_or(f64::NEG_INFINITY).total_cmp(&x.evaluated.unwrap_or(f64::NEG_INFINITY))
        });
        out
    }
}

/// A pair of candidates examined jointly in a round where no single candidate passed.
#[derive(Debug, Clone)]
pub struct PairEntry {
    /// Indices into the effect list.
    pub effects: [usize; 2],
    /// Best single Δχ² of each member in the round (0 where it explains nothing alone).
    pub singles: [f64; 2],
    /// Linearised Δχ² of the pair, from the nominal sensitivities.
    pub predicted: f64,
    /// Δχ² evaluated at the linearised optimum.
    pub evaluated: Option<f64>,
    /// Δχ² of the joint fit with the effects already chosen.
    pub fitted: Option<f64>,
    /// Physical parameters of each member at the best known point.
    pub params: [Vec<f64>; 2],
    /// Criterion change of the fitted pair.
    pub d_ebic: Option<f64>,
    /// Whether the pair was accepted.
    pub accepted: bool,
}

/// Traces the residuals to effects and selects them (see the module doc), without confirmation.
pub fn select(prob: &Problem, effects: &[Effect], opts: &SelectOptions) -> Result<Selection> {
    select_confirmed(prob, effects, opts, None)
}

/// Bookkeeping of a selection while it runs.
struct Progress {
    cur: Current,
    chosen: Vec<Chosen>,
    unconfirmed: Vec<(usize, String)>,
    notes: Vec<String>,
}

impl Progress {
    /// Takes an admitted proposal as the new current model.
    fn accept(&mut self, prop: Proposal, confirmed: Option<(f64, f64)>) {
        let delta = self.cur.eval.chi2() - prop.trial.2.chi2();
        for &e in &prop.added {
            let with = prop.added.iter().copied().filter(|&o| o != e).collect();
            self.chosen.push(Chosen {
                effect: e,
                delta_chi2: delta,
                delta_ebic: prop.d_ebic,
                confirmed_delta_ebic: confirmed.map(|x| x.0),
                with,
            });
        }
        if let Some((_, new)) = confirmed {
            self.cur.confirmed_chi2 = Some(new);
        }
        let (free, state, eval, jac) = prop.trial;
        self.cur.ids.extend_from_slice(&prop.added);
        (self.cur.free, self.cur.state, self.cur.eval, self.cur.jac) = (free, state, eval, jac);
    }

    /// The backward step after an acceptance: every earlier effect (not among `added`) is refitted
    /// out of the model; if the model without it is as good by the criterion (adding it back
    /// would not lower EBIC), it is removed. An effect a greedy round took as a stand-in for a
    /// pair found later thus leaves again. Returns what was removed, for the report.
    fn prune(&mut self, ctx: &Ctx, added: &[usize], confirm: Option<&Confirm>) -> Result<Vec<String>> {
        let mut removed = Vec::new();
        loop {
            let old: Vec<usize> = self.cur.ids.iter().copied().filter(|e| !added.contains(e)).collect();
            let mut best: Option<(f64, usize, Trial)> = None;
            for &e in &old {
                let ids: Vec<usize> = self.cur.ids.iter().copied().filter(|&o| o != e).collect();
                let mut state = self.cur.state.clone();
                state[e] = None;
                let trial = ctx.refit(&state, &ids)?;
                let d = ctx.change((trial.2.chi2(), &ids), &[e], self.cur.eval.chi2());
                if d >= 0.0 && best.as_ref().is_none_or(|b| d > b.0) {
                    best = Some((d, e, trial));
                }
            }
            let Some((d, e, (free, state, eval, jac))) = best else { return Ok(removed) };
            let msg = format!(
                "{} removed: without it χ² {:.1} → {:.1}, and keeping it would change EBIC by {d:+.1}",
                ctx.effects[e].name,
                self.cur.eval.chi2(),
                eval.chi2()
            );
            ctx.say(&msg);
            removed.push(msg);
            if let Some(conf) = confirm.filter(|_| self.cur.confirmed_chi2.is_some()) {
                self.cur.confirmed_chi2 = Some(conf(&state)?);
            }
            self.cur.ids.retain(|&o| o != e);
            self.chosen.retain(|c| c.effect != e);
            for c in &mut self.chosen {
                c.with.retain(|&o| o != e);
            }
            (self.cur.free, self.cur.state, self.cur.eval, self.cur.jac) = (free, state, eval, jac);
        }
    }

    /// Tries the proposals in order of the criterion; accepts the first that lowers it and passes
    /// the guards. Returns whether one was accepted, and the (first effect, ΔEBIC, accepted) of
    /// the round's winner.
    fn try_in_order(
        &mut self,
        ctx: &Ctx,
        props: Vec<Proposal>,
        confirm: Option<&Confirm>,
    ) -> Result<(bool, Option<Winner>)> {
        let mut winner = None;
        for prop in props {
            let name = ctx.names(&prop.added);
            if prop.d_ebic >= 0.0 {
                ctx.say(&format!(
                    "best {name}, ΔEBIC {:+.1}: rejected ({} analyses so far)",
                    prop.d_ebic,
                    ctx.prob.eval.runs()
                ));
                winner = winner.or(Some((prop.added[0], prop.d_ebic, false)));
                return Ok((false, winner));
            }
            match ctx.admit(&self.cur, &prop, confirm)? {
                Admission::Refused(why, d) => {
                    let why = if prop.added.len() > 1 { format!("as the pair {name}: {why}") } else { why };
                    self.unconfirmed.extend(prop.added.iter().map(|&e| (e, why.clone())));
                    winner = winner.or(Some((prop.added[0], d, false)));
                }
                Admission::Accepted(confirmed) => {
                    ctx.say(&format!(
                        "best {name}, ΔEBIC {:+.1}{}: accepted ({} analyses so far)",
                        prop.d_ebic,
                        confirmed.map_or(String::new(), |(d, _)| format!(" (reporting model {d:+.1})")),
                        ctx.prob.eval.runs()
                    ));
                    let w = (prop.added[0], prop.d_ebic, true);
                    self.accept(prop, confirmed);
                    return Ok((true, Some(w)));
                }
            }
        }
        Ok((false, winner))
    }
}

/// [`select`] with every accepted effect confirmed on a second (reporting) model: the effect must
/// lower the criterion there as well (its χ² from `confirm`), or it is rejected and the next
/// fitted candidate of the round is tried.
pub fn select_confirmed(
    prob: &Problem,
    effects: &[Effect],
    opts: &SelectOptions,
    confirm: Option<&Confirm>,
) -> Result<Selection> {
    let ctx = Ctx { prob, effects, opts: opts.clone() };
    let n = prob.n_cal();
    let off: State = vec![None; effects.len()];
    let nominal = prob.evaluate(&off)?;
    let (sensitivity, notes) = ctx.sensitivities(&nominal);
    ctx.say(&format!(
        "nominal χ² = {:.1} over {n} calibration observations; sensitivities of {} candidates done ({} analyses)",
        nominal.chi2(),
        effects.len(),
        prob.eval.runs()
    ));
    let confirmed_nominal = match confirm {
        Some(c) => Some(c(&off)?),
        None => None,
    };
    let cur = Current {
        state: off.clone(),
        eval: nominal.clone(),
        free: Vec::new(),
        jac: None,
        ids: Vec::new(),
        confirmed_chi2: confirmed_nominal,
    };
    let mut run = Progress { cur, chosen: Vec::new(), unconfirmed: Vec::new(), notes };
    let mut rounds: Vec<Round> = Vec::new();
    let mut last_is_final = false;
    // Rounds are bounded as well: the backward step can remove what a round added.
    while run.chosen.len() < ctx.opts.max_effects && rounds.len() < 2 * ctx.opts.max_effects + 2 {
        let entries = ctx.rank(&run.cur.state, &run.cur.eval, &sensitivity, &run.cur.ids);
        let round_start_ids = run.cur.ids.len();
        let mut round =
            Round { chi2_before: run.cur.eval.chi2(), entries, winner: None, pairs: Vec::new(), removed: Vec::new() };
        ctx.say(&format!("round {}", rounds.len() + 1));
        let props: Vec<(Vec<usize>, State)> = (0..round.entries.len())
            .filter(|&i| effects[round.entries[i].effect].writable && round.entries[i].best() > 1e-9)
            .take(ctx.opts.fits_per_round)
            .map(|i| {
                let (b, mut trial) = (round.entries[i].effect, run.cur.state.clone());
                trial[b] = Some(round.entries[i].params.clone());
                (vec![b], trial)
            })
            .collect();
        let fitted = ctx.fit_proposals(&run.cur, props, &mut run.notes);
        let chi2 = run.cur.eval.chi2();
        for p in &fitted {
            if let Some(en) = round.entries.iter_mut().find(|en| en.effect == p.added[0]) {
                en.fitted = Some(chi2 - p.trial.2.chi2());
                en.params = p.trial.1[p.added[0]].clone().unwrap_or_default();
            }
        }
        let (mut accepted, winner) = run.try_in_order(&ctx, fitted, confirm)?;
        round.winner = winner;
        if !accepted && ctx.opts.pair_fits > 0 && run.chosen.len() + 2 <= ctx.opts.max_effects {
            let (ok, pairs) = pair_stage(&ctx, &mut run, &round.entries, &sensitivity, confirm)?;
            accepted = ok;
            round.pairs = pairs;
        }
        if accepted && ctx.opts.backward {
            let added: Vec<usize> = run.cur.ids.iter().copied().skip(round_start_ids).collect();
            round.removed = run.prune(&ctx, &added, confirm)?;
        }
        rounds.push(round);
        if !accepted {
            last_is_final = true;
            break;
        }
    }
    finish(&ctx, run, rounds, last_is_final, nominal, sensitivity, confirmed_nominal)
}

/// The pair stage of a round in which no single candidate passed: the best pairs
/// ([`Ctx::pair_candidates`]) fitted jointly with the effects already chosen and tried in order of
/// the criterion (two effects' penalty), under the same guards. Returns whether a pair was
/// accepted, and the pairs examined.
fn pair_stage(
    ctx: &Ctx,
    run: &mut Progress,
    entries: &[RoundEntry],
    sens: &[Sensitivity],
    confirm: Option<&Confirm>,
) -> Result<(bool, Vec<PairEntry>)> {
    let mut pairs = ctx.pair_candidates(&run.cur, entries, sens);
    ctx.say(&format!("no single candidate passes; {} pairs explain more than either member alone", pairs.len()));
    let props: Vec<(Vec<usize>, State)> = pairs
        .iter()
        .filter(|pe| pe.evaluated.is_some_and(|d| d > 1e-9))
        .take(ctx.opts.pair_fits)
        .map(|pe| {
            let mut trial = run.cur.state.clone();
            for (m, &e) in pe.effects.iter().enumerate() {
                trial[e] = Some(pe.params[m].clone());
            }
            (pe.effects.to_vec(), trial)
        })
        .collect();
    let fitted = ctx.fit_proposals(&run.cur, props, &mut run.notes);
    let chi2 = run.cur.eval.chi2();
    let mut masking = Vec::new();
    for p in fitted {
        let Some(pe) = pairs.iter_mut().find(|pe| pe.effects[..] == p.added[..]) else { continue };
        let gain = chi2 - p.trial.2.chi2();
        (pe.fitted, pe.d_ebic) = (Some(gain), Some(p.d_ebic));
        pe.params = [0, 1].map(|m| p.trial.1[pe.effects[m]].clone().unwrap_or_default());
        // A pair whose fitted gain is the sum of its members' single gains is two effects that
        // each failed alone, not one masking the other: the greedy verdict on each stands.
        let c_hat = ctx.c_hat(p.trial.2.chi2(), ctx.k_with(&run.cur.ids, &p.added));
        let synergy = gain - pe.singles[0] - pe.singles[1];
        if synergy / c_hat < PAIR_MIN_SYNERGY {
            let why = format!(
                "fitted as the pair {}: Δχ² {gain:.1}, no more than the members' {:.1} + {:.1} apart (ĉ {c_hat:.2}), so each failed alone and the pair is no joint effect",
                ctx.names(&p.added),
                pe.singles[0],
                pe.singles[1]
            );
            ctx.say(&format!("{}: additive, {why}", ctx.names(&p.added)));
            run.unconfirmed.extend(p.added.iter().map(|&e| (e, why.clone())));
            continue;
        }
        masking.push(p);
    }
    let (ok, _) = run.try_in_order(ctx, masking, confirm)?;
    if ok && let Some(pe) = pairs.iter_mut().find(|pe| pe.effects.iter().all(|e| run.cur.ids.contains(e))) {
        pe.accepted = true;
    }
    Ok((ok, pairs))
}

/// The final model's rejections, uncertainty and aliases.
fn finish(
    ctx: &Ctx,
    run: Progress,
    rounds: Vec<Round>,
    last_is_final: bool,
    nominal: Evaluation,
    sensitivity: Vec<Sensitivity>,
    confirmed_nominal: Option<f64>,
) -> Result<Selection> {
    let (prob, effects, opts) = (ctx.prob, ctx.effects, &ctx.opts);
    let (n, p) = (prob.n_cal(), ctx.p());
    let Progress { cur, chosen, unconfirmed, notes } = run;
    let chosen_ids = cur.ids.clone();
    let last = match rounds.last() {
        Some(r) if last_is_final => r.entries.clone(),
        _ => ctx.rank(&cur.state, &cur.eval, &sensitivity, &chosen_ids),
    };
    let k = k_of(effects, &chosen_ids);
    let crit = |delta: f64, dof: usize| {
        criterion_change(
            (cur.eval.chi2(), k),
            (cur.eval.chi2() - delta, k + dof),
            chosen_ids.len(),
            n,
            p,
            opts.overdispersion,
        )
    };
    let mut rejected = rejections(effects, &last, &sensitivity, &crit);
    for r in &mut rejected {
        if let Some((_, why)) = unconfirmed.iter().rev().find(|(e, _)| *e == r.effect) {
            r.reason = why.clone();
        }
    }
    let birge = if n > k { (cur.eval.chi2() / (n - k) as f64).sqrt().max(1.0) } else { 1.0 };
    let (covariance, jacobian) = if cur.free.is_empty() {
        (None, None)
    } else {
        let x = prob.internal(&cur.state, &cur.free);
        let (j, jp) = prob.jacobian_parts(&cur.state, &cur.free, &x, &cur.eval)?;
        (covariance_with_prior(&j, Some(&jp), effects, &cur.free).map(|c| c * (birge * birge)), Some(j))
    };
    let aliases = alias_pairs(&sensitivity, opts.alias_threshold);
    Ok(Selection {
        state: cur.state,
        eval: cur.eval,
        nominal,
        chosen,
        rejected,
        sensitivity,
        rounds,
        free: cur.free,
        covariance,
        birge,
        aliases,
        notes,
        confirmed_chi2: confirmed_nominal.zip(cur.confirmed_chi2),
        jacobian,
    })
}

/// Linearised leave-one-group-out χ²: for each fold f of the calibration residuals, the model's
/// parameters refitted without f by one Newton step from the joint optimum,
/// δ_f = (H − J_fᵀJ_f)⁻¹ J_fᵀ r_f with H = JᵀJ + diag σ_prior⁻² (the least-squares influence of
/// the fold), and the fold's residuals predicted as r_f + J_f δ_f; the sum of their squares over
/// all folds. Without fitted parameters (or Jacobian) it is χ² itself. `folds[i]` is the fold of
/// calibration residual i. Rows of `jac` beyond the n calibration residuals are model-derived
/// prior pseudo-residuals ([`FitResult::stacked_jacobian`]): part of H, never left out.
pub fn cv_chi2(r: &[f64], jac: Option<&DMatrix<f64>>, effects: &[Effect], free: &[Free], folds: &[usize]) -> f64 {
    let chi2: f64 = r.iter().map(|x| x * x).sum();
    let Some(j) = jac.filter(|j| j.ncols() == free.len() && j.nrows() >= r.len() && !free.is_empty()) else {
        return chi2;
    };
    let k = free.len();
    let mut h = j.transpose() * j;
    for (i, f) in free.iter().enumerate() {
        h[(i, i)] += effects[f.effect].params[f.param].prior_sigma.powi(-2);
    }
    let n_folds = folds.iter().max().map_or(0, |m| m + 1);
    let mut total = 0.0;
    for fold in 0..n_folds {
        let rows: Vec<usize> = (0..r.len()).filter(|&i| folds[i] == fold).collect();
        let jf = DMatrix::from_fn(rows.len(), k, |a, c| j[(rows[a], c)]);
        let rf = nalgebra::DVector::from_iterator(rows.len(), rows.iter().map(|&i| r[i]));
        let hf = &h - jf.transpose() * &jf;
        let pred = match hf.clone().cholesky() {
            Some(ch) => &rf + &jf * ch.solve(&(jf.transpose() * &rf)),
            // The other groups do not determine the parameters: no prediction beyond the fit.
            None => rf.clone(),
        };
        total += pred.norm_squared();
    }
    total
}

fn rejections(
    effects: &[Effect],
    last: &[RoundEntry],
    sens: &[Sensitivity],
    crit: &dyn Fn(f64, usize) -> f64,
) -> Vec<Rejection> {
    let mut out: Vec<Rejection> = Vec::new();
    for x in last {
        let e = x.effect;
        let eff = &effects[e];
        let (mut delta, method) = match (x.fitted, x.evaluated) {
            (Some(f), _) => (f, "fitted"),
            (None, Some(v)) if eff.is_switch() => (v, "exact"),
            (None, Some(v)) => (v, "one step"),
            (None, None) => (x.predicted, "linearised"),
        };
        let mut params = x.params.clone();
        if delta <= 0.0 && !eff.is_switch() {
            // Its best fit is the model without it.
            delta = 0.0;
            params = eff.params.iter().map(|p| p.nominal).collect();
        }
        let depends = sens.iter().filter(|s| s.effect == e).any(|s| s.column.iter().any(|v| v.abs() > 1e-12));
        let reason = if !depends {
            format!("no calibration observation depends on it ({} held out or absent)", influence_text(eff))
        } else if !eff.writable {
            "diagnostic only: not expressible in a model file".into()
        } else if delta <= 0.0 {
            "explains nothing: no improvement of χ²".into()
        } else {
            format!(
                "improvement too small for the criterion (adding it would change EBIC by {:+.1})",
                crit(delta, eff.dof())
            )
        };
        out.push(Rejection { effect: e, delta_chi2: delta, params, method, reason });
    }
    out.sort_by(|a, b| b.delta_chi2.total_cmp(&a.delta_chi2));
    out
}

fn influence_text(e: &Effect) -> &'static str {
    let i = e.influence;
    if i.std_current && !i.std_still {
        "tests with current"
    } else if i.modal && !i.std_still && !i.rao {
        "periods"
    } else {
        "the observations it acts on"
    }
}

fn alias_pairs(sens: &[Sensitivity], threshold: f64) -> Vec<(usize, usize, f64)> {
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut out = Vec::new();
    for a in 0..sens.len() {
        for b in a + 1..sens.len() {
            if sens[a].effect == sens[b].effect {
                continue;
            }
            let (na, nb) = (norm(&sens[a].column), norm(&sens[b].column));
            if na < 1e-9 || nb < 1e-9 {
                continue;
            }
            let c: f64 = sens[a].column.iter().zip(&sens[b].column).map(|(x, y)| x * y).sum::<f64>() / (na * nb);
            if c.abs() >= threshold {
                out.push((a, b, c));
            }
        }
    }
    out.sort_by(|x, y| y.2.abs().total_cmp(&x.2.abs()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ebic_penalises_search_and_parameters() {
        // C(10, 1) = 10, C(10, 2) = 45.
        assert!((ebic(0.0, 1, 1, 1, 10) - 2.0 * 10f64.ln()).abs() < 1e-12);
        assert!((ebic(5.0, 2, 100, 2, 10) - (5.0 + 2.0 * 100f64.ln() + 2.0 * 45f64.ln())).abs() < 1e-9);
        assert_eq!(ebic(3.0, 0, 50, 0, 10), 3.0);
    }

    #[test]
    fn a_pair_pays_for_both_members_at_once() {
        // Growing by two effects at once costs what growing by one and then another does.
        let (n, p) = (40, 12);
        let pair = criterion_change_by((100.0, 1), (100.0, 3), 1, 2, n, p, false);
        let steps = criterion_change((100.0, 1), (100.0, 2), 1, n, p, false)
            + criterion_change((100.0, 2), (100.0, 3), 2, n, p, false);
        assert!((pair - steps).abs() < 1e-12, "{pair} against {steps}");
        // With overdispersion the χ² change is divided by the larger model's ĉ.
        let d = criterion_change_by((200.0, 0), (111.0, 2), 0, 2, n, p, true);
        let c_hat = 111.0 / 38.0;
        let penalty = ebic(0.0, 2, n, 2, p);
        assert!((d - (-89.0 / c_hat + penalty)).abs() < 1e-12);
    }
}
