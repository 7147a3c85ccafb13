//! Retardation (memory) functions of the radiation force and the Kramers–Kronig check.
//!
//! With complex amplitudes multiplying e^{+iωt}, the radiation force of a body moving with
//! velocity Re{V e^{iωt}} is −(iω A(ω) + B(ω)) V. Cummins' equation (paper Eq. 1) writes it as
//! −A∞ u̇̇ − ∫₀ᵗ k(t−τ) u̇(τ) dτ, hence the kernel transfer function
//!
//! K(iω) = ∫₀^∞ k(t) e^{−iωt} dt = B(ω) + iω (A(ω) − A∞).
//!
//! Its real part gives B(ω) = ∫₀^∞ k(t) cos(ωt) dt and, k being causal,
//!
//! k(t) = (2/π) ∫₀^∞ B(ω) cos(ωt) dω,     A(ω) − A∞ = −(1/ω) ∫₀^∞ k(t) sin(ωt) dt.
//!
//! The paper's Eq. 2 (integrand b − iωa with e^{+iωt}) is the same relation written for the
//! e^{−iωt} convention of its time-domain code; in this crate's convention the integrand is
//! b + iωa, and both halves of the two-sided integral equal (2/π)∫₀^∞ b cos.
//!
//! Quadrature: B(ω) is interpolated linearly between the data frequencies and from B(0) = 0 to the
//! first frequency, and the interpolant is integrated exactly against cos(ωt) (Filon). Above the
//! last frequency Ω the damping is continued by a power law B(ω) = B(Ω)(Ω/ω)^n (see [`Tail`]),
//! integrated once per time on a fine geometric grid to 1000 Ω plus the leading asymptotic
//! remainder. The sine transform for Kramers–Kronig uses the same piecewise-linear Filon rule on
//! the time grid, truncated at t_max.

use std::collections::BTreeMap;
use std::f64::consts::PI;

use nalgebra::DMatrix;

use super::data::RadiationData;
use super::filon::{Trig, accumulate_weights};
use crate::error::{Error, Result};

/// Continuation of B(ω) beyond the last data frequency Ω.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tail {
    /// B = 0 above Ω (a truncated cosine transform; k(t) rings at frequency Ω).
    Truncate,
    /// B(ω) = B(Ω) (Ω/ω)^n for ω > Ω with the given n > 1 for every term.
    PowerLaw {
        /// Decay exponent n > 1 of the tail.
        exponent: f64,
    },
    /// Power law with n estimated per term from the log–log slope of |B| over the top 20 % of the
    /// data points (clamped to [2, 8], rounded to 0.5; n = 2 when the slope is undefined).
    Auto,
    /// Per DOF: n_i estimated as for `Auto` from the diagonal term B_ii, and n_ij = (n_i + n_j)/2,
    /// i.e. B(ω) = D B(Ω) D with D = diag((Ω/ω)^{n_i/2}) above Ω: a congruence, so a positive
    /// semi-definite B(Ω) stays so (a passive continuation of a coupled matrix).
    AutoPerDof,
}

/// Time grid and tail treatment of the retardation functions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RetardationOptions {
    /// Time step \[s\]; `None` chooses min(0.05, π/(20 Ω)), 40 samples per period of the highest
    /// data frequency, which keeps the piecewise-linear sine transform accurate to ~0.3 %.
    pub dt: Option<f64>,
    /// Memory length t_max \[s\]: k is evaluated on [0, t_max] and taken as zero beyond.
    pub t_max: f64,
    /// Continuation of B(ω) above the last frequency.
    pub tail: Tail,
}

impl Default for RetardationOptions {
    fn default() -> Self {
        Self { dt: None, t_max: 100.0, tail: Tail::Auto }
    }
}

/// Retardation functions k_ij(t) (units of B per second: kN/m, kN, kN·m) on a uniform time
/// grid, for all n_b × n_b terms.
#[derive(Debug, Clone)]
pub struct Retardation {
    n_dof: usize,
    time: Vec<f64>,
    /// n_t × n_b² values; column i + n_b·j holds k_ij(t).
    values: DMatrix<f64>,
    /// Tail exponent used per term (column order as `values`), `None` when truncated.
    tail_exponent: Vec<Option<f64>>,
    /// |tail part of k_ij(0)| / max_t |k_ij| per term (0 when k_ij ≡ 0).
    tail_fraction: Vec<f64>,
}

