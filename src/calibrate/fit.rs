//! Bounded least squares: Levenberg–Marquardt on the weighted residuals plus the Gaussian prior
//! pseudo-residuals (x − x₀)/σ_prior, in the effects' internal variables, with one-sided finite
//! differences (stepping away from a bound) and an active set for parameters held at a bound.
//!
//! Model-derived priors: an effect may contribute prior pseudo-residuals computed from the model
//! with the current overrides ([`Evaluator::model_prior`]; today the mass balance of
//! `pontoon_layout`, [`super::layout`]). They are part of the objective and of its Jacobian (and
//! so of the posterior covariance), but not of χ², which stays the data's.

use super::effects::Effect;
use super::evaluate::{Evaluator, State};
use super::measured::Observation;
use super::residual;
use crate::error::{Error, Result};
use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

/// An evaluated point: internal parameters and their evaluation.
type Point = (Vec<f64>, Evaluation);

/// A fitted parameter: parameter `param` of effect `effect`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Free {
    /// Index into the effect list.
    pub effect: usize,
    /// Index of the parameter within that effect.
    pub param: usize,
}

/// The calibration problem: observations, which of them calibrate, and the evaluator.
pub struct Problem<'a> {
    /// Evaluator running the analyses for a state.
    pub eval: &'a Evaluator<'a>,
    /// The candidate effects, indexed like [`State`].
    pub effects: &'a [Effect],
    /// All observations (calibration and holdout), in residual order.
    pub obs: &'a [Observation],
    /// True for calibration observations (false: held out).
    pub mask: &'a [bool],
    /// Groups to evaluate while fitting (those with calibration observations).
    pub needed: Vec<bool>,
}

/// Model values (all observations; NaN where not evaluated) and weighted residuals of the
/// calibration observations.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// Model value of each observation (NaN where its group was not evaluated).
    pub model: Vec<f64>,
    /// Weighted residuals (model − measured)/uncertainty of the calibration observations.
    pub r: Vec<f64>,
    /// Model-derived prior pseudo-residuals ([`Evaluator::model_prior`]; empty for most states).
    pub model_prior: Vec<f64>,
}

impl Evaluation {
    /// χ² = Σ r² of the calibration residuals (without prior).
    pub fn chi2(&self) -> f64 {
        self.r.iter().map(|x| x * x).sum()
    }

    /// Σ of the model-derived prior pseudo-residuals².
    pub fn model_prior_sq(&self) -> f64 {
        self.model_prior.iter().map(|x| x * x).sum()
    }

    /// Calibration residuals followed by the model-derived prior pseudo-residuals.
    fn full(&self) -> Vec<f64> {
        self.r.iter().chain(&self.model_prior).copied().collect()
    }
}

/// Result of a fit.
#[derive(Debug, Clone)]
pub struct FitResult {
    /// Internal values of the free parameters.
    pub x: Vec<f64>,
    /// Effect state at the optimum (physical parameters).
    pub state: State,
    /// Evaluation at the optimum.
    pub eval: Evaluation,
    /// Σ prior pseudo-residual² (parameter priors and model-derived priors).
    pub prior: f64,
    /// Jacobian of the calibration residuals w.r.t. x at the optimum (n × k).
    pub jacobian: DMatrix<f64>,
    /// Jacobian of the model-derived prior pseudo-residuals w.r.t. x at the optimum (m × k).
    pub prior_jacobian: DMatrix<f64>,
    /// Number of optimiser iterations used.
    pub iterations: usize,
}

