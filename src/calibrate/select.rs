//! Tracing and greedy forward selection of effects.
//!
//! 1. Sensitivity: at the nominal model, the change of every calibration residual for every
//!    effect (one-sided finite difference per parameter, scaled to one prior σ; a switch: its
//!    toggled state).
//! 2. Each round ranks the remaining candidates by the Δχ² they explain on top of the current
//!    model: linearised from the nominal sensitivities, then checked by one real evaluation each
//!    (at the linearised optimum; at the scan values of effects whose first derivative vanishes at
//!    the nominal value by symmetry, such as a direction offset from beam sea; a switch toggled).
//!    The best two are fitted jointly with the effects already chosen (bounded Levenberg–Marquardt,
//!    [`super::fit`]); the better fit is accepted if the criterion improves, else the search stops. Rejected candidates keep the improvement they
//!    offered on top of the final model.
//! 3. Criterion: the extended BIC (Chen & Chen 2008, γ = 1),
//!    EBIC = χ² + K ln n + 2 ln C(p, m), with χ² the weighted residual sum of squares of the n
//!    calibration observations, K the fitted parameters (a switch counts 1), m the number of chosen
//!    effects and p the number of candidates: BIC plus a penalty for having searched p
//!    candidates, so that noise alone rarely adds an effect. By default the χ² change is divided
//!    by the overdispersion ĉ = max(1, χ²/(n − K)) of the larger model (quasi-likelihood, as in
//!    QAIC): if the data scatter beyond their stated uncertainties, an effect must explain more than
//!    that scatter to be added ([`criterion_change`]).
//! 4. Guards on the winner of a round (the next fitted candidate is tried if it fails):
//!    cross-validation — with each group of calibration observations (each test's stds, the
//!    periods) left out in turn and predicted from the others, the larger model must predict
//!    the left-out groups better than the current one, by at least [`CV_MIN_GAIN`] ([`cv_chi2`],
//!    linearised; the periods are one group per mode family); confirmation —
//!    evaluated on the reporting model, it must lower the criterion there too
//!    ([`select_confirmed`]). An effect that one group wants and another refuses thus does not
//!    enter, and a fit grid's bias cannot.

use super::effects::Effect;

/// Least decrease of the cross-validated χ² (divided by the overdispersion) for a winner to pass
/// the cross-validation guard: one observation's variance.
pub const CV_MIN_GAIN: f64 = 1.0;
use super::evaluate::State;
use super::fit::{Evaluation, FitResult, Free, Problem, covariance_with_prior, linear_prediction};
use crate::error::Result;
use nalgebra::DMatrix;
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