impl Retardation {
    /// Number of body DOFs n_b.
    pub fn n_dof(&self) -> usize {
        self.n_dof
    }

    /// Time grid t_m = m Δt, m = 0..=n \[s\].
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// k_ij(t_m) for all m.
    pub fn kernel(&self, i: usize, j: usize) -> &[f64] {
        let n_t = self.time.len();
        let col = i + self.n_dof * j;
        &self.values.as_slice()[col * n_t..(col + 1) * n_t]
    }

    /// Tail exponent n used for term (i, j) (`None` for a truncated tail).
    pub fn tail_exponent(&self, i: usize, j: usize) -> Option<f64> {
        self.tail_exponent[i + self.n_dof * j]
    }

    /// Share of k_ij(0) that comes from the extrapolated tail, relative to max |k_ij|: a large
    /// value means the frequency range of the data is too short for this term.
    pub fn tail_fraction(&self, i: usize, j: usize) -> f64 {
        self.tail_fraction[i + self.n_dof * j]
    }
}

/// k(t) = (2/π) ∫₀^∞ B(ω) cos(ωt) dω for every term of `data` (see the module documentation for
/// the quadrature and the tail).
pub fn retardation_functions(data: &RadiationData, opts: &RetardationOptions) -> Result<Retardation> {
    let omega = data.omega();
    let w_max = *omega.last().expect("validated non-empty");
    let dt = opts.dt.unwrap_or((PI / (20.0 * w_max)).min(0.05));
    if !(dt.is_finite() && dt > 0.0 && opts.t_max.is_finite() && opts.t_max > dt) {
        return Err(Error::input("retardation options", "dt/t_max", "need 0 < dt < t_max"));
    }
    if let Tail::PowerLaw { exponent } = opts.tail
        && !(exponent.is_finite() && exponent > 1.0)
    {
        return Err(Error::input("retardation options", "tail exponent", "must be > 1"));
    }
    let n_b = data.n_dof();
    let n_t = (opts.t_max / dt).round() as usize + 1;
    let time: Vec<f64> = (0..n_t).map(|m| m as f64 * dt).collect();

    // Nodes 0, ω₁..ω_N with B(0) = 0; columns are terms.
    let nodes: Vec<f64> = std::iter::once(0.0).chain(omega.iter().copied()).collect();
    let b_cols = DMatrix::from_fn(nodes.len(), n_b * n_b, |k, col| {
        if k == 0 { 0.0 } else { data.damping()[k - 1][(col % n_b, col / n_b)] }
    });
    let mut weights = DMatrix::zeros(n_t, nodes.len());
    let mut row = vec![0.0; nodes.len()];
    for (m, &t) in time.iter().enumerate() {
        row.fill(0.0);
        accumulate_weights(&nodes, t, Trig::Cos, &mut row);
        for (k, w) in row.iter().enumerate() {
            weights[(m, k)] = 2.0 / PI * w;
        }
    }
    let mut values = &weights * &b_cols;

    // Tail: k_tail(t) = (2/π) B(Ω) T_n(t) with T_n(t) = ∫_Ω^∞ (Ω/ω)^n cos(ωt) dω.
    let b_last: Vec<f64> = (0..n_b * n_b).map(|col| b_cols[(nodes.len() - 1, col)]).collect();
    let tail_exponent: Vec<Option<f64>> = (0..n_b * n_b)
        .map(|col| match opts.tail {
            Tail::Truncate => None,
            Tail::PowerLaw { exponent } => Some(exponent),
            Tail::Auto => Some(auto_exponent(omega, data, col % n_b, col / n_b)),
            Tail::AutoPerDof => {
                let (i, j) = (col % n_b, col / n_b);
                Some(0.5 * (auto_exponent(omega, data, i, i) + auto_exponent(omega, data, j, j)))
            }
        })
        .collect();
    let mut distinct: BTreeMap<u64, f64> = BTreeMap::new();
    for n in tail_exponent.iter().flatten() {
        distinct.insert(n.to_bits(), *n);
    }
    let exps: Vec<f64> = distinct.values().copied().collect();
    let tails = power_tail_transforms(w_max, &exps, &time);
    let mut tail_fraction = vec![0.0; n_b * n_b];
    for col in 0..n_b * n_b {
        let Some(n) = tail_exponent[col] else { continue };
        if b_last[col] == 0.0 {
            continue;
        }
        let e = exps.iter().position(|x| *x == n).expect("exponent collected above");
        let scale = 2.0 / PI * b_last[col];
        for m in 0..n_t {
            values[(m, col)] += scale * tails[e][m];
        }
        let k_max = values.column(col).amax();
        if k_max > 0.0 {
            tail_fraction[col] = (scale * tails[e][0]).abs() / k_max;
        }
    }
    Ok(Retardation { n_dof: n_b, time, values, tail_exponent, tail_fraction })
}