impl<'a> Problem<'a> {
    /// Builds the problem; the groups to evaluate follow from `mask`.
    pub fn new(
        eval: &'a Evaluator<'a>,
        effects: &'a [Effect],
        obs: &'a [Observation],
        mask: &'a [bool],
    ) -> Problem<'a> {
        let needed = eval.needed(mask);
        Problem { eval, effects, obs, mask, needed }
    }

    /// Cross-validation folds of the calibration residuals (in their order): each test's stds one
    /// fold, the natural periods one fold per mode family (Y, Z, RX: the letters of the label,
    /// independent evidence on different parts of the model), every other kind one fold; with
    /// the fold names.
    pub fn folds(&self) -> (Vec<usize>, Vec<String>) {
        let mut names: Vec<String> = Vec::new();
        let mut out = Vec::new();
        for (o, _) in self.obs.iter().zip(self.mask).filter(|(_, m)| **m) {
            let key = match o.kind {
                super::measured::Kind::Std => format!("stds of {}", o.case),
                super::measured::Kind::Period => format!(
                    "periods of the {} modes",
                    super::measured::parse_label(&o.label).map_or(o.label.as_str(), |(family, _)| family)
                ),
                _ => format!("{}s", o.kind.name()),
            };
            let i = names.iter().position(|n| *n == key).unwrap_or_else(|| {
                names.push(key);
                names.len() - 1
            });
            out.push(i);
        }
        (out, names)
    }

    /// Number of calibration (non-holdout) observations.
    pub fn n_cal(&self) -> usize {
        self.mask.iter().filter(|m| **m).count()
    }

    /// Evaluates a state.
    pub fn evaluate(&self, state: &State) -> Result<Evaluation> {
        let model = self.eval.evaluate(state, &self.needed)?;
        let r: Vec<f64> = self
            .obs
            .iter()
            .zip(&model)
            .zip(self.mask)
            .filter(|(_, m)| **m)
            .map(|((o, v), _)| residual::weighted(o, *v))
            .collect();
        if r.iter().any(|x| !x.is_finite()) {
            return Err(Error::Numerical("non-finite residual".into()));
        }
        let model_prior = self.eval.model_prior(state)?;
        Ok(Evaluation { model, r, model_prior })
    }

    /// `base` with the free parameters set from internal values `x`.
    pub fn state_with(&self, base: &State, free: &[Free], x: &[f64]) -> State {
        let mut s = base.clone();
        for (f, &xi) in free.iter().zip(x) {
            let e = &self.effects[f.effect];
            let p = s[f.effect].get_or_insert_with(|| e.params.iter().map(|p| p.nominal).collect());
            p[f.param] = e.params[f.param].transform.to_physical(xi);
        }
        s
    }

    /// Current internal values of the free parameters in `state` (nominal where off).
    pub fn internal(&self, state: &State, free: &[Free]) -> Vec<f64> {
        free.iter()
            .map(|f| {
                let par = &self.effects[f.effect].params[f.param];
                let p = state[f.effect].as_ref().map_or(par.nominal, |v| v[f.param]);
                par.transform.to_internal(p)
            })
            .collect()
    }

    fn prior(&self, free: &[Free], x: &[f64]) -> Vec<f64> {
        free.iter()
            .zip(x)
            .map(|(f, xi)| {
                let p = &self.effects[f.effect].params[f.param];
                (xi - p.internal_nominal()) / p.prior_sigma
            })
            .collect()
    }

    /// One-sided finite-difference Jacobian of the calibration residuals at `x` (columns in
    /// parallel). The step goes away from the nearer bound.
    pub fn jacobian(&self, base: &State, free: &[Free], x: &[f64], at: &Evaluation) -> Result<DMatrix<f64>> {
        Ok(self.jacobian_points(base, free, x, at)?.0.rows(0, at.r.len()).into_owned())
    }

    /// [`Problem::jacobian`] split into the calibration residuals' part (n × k) and the
    /// model-derived prior pseudo-residuals' part (m × k).
    pub fn jacobian_parts(
        &self,
        base: &State,
        free: &[Free],
        x: &[f64],
        at: &Evaluation,
    ) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        let full = self.jacobian_points(base, free, x, at)?.0;
        Ok(split(&full, at.r.len()))
    }

    /// The Jacobian of the calibration and model-prior residuals ((n + m) × k) and the evaluated
    /// points (x + h e_j, evaluation).
    fn jacobian_points(
        &self,
        base: &State,
        free: &[Free],
        x: &[f64],
        at: &Evaluation,
    ) -> Result<(DMatrix<f64>, Vec<Point>)> {
        let cols: Vec<Result<(Vec<f64>, Point)>> = (0..free.len())
            .into_par_iter()
            .map(|j| {
                let par = &self.effects[free[j].effect].params[free[j].param];
                let (lo, hi) = par.internal_bounds();
                let mut h = par.step;
                if x[j] + h > hi || x[j] + h < lo {
                    h = -h;
                }
                if x[j] + h > hi || x[j] + h < lo {
                    h = 0.5 * (hi - lo) * h.signum();
                }
                let mut xp = x.to_vec();
                xp[j] += h;
                let e = self.evaluate(&self.state_with(base, free, &xp))?;
                let mut col: Vec<f64> = e.r.iter().zip(&at.r).map(|(a, b)| (a - b) / h).collect();
                if e.model_prior.len() == at.model_prior.len() {
                    col.extend(e.model_prior.iter().zip(&at.model_prior).map(|(a, b)| (a - b) / h));
                } else {
                    // A model prior that appears with the step (from an off state): no derivative.
                    col.extend(std::iter::repeat_n(0.0, at.model_prior.len()));
                }
                Ok((col, (xp, e)))
            })
            .collect();
        let n = at.r.len() + at.model_prior.len();
        let mut jac = DMatrix::zeros(n, free.len());
        let mut points = Vec::with_capacity(free.len());
        for (j, c) in cols.into_iter().enumerate() {
            let (c, point) = c?;
            for i in 0..n {
                jac[(i, j)] = c[i];
            }
            points.push(point);
        }
        Ok((jac, points))
    }

    fn cost(&self, free: &[Free], e: &Evaluation, x: &[f64]) -> f64 {
        e.chi2() + e.model_prior_sq() + self.prior(free, x).iter().map(|p| p * p).sum::<f64>()
    }

    /// Bounded Levenberg–Marquardt from internal start `x0` with `free` parameters on top of
    /// `base` (other effects fixed). The Jacobian is refreshed by finite differences at the start,
    /// after a failed step following Broyden rank-one updates, and at the optimum (for the
    /// covariance, if `final_jacobian`; otherwise the last, possibly Broyden-updated, one is
    /// returned); a finite-difference point better than the current one is taken as a step.
    pub fn fit(
        &self,
        base: &State,
        free: &[Free],
        x0: &[f64],
        max_iterations: usize,
        final_jacobian: bool,
    ) -> Result<FitResult> {
        let bounds: Vec<(f64, f64)> =
            free.iter().map(|f| self.effects[f.effect].params[f.param].internal_bounds()).collect();
        let sig: Vec<f64> = free.iter().map(|f| self.effects[f.effect].params[f.param].prior_sigma).collect();
        let steps: Vec<f64> = free.iter().map(|f| self.effects[f.effect].params[f.param].step.abs()).collect();
        let k = free.len();
        let mut x: Vec<f64> = x0.iter().zip(&bounds).map(|(v, b)| v.clamp(b.0, b.1)).collect();
        let mut ev = self.evaluate(&self.state_with(base, free, &x))?;
        let mut c = self.cost(free, &ev, &x);
        let (mut jac, pts) = self.jacobian_points(base, free, &x, &ev)?;
        let mut fresh = true;
        let mut jac_at = x.clone();
        let best =
            pts.into_iter().map(|(xp, ep)| (self.cost(free, &ep, &xp), xp, ep)).min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((cp, xp, ep)) = best.filter(|b| b.0 < c) {
            c = cp;
            x = xp;
            ev = ep;
            fresh = false;
        }
        let mut lambda = 1e-3;
        let mut iterations = 0;
        while iterations < max_iterations {
            iterations += 1;
            let pr = self.prior(free, &x);
            let r = DVector::from_column_slice(&ev.full());
            let mut a = jac.transpose() * &jac;
            let mut g = jac.transpose() * &r;
            for i in 0..k {
                a[(i, i)] += 1.0 / (sig[i] * sig[i]);
                g[i] += pr[i] / sig[i];
            }
            // Active set: a parameter at a bound whose descent direction points outside is held.
            let active: Vec<bool> =
                (0..k).map(|i| !((x[i] <= bounds[i].0 && g[i] > 0.0) || (x[i] >= bounds[i].1 && g[i] < 0.0))).collect();
            let mut step: Option<(Vec<f64>, Evaluation, f64)> = None;
            let mut tiny = false;
            while lambda < 1e8 {
                let Some(delta) = damped_step(&a, &g, &active, lambda) else {
                    lambda *= 10.0;
                    continue;
                };
                let xn: Vec<f64> = (0..k).map(|i| (x[i] + delta[i]).clamp(bounds[i].0, bounds[i].1)).collect();
                if (0..k).all(|i| (xn[i] - x[i]).abs() < 0.02 * steps[i]) {
                    tiny = true;
                    break;
                }
                match self.evaluate(&self.state_with(base, free, &xn)) {
                    Ok(en) if self.cost(free, &en, &xn) < c => {
                        let cn = self.cost(free, &en, &xn);
                        step = Some((xn, en, cn));
                        lambda = (lambda / 4.0).max(1e-9);
                        break;
                    }
                    _ if !fresh => break,
                    _ => lambda *= 4.0,
                }
            }
            let Some((xn, en, cn)) = step else {
                if fresh || tiny {
                    break;
                }
                // The Broyden-updated Jacobian failed: refresh it and try again.
                jac = self.jacobian_points(base, free, &x, &ev)?.0;
                jac_at = x.clone();
                fresh = true;
                continue;
            };
            let rel = (c - cn) / c.max(1e-300);
            let small = (0..k).all(|i| (xn[i] - x[i]).abs() < 0.2 * steps[i]);
            broyden(&mut jac, &x, &xn, &ev.full(), &en.full());
            fresh = false;
            x = xn;
            ev = en;
            c = cn;
            if rel < 1e-5 || (small && rel < 1e-3) {
                break;
            }
        }
        if final_jacobian && (!fresh || jac_at != x) {
            jac = self.jacobian_points(base, free, &x, &ev)?.0;
        }
        let state = self.state_with(base, free, &x);
        let prior = self.prior(free, &x).iter().map(|p| p * p).sum::<f64>() + ev.model_prior_sq();
        let (jacobian, prior_jacobian) = split(&jac, ev.r.len());
        Ok(FitResult { x, state, eval: ev, prior, jacobian, prior_jacobian, iterations })
    }
}