/// Log of one selection round.
#[derive(Debug, Clone)]
pub struct Round {
    /// χ² of the round's starting model.
    pub chi2_before: f64,
    /// Standing of every candidate examined in the round.
    pub entries: Vec<RoundEntry>,
    /// Winner, its EBIC change and whether it was accepted.
    pub winner: Option<(usize, f64, bool)>,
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
    let ((chi2_cur, k_cur), (chi2_new, k_new)) = (cur, new);
    let c_hat = if overdispersion && n > k_new { (chi2_new / (n - k_new) as f64).max(1.0) } else { 1.0 };
    let penalty = ebic(0.0, k_new, n, m_cur + 1, p) - ebic(0.0, k_cur, n, m_cur, p);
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

/// Traces the residuals to effects and selects them (see the module doc), without confirmation.
pub fn select(prob: &Problem, effects: &[Effect], opts: &SelectOptions) -> Result<Selection> {
    select_confirmed(prob, effects, opts, None)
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
    let p = effects.iter().filter(|e| e.writable).count();
    let off: State = vec![None; effects.len()];
    let nominal = prob.evaluate(&off)?;
    let (sensitivity, mut notes) = ctx.sensitivities(&nominal);
    ctx.say(&format!(
        "nominal χ² = {:.1} over {n} calibration observations; sensitivities of {} candidates done ({} analyses)",
        nominal.chi2(),
        effects.len(),
        prob.eval.runs()
    ));
    let mut state = off.clone();
    let mut eval = nominal.clone();
    let mut chosen: Vec<Chosen> = Vec::new();
    let mut rounds: Vec<Round> = Vec::new();
    let mut free: Vec<Free> = Vec::new();
    let mut last_is_final = false;
    let mut unconfirmed: Vec<(usize, String)> = Vec::new();
    let mut cur_jac: Option<DMatrix<f64>> = None;
    let (folds, fold_names) = prob.folds();
    let mut confirmed_chi2 = match confirm {
        Some(c) => Some(c(&off)?),
        None => None,
    };
    let confirmed_nominal = confirmed_chi2;
    while chosen.len() < ctx.opts.max_effects {
        let ids: Vec<usize> = chosen.iter().map(|c| c.effect).collect();
        let mut entries = ctx.rank(&state, &eval, &sensitivity, &ids);
        let mut round = Round { chi2_before: eval.chi2(), entries: Vec::new(), winner: None };
        let mut accepted = false;
        let order: Vec<usize> = (0..entries.len())
            .filter(|&i| effects[entries[i].effect].writable && entries[i].best() > 1e-9)
            .take(ctx.opts.fits_per_round)
            .collect();
        // Fit the best few jointly with the effects already chosen (in parallel), keep the best.
        let fits: Vec<(usize, Result<Trial>)> = order
            .par_iter()
            .map(|&i| {
                let b = entries[i].effect;
                let mut trial = state.clone();
                trial[b] = Some(entries[i].params.clone());
                let mut tids = ids.clone();
                tids.push(b);
                let r = if tids.iter().any(|&e| !effects[e].is_switch()) {
                    ctx.joint(&trial, &tids).map(|(f, r)| {
                        let j = r.stacked_jacobian();
                        (f, r.state, r.eval, Some(j))
                    })
                } else {
                    prob.evaluate(&trial).map(|ev| (Vec::new(), trial.clone(), ev, None))
                };
                (i, r)
            })
            .collect();
        let mut fitted: Vec<(usize, Trial)> = Vec::new();
        for (i, r) in fits {
            let b = entries[i].effect;
            match r {
                Ok((f, s, ev, jac)) => {
                    entries[i].fitted = Some(eval.chi2() - ev.chi2());
                    entries[i].params = s[b].clone().unwrap_or_default();
                    ctx.say(&format!(
                        "round {}: {} fitted: χ² {:.1} → {:.1}",
                        rounds.len() + 1,
                        effects[b].name,
                        eval.chi2(),
                        ev.chi2()
                    ));
                    fitted.push((i, (f, s, ev, jac)));
                }
                Err(e) => notes.push(format!("fit with {} failed: {e}", effects[b].name)),
            }
        }
        // In order of the criterion, not of χ²: candidates differ in their number of parameters
        // (a switch 1, `pontoon_layout` 4), so the best χ² need not be the best criterion.
        let k_cur = k_of(effects, &ids);
        let mut ranked: Vec<(f64, usize, Trial)> = fitted
            .into_iter()
            .map(|(i, t)| {
                let k_new = k_cur + effects[entries[i].effect].dof();
                let d = criterion_change(
                    (eval.chi2(), k_cur),
                    (t.2.chi2(), k_new),
                    ids.len(),
                    n,
                    p,
                    ctx.opts.overdispersion,
                );
                (d, i, t)
            })
            .collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        // The best fit that lowers the criterion on the fit model and, with a confirming
        // (reporting) model, there too; a winner that is not confirmed gives way to the next.
        for (d_ebic, i, (tfree, tstate, teval, tjac)) in ranked {
            let b = entries[i].effect;
            let mut tids = ids.clone();
            tids.push(b);
            let k_new = k_of(effects, &tids);
            if d_ebic >= 0.0 {
                ctx.say(&format!(
                    "round {}: best {}, ΔEBIC {:+.1}: rejected ({} analyses so far)",
                    rounds.len() + 1,
                    effects[b].name,
                    d_ebic,
                    prob.eval.runs()
                ));
                if round.winner.is_none() {
                    round.winner = Some((b, d_ebic, false));
                }
                break;
            }
            if ctx.opts.cross_validate && folds.iter().max().is_some_and(|m| *m > 0) {
                let cv_cur = cv_chi2(&eval.r, cur_jac.as_ref(), effects, &free, &folds);
                let cv_new = cv_chi2(&teval.r, tjac.as_ref(), effects, &tfree, &folds);
                // Less than one unit of (overdispersion-scaled) χ² on the left-out groups is no
                // evidence: an effect that only the group it was fitted to informs predicts the
                // others as the current model does, and must not enter on round-off.
                let c_hat = if ctx.opts.overdispersion {
                    (teval.chi2() / (n as f64 - k_new as f64).max(1.0)).max(1.0)
                } else {
                    1.0
                };
                if (cv_cur - cv_new) / c_hat < CV_MIN_GAIN {
                    ctx.say(&format!(
                        "round {}: {} does not predict the left-out groups better (cross-validated χ² {cv_cur:.1} → {cv_new:.1}, ĉ {c_hat:.2}): rejected",
                        rounds.len() + 1,
                        effects[b].name
                    ));
                    unconfirmed.push((
                        b,
                        format!(
                            "fails cross-validation: ΔEBIC {d_ebic:+.1}, but with each group ({}) left out in turn and predicted from the others the χ² of the left-out groups goes {cv_cur:.1} → {cv_new:.1} (a gain of less than {CV_MIN_GAIN} × ĉ = {c_hat:.2} is none)",
                            fold_names.join(", ")
                        ),
                    ));
                    if round.winner.is_none() {
                        round.winner = Some((b, d_ebic, false));
                    }
                    continue;
                }
            }
            let mut d_confirm = None;
            if let (Some(conf), Some(cur)) = (confirm, confirmed_chi2) {
                let new = conf(&tstate)?;
                let d = criterion_change((cur, k_cur), (new, k_new), ids.len(), n, p, ctx.opts.overdispersion);
                d_confirm = Some((d, cur, new));
            }
            if let Some((d, cur, new)) = d_confirm.filter(|x| x.0 >= 0.0) {
                ctx.say(&format!(
                    "round {}: {} lowers EBIC by {:.1} on the fit model but not on the reporting model (χ² {cur:.1} → {new:.1}, ΔEBIC {d:+.1}): rejected",
                    rounds.len() + 1,
                    effects[b].name,
                    -d_ebic
                ));
                unconfirmed.push((
                    b,
                    format!(
                        "not confirmed on the reporting model: ΔEBIC {d_ebic:+.1} on the fit grid, but χ² {cur:.1} → {new:.1} (ΔEBIC {d:+.1}) on the reporting grid"
                    ),
                ));
                if round.winner.is_none() {
                    round.winner = Some((b, d, false));
                }
                continue;
            }
            ctx.say(&format!(
                "round {}: best {}, ΔEBIC {:+.1}{}: accepted ({} analyses so far)",
                rounds.len() + 1,
                effects[b].name,
                d_ebic,
                d_confirm.map_or(String::new(), |(d, _, _)| format!(" (reporting model {d:+.1})")),
                prob.eval.runs()
            ));
            round.winner = Some((b, d_ebic, true));
            chosen.push(Chosen {
                effect: b,
                delta_chi2: eval.chi2() - teval.chi2(),
                delta_ebic: d_ebic,
                confirmed_delta_ebic: d_confirm.map(|x| x.0),
            });
            if let Some((_, _, new)) = d_confirm {
                confirmed_chi2 = Some(new);
            }
            state = tstate;
            eval = teval;
            free = tfree;
            cur_jac = tjac;
            accepted = true;
            break;
        }
        round.entries = entries;
        rounds.push(round);
        if !accepted {
            last_is_final = true;
            break;
        }
    }
    let chosen_ids: Vec<usize> = chosen.iter().map(|c| c.effect).collect();
    let last = match rounds.last() {
        Some(r) if last_is_final => r.entries.clone(),
        _ => ctx.rank(&state, &eval, &sensitivity, &chosen_ids),
    };
    let k = k_of(effects, &chosen_ids);
    let crit = |delta: f64, dof: usize| {
        criterion_change((eval.chi2(), k), (eval.chi2() - delta, k + dof), chosen_ids.len(), n, p, opts.overdispersion)
    };
    let mut rejected = rejections(effects, &last, &sensitivity, &crit);
    for r in &mut rejected {
        if let Some((_, why)) = unconfirmed.iter().rev().find(|(e, _)| *e == r.effect) {
            r.reason = why.clone();
        }
    }
    let birge = if n > k { (eval.chi2() / (n - k) as f64).sqrt().max(1.0) } else { 1.0 };
    let (covariance, jacobian) = if free.is_empty() {
        (None, None)
    } else {
        let x = prob.internal(&state, &free);
        let (j, jp) = prob.jacobian_parts(&state, &free, &x, &eval)?;
        (covariance_with_prior(&j, Some(&jp), effects, &free).map(|c| c * (birge * birge)), Some(j))
    };
    let aliases = alias_pairs(&sensitivity, opts.alias_threshold);
    Ok(Selection {
        state,
        eval,
        nominal,
        chosen,
        rejected,
        sensitivity,
        rounds,
        free,
        covariance,
        birge,
        aliases,
        notes,
        confirmed_chi2: confirmed_nominal.zip(confirmed_chi2),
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
}