/// Tail exponent for term (i, j) by least squares of ln|B| against ln ω over the top 20 % of the
/// data (points with the sign of the last value only).
fn auto_exponent(omega: &[f64], data: &RadiationData, i: usize, j: usize) -> f64 {
    let n = omega.len();
    let start = n - (n / 5).max(3).min(n);
    let last = data.damping()[n - 1][(i, j)];
    let pts: Vec<(f64, f64)> = (start..n)
        .filter_map(|k| {
            let b = data.damping()[k][(i, j)];
            (b != 0.0 && b.signum() == last.signum()).then(|| (omega[k].ln(), b.abs().ln()))
        })
        .collect();
    if pts.len() < 2 {
        return 2.0;
    }
    let np = pts.len() as f64;
    let (mx, my) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x / np, b + y / np));
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + (x - mx) * (y - my), b + (x - mx).powi(2)));
    if sxx <= 0.0 {
        return 2.0;
    }
    let n_est = -sxy / sxx;
    if !n_est.is_finite() {
        return 2.0;
    }
    (n_est.clamp(2.0, 8.0) * 2.0).round() / 2.0
}

/// T_n(t) = ∫_Ω^∞ (Ω/ω)^n cos(ωt) dω for each exponent n > 1 and each t: Filon on a geometric
/// grid Ω..1000Ω (ratio ≈ 1.007) plus the remainder beyond, exact at t = 0 and to leading
/// asymptotic order −f(W) sin(Wt)/t otherwise.
fn power_tail_transforms(big_omega: f64, exponents: &[f64], time: &[f64]) -> Vec<Vec<f64>> {
    const RATIO_MAX: f64 = 1000.0;
    const N_SEG: usize = 1000;
    let nodes: Vec<f64> = (0..=N_SEG).map(|j| big_omega * RATIO_MAX.powf(j as f64 / N_SEG as f64)).collect();
    let f: Vec<Vec<f64>> = exponents.iter().map(|&n| nodes.iter().map(|w| (big_omega / w).powf(n)).collect()).collect();
    let w_end = big_omega * RATIO_MAX;
    let mut out = vec![vec![0.0; time.len()]; exponents.len()];
    let mut row = vec![0.0; nodes.len()];
    for (m, &t) in time.iter().enumerate() {
        row.fill(0.0);
        accumulate_weights(&nodes, t, Trig::Cos, &mut row);
        for (e, &n) in exponents.iter().enumerate() {
            let body: f64 = row.iter().zip(&f[e]).map(|(a, b)| a * b).sum();
            let f_end = RATIO_MAX.powf(-n);
            let rest = if t == 0.0 { f_end * w_end / (n - 1.0) } else { -f_end * (w_end * t).sin() / t };
            out[e][m] = body + rest;
        }
    }
    out
}