impl FitResult {
    /// The Jacobian of the calibration residuals with the model-prior rows below it ((n + m) × k).
    pub fn stacked_jacobian(&self) -> DMatrix<f64> {
        let (n, m, k) = (self.jacobian.nrows(), self.prior_jacobian.nrows(), self.jacobian.ncols());
        DMatrix::from_fn(n + m, k, |i, j| if i < n { self.jacobian[(i, j)] } else { self.prior_jacobian[(i - n, j)] })
    }
}

/// The first `n` rows and the rest.
fn split(full: &DMatrix<f64>, n: usize) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = n.min(full.nrows());
    (full.rows(0, n).into_owned(), full.rows(n, full.nrows() - n).into_owned())
}

/// Broyden rank-one update J ← J + (Δr − J Δx) Δxᵀ / (Δxᵀ Δx).
fn broyden(jac: &mut DMatrix<f64>, x: &[f64], xn: &[f64], r: &[f64], rn: &[f64]) {
    let dx = DVector::from_iterator(x.len(), x.iter().zip(xn).map(|(a, b)| b - a));
    let nn = dx.norm_squared();
    if nn <= 0.0 {
        return;
    }
    let dr = DVector::from_iterator(r.len(), r.iter().zip(rn).map(|(a, b)| b - a));
    let u = (dr - &*jac * &dx) / nn;
    *jac += u * dx.transpose();
}

/// Solves (A + λ diag A) δ = −g over the active parameters (δ = 0 for held ones).
fn damped_step(a: &DMatrix<f64>, g: &DVector<f64>, active: &[bool], lambda: f64) -> Option<Vec<f64>> {
    let idx: Vec<usize> = (0..active.len()).filter(|&i| active[i]).collect();
    let mut out = vec![0.0; active.len()];
    if idx.is_empty() {
        return Some(out);
    }
    let m = DMatrix::from_fn(idx.len(), idx.len(), |i, j| {
        a[(idx[i], idx[j])] + if i == j { lambda * a[(idx[i], idx[i])].max(1e-12) } else { 0.0 }
    });
    let rhs = DVector::from_iterator(idx.len(), idx.iter().map(|&i| -g[i]));
    let d = m.cholesky()?.solve(&rhs);
    for (k, &i) in idx.iter().enumerate() {
        out[i] = d[k];
    }
    Some(out)
}

/// Posterior covariance (JᵀJ + diag σ_prior⁻²)⁻¹ of the internal parameters.
pub fn covariance(jac: &DMatrix<f64>, effects: &[Effect], free: &[Free]) -> Option<DMatrix<f64>> {
    covariance_with_prior(jac, None, effects, free)
}

/// Posterior covariance (JᵀJ + J_pᵀJ_p + diag σ_prior⁻²)⁻¹ with the Jacobian J_p of the
/// model-derived prior pseudo-residuals (if any).
pub fn covariance_with_prior(
    jac: &DMatrix<f64>,
    prior_jac: Option<&DMatrix<f64>>,
    effects: &[Effect],
    free: &[Free],
) -> Option<DMatrix<f64>> {
    let mut a = jac.transpose() * jac;
    if let Some(p) = prior_jac.filter(|p| p.ncols() == jac.ncols() && p.nrows() > 0) {
        a += p.transpose() * p;
    }
    for (i, f) in free.iter().enumerate() {
        let s = effects[f.effect].params[f.param].prior_sigma;
        a[(i, i)] += 1.0 / (s * s);
    }
    a.try_inverse()
}

/// Linearised best reduction of Σr² from columns `j` (n × k) with the prior σ, bounded: the
/// predicted Δχ² and step δ (internal units) from x at `x0`.
pub fn linear_prediction(
    r: &[f64],
    j: &DMatrix<f64>,
    sigma: &[f64],
    x: &[f64],
    bounds: &[(f64, f64)],
) -> (f64, Vec<f64>) {
    let k = j.ncols();
    let rv = DVector::from_column_slice(r);
    let mut a = j.transpose() * j;
    for i in 0..k {
        a[(i, i)] += 1.0 / (sigma[i] * sigma[i]);
    }
    let g = j.transpose() * &rv;
    let Some(d) = a.cholesky().map(|c| c.solve(&(-&g))) else { return (0.0, vec![0.0; k]) };
    let d: Vec<f64> = (0..k).map(|i| (x[i] + d[i]).clamp(bounds[i].0, bounds[i].1) - x[i]).collect();
    let after = &rv + j * DVector::from_column_slice(&d);
    (rv.norm_squared() - after.norm_squared(), d)
}