/// Kramers–Kronig consistency of one term (i, j).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KkTerm {
    /// Row: body DOF receiving the force.
    pub i: usize,
    /// Column: body DOF whose motion causes it.
    pub j: usize,
    /// A∞_ij used (given, or the least-squares estimate when none was given) [t, t·m, t·m²].
    pub a_inf: f64,
    /// Least-squares estimate of A∞_ij: mean over ω of A_ij(ω) + (1/ω)∫k_ij sin(ωt) dt.
    pub a_inf_kk: f64,
    /// RMS over the data frequencies of (A_ij − A∞_ij) − a_KK,ij, same unit as A.
    pub rms_error: f64,
    /// `rms_error` / RMS of (A_ij − A∞_ij) (0 when both vanish).
    pub rel_error: f64,
    /// `rms_error` / √(RMS(A_ii − A∞_ii) · RMS(A_jj − A∞_jj)): error on the scale of the
    /// diagonal terms, meaningful for small coupling terms.
    pub diag_rel_error: f64,
}

/// Kramers–Kronig check of all terms and the A∞ that goes with the data.
#[derive(Debug, Clone)]
pub struct KkCheck {
    /// A∞ to use with these data (given or estimated).
    pub a_inf: DMatrix<f64>,
    /// True when A∞ was estimated here because the data carried none.
    pub estimated: bool,
    /// Terms in column order (i fastest).
    pub terms: Vec<KkTerm>,
}

impl KkCheck {
    /// Term (i, j).
    pub fn term(&self, i: usize, j: usize) -> &KkTerm {
        &self.terms[i + self.a_inf.nrows() * j]
    }
}

/// a_KK(ω) = −(1/ω) ∫₀^{t_max} k(t) sin(ωt) dt at every data frequency, compared with
/// A(ω) − A∞; A∞ is estimated by least squares when the data do not give it.
pub fn kramers_kronig(data: &RadiationData, ret: &Retardation) -> KkCheck {
    let n_b = data.n_dof();
    let omega = data.omega();
    let time = ret.time();
    let mut weights = DMatrix::zeros(omega.len(), time.len());
    let mut row = vec![0.0; time.len()];
    for (k, &w) in omega.iter().enumerate() {
        row.fill(0.0);
        accumulate_weights(time, w, Trig::Sin, &mut row);
        for (m, v) in row.iter().enumerate() {
            weights[(k, m)] = -v / w;
        }
    }
    let a_kk = &weights * &ret.values; // n_ω × n_b²
    let nw = omega.len() as f64;
    let a_at = |k: usize, col: usize| data.added_mass()[k][(col % n_b, col / n_b)];
    let a_inf_kk: Vec<f64> =
        (0..n_b * n_b).map(|col| (0..omega.len()).map(|k| a_at(k, col) - a_kk[(k, col)]).sum::<f64>() / nw).collect();
    let a_inf = match data.a_inf() {
        Some(a) => a.clone(),
        None => DMatrix::from_fn(n_b, n_b, |i, j| a_inf_kk[i + n_b * j]),
    };
    let rms = |f: &dyn Fn(usize) -> f64| ((0..omega.len()).map(|k| f(k).powi(2)).sum::<f64>() / nw).sqrt();
    let a_rms: Vec<f64> = (0..n_b * n_b).map(|col| rms(&|k| a_at(k, col) - a_inf[(col % n_b, col / n_b)])).collect();
    let terms = (0..n_b * n_b)
        .map(|col| {
            let (i, j) = (col % n_b, col / n_b);
            let err = rms(&|k| a_at(k, col) - a_inf[(i, j)] - a_kk[(k, col)]);
            let ratio = |e: f64, r: f64| {
                if r > 0.0 {
                    e / r
                } else if e == 0.0 {
                    0.0
                } else {
                    f64::INFINITY
                }
            };
            KkTerm {
                i,
                j,
                a_inf: a_inf[(i, j)],
                a_inf_kk: a_inf_kk[col],
                rms_error: err,
                rel_error: ratio(err, a_rms[col]),
                diag_rel_error: ratio(err, (a_rms[i + n_b * i] * a_rms[j + n_b * j]).sqrt()),
            }
        })
        .collect();
    KkCheck { a_inf, estimated: data.a_inf().is_none(), terms }
}
