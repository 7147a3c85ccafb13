//! Radiation data prepared for the state-space fit: the pontoons' A(ω), B(ω) in body axes,
//! made reciprocal, with an A∞ consistent with them and a causal continuation above the
//! database's frequency range.
//!
//! Why a continuation: the database ends at Ω = 3 rad/s, but the reduced bridge has modes up to
//! ~9 rad/s. Fitted to in-band data only, vector fitting may place lightly damped poles just
//! above Ω, i.e. negative radiation damping there (−70 % of the peak heave damping at 4 rad/s
//! was observed), and the undamped reduced bridge then gains energy. The continuation comes from
//! the retardation function itself: k(t) = (2/π)∫B cos ωt dω with the power-law tail of B
//! ([`retardation`](crate::timedomain::core::retardation)), and
//! K(iω) = ∫₀^{t_max} k(t) e^{−iωt} dt (piecewise-linear Filon) above Ω, which is causal and
//! consistent with the data by construction.
//!
//! Why A∞ from Kramers–Kronig: the kernel transfer function K(iω) = B + iω(A − A∞) must vanish
//! as ω → ∞; an A∞ off by ΔA adds −iωΔA, which no strictly proper fit can follow, so the fit
//! would trade in-band accuracy for it. The least-squares A∞ of [`kramers_kronig`] makes the
//! data consistent (the database's A∞ differs by 1–4 % on the diagonal for the paper's pontoon);
//! both are reported.
//!
//! Coupled multi-body databases ([`prepare_coupled`]): the inter-body terms hold waves
//! travelling between the bodies (delays up to ~300 s for the bridge's farthest pair at
//! 2 rad/s) and oscillate in ω faster than the database grid resolves (0.04 rad/s, see the
//! database README). Fitted directly, neither the database values at its frequencies (a rational
//! function through them swings between the points and is strongly non-passive) nor values
//! resampled from the database interpolant (PCHIP on Re and Im separately, not causal: ~17 %
//! irreducible misfit) give a usable model. The coupled path therefore follows the paper's Eq. 2
//! literally: k(t) = (2/π)∫B(ω) cos ωt dω from the database's B at its own frequencies (linear
//! between them, B(0) = 0, power-law tail above Ω with per-DOF exponents, [`Tail::AutoPerDof`],
//! which keeps the continued damping matrix positive semi-definite; t_max = 400 s), and the fit target is the
//! transform of that kernel, K_c(iω) = ∫₀^{t_max} k e^{−iωt} dt, on a dense grid over (0, 3Ω]. K_c
//! is causal by construction and Re K_c is the interpolated B, a convex combination of the
//! database's positive semi-definite damping matrices, hence passive. The added mass it implies,
//! A∞ + Im K_c/ω, equals the database's to within the Kramers–Kronig consistency of the data
//! (reported), with A∞ the least-squares Kramers–Kronig estimate for every term.

use nalgebra::DMatrix;

use crate::C64;
use crate::error::Result;
use crate::hydro::PontoonHydro;
use crate::timedomain::core::data::RadiationData;
use crate::timedomain::core::filon::{Trig, accumulate_weights};
use crate::timedomain::core::retardation::{
    KkCheck, Retardation, RetardationOptions, Tail, kramers_kronig, retardation_functions,
};

/// Which infinite-frequency added mass the time-domain model uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AInfSource {
    /// The Kramers–Kronig least-squares estimate, consistent with A(ω), B(ω) (default).
    #[default]
    KramersKronig,
    /// The database's A∞ (falls back to the estimate when the database has none).
    Database,
}

/// Sampling and continuation of the radiation data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitDataOptions {
    /// Equally spaced frequencies over the database range.
    pub n_omega: usize,
    /// Continue the data to this multiple of the last database frequency (≤ 1: none).
    pub tail_factor: f64,
    /// Number of continuation frequencies (geometric spacing).
    pub tail_points: usize,
    /// Which A∞ the model uses.
    pub a_inf: AInfSource,
    /// Coupled databases: include the database's own values at its frequencies in the fit data
    /// (besides the causal completion elsewhere), see [`prepare_coupled`].
    pub knot_values: bool,
}

impl Default for FitDataOptions {
    fn default() -> Self {
        Self { n_omega: 200, tail_factor: 3.0, tail_points: 20, a_inf: AInfSource::KramersKronig, knot_values: false }
    }
}

/// The prepared data and the consistency check behind them.
#[derive(Debug, Clone)]
pub struct FitData {
    /// Data to fit (database band plus continuation), body axes, with the chosen A∞.
    pub data: RadiationData,
    /// Last database frequency Ω [rad/s].
    pub omega_data_max: f64,
    /// Kramers–Kronig check of the in-band data against the database's A∞ (or the estimate).
    pub kramers_kronig: KkCheck,
    /// The database's A∞ in body axes, if it has one.
    pub a_inf_database: Option<DMatrix<f64>>,
}

/// Prepares the fit data of all pontoons: A_b = T A_node Tᵀ (symmetrised) sampled over the
/// database range, A∞ and the causal continuation (see the module documentation).
pub fn prepare(hydro: &PontoonHydro, t: &DMatrix<f64>, opts: &FitDataOptions) -> Result<FitData> {
    let (lo, hi) = hydro.omega_range();
    let lo = lo.max(1e-3 * hi);
    let n = opts.n_omega.max(4);
    let mut omega: Vec<f64> = (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect();
    // Symmetrised: reciprocity (A_ij = A_ji, B_ij = B_ji) holds for the exact potential-flow
    // problem; the BEM data break it slightly (a few % on small coupling terms), and a
    // non-symmetric mass would make the coupling non-conservative in the time domain.
    let to_body = |x: &DMatrix<f64>| {
        let y = t * x * t.transpose();
        (&y + y.transpose()) * 0.5
    };
    let (mut added, mut damping) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for &w in &omega {
        let r = hydro.radiation(w)?;
        added.push(to_body(&r.added_mass));
        damping.push(to_body(&r.damping));
    }
    let a_inf_database = hydro.added_mass_inf().map(|a| to_body(&a));
    let band = RadiationData::new(omega.clone(), added.clone(), damping.clone(), a_inf_database.clone())?;
    let ret = retardation_functions(&band, &RetardationOptions::default())?;
    let kk = kramers_kronig(&band, &ret);
    let nb = band.n_dof();
    let estimate = DMatrix::from_fn(nb, nb, |i, j| kk.term(i, j).a_inf_kk);
    let estimate = (&estimate + estimate.transpose()) * 0.5;
    let a_inf = match (opts.a_inf, &a_inf_database) {
        (AInfSource::Database, Some(a)) => a.clone(),
        _ => estimate,
    };
    if opts.tail_factor > 1.0 && opts.tail_points > 0 {
        for k in 1..=opts.tail_points {
            let w = hi * opts.tail_factor.powf(k as f64 / opts.tail_points as f64);
            let kw = transfer_from_kernel(&ret, w);
            omega.push(w);
            added.push(DMatrix::from_fn(nb, nb, |i, j| a_inf[(i, j)] + kw[(i, j)].im / w));
            damping.push(kw.map(|z| z.re));
        }
    }
    let data = RadiationData::new(omega, added, damping, Some(a_inf))?;
    Ok(FitData { data, omega_data_max: hi, kramers_kronig: kk, a_inf_database })
}

/// Prepares the fit data of a coupled database (module documentation): all n_b × n_b terms in
/// body axes (`t`: node → body force transform), from the database's B at its frequencies
/// `knots` [rad/s]; `opts.n_omega` equally spaced frequencies on (0, Ω] plus the continuation.
pub fn prepare_coupled(
    hydro: &PontoonHydro,
    t: &DMatrix<f64>,
    knots: &[f64],
    opts: &FitDataOptions,
) -> Result<FitData> {
    let (lo, hi) = hydro.omega_range();
    let tol = 1e-6 * hi;
    let mut grid: Vec<f64> = knots.iter().copied().filter(|w| *w >= lo - tol && *w <= hi + tol).collect();
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    let to_body = |x: &DMatrix<f64>| {
        let y = t * x * t.transpose();
        (&y + y.transpose()) * 0.5
    };
    let (mut added, mut damping) = (Vec::with_capacity(grid.len()), Vec::with_capacity(grid.len()));
    for &w in &grid {
        let r = hydro.radiation(w)?;
        added.push(to_body(&r.added_mass));
        damping.push(to_body(&r.damping));
    }
    let a_inf_database = hydro.added_mass_inf().map(|a| to_body(&a));
    let band = RadiationData::new(grid, added, damping, a_inf_database.clone())?;
    let ret = retardation_functions(
        &band,
        &RetardationOptions { t_max: 400.0, tail: Tail::AutoPerDof, ..Default::default() },
    )?;
    let kk = kramers_kronig(&band, &ret);
    let nb = band.n_dof();
    let a_inf = match (opts.a_inf, &a_inf_database) {
        (AInfSource::Database, Some(a)) => a.clone(),
        _ => {
            let e = DMatrix::from_fn(nb, nb, |i, j| kk.term(i, j).a_inf_kk);
            (&e + e.transpose()) * 0.5
        }
    };
    let n = opts.n_omega.max(4);
    let knots = band.omega();
    let is_knot = |w: f64| knots.iter().any(|k| (k - w).abs() <= 1e-9 * w);
    let mut omega: Vec<f64> = (1..=n).map(|k| hi * k as f64 / n as f64).filter(|w| !is_knot(*w)).collect();
    if opts.knot_values {
        omega.extend_from_slice(knots);
        omega.sort_by(f64::total_cmp);
    }
    if opts.tail_factor > 1.0 {
        omega.extend((1..=opts.tail_points).map(|k| hi * opts.tail_factor.powf(k as f64 / opts.tail_points as f64)));
    }
    let kw = transfer_matrices(&ret, &omega);
    let at = |w: f64| knots.iter().position(|k| (k - w).abs() <= 1e-9 * w).filter(|_| opts.knot_values);
    let added = omega
        .iter()
        .zip(&kw)
        .map(|(w, k)| at(*w).map_or_else(|| &a_inf + k.map(|z| z.im / w), |q| band.added_mass()[q].clone()))
        .collect();
    let damping = omega
        .iter()
        .zip(&kw)
        .map(|(w, k)| at(*w).map_or_else(|| k.map(|z| z.re), |q| band.damping()[q].clone()))
        .collect();
    let data = RadiationData::new(omega, added, damping, Some(a_inf))?;
    Ok(FitData { data, omega_data_max: hi, kramers_kronig: kk, a_inf_database })
}

/// K(iω) = ∫₀^{t_max} k(t) e^{−iωt} dt of every term at every ω (k linear between samples,
/// integrated exactly), symmetrised; two matrix products for all terms and frequencies.
fn transfer_matrices(ret: &Retardation, omega: &[f64]) -> Vec<DMatrix<C64>> {
    let time = ret.time();
    let n = ret.n_dof();
    let values = DMatrix::from_fn(time.len(), n * n, |m, col| ret.kernel(col % n, col / n)[m]);
    let weights = |kind: Trig| {
        let mut w = DMatrix::zeros(omega.len(), time.len());
        let mut row = vec![0.0; time.len()];
        for (k, &om) in omega.iter().enumerate() {
            row.fill(0.0);
            accumulate_weights(time, om, kind, &mut row);
            w.row_mut(k).copy_from_slice(&row);
        }
        w
    };
    let (re, im) = (weights(Trig::Cos) * &values, weights(Trig::Sin) * &values);
    (0..omega.len())
        .map(|k| {
            let m = DMatrix::from_fn(n, n, |i, j| C64::new(re[(k, i + n * j)], -im[(k, i + n * j)]));
            (&m + m.transpose()) * C64::new(0.5, 0.0)
        })
        .collect()
}

/// K(iω) = ∫₀^{t_max} k(t) e^{−iωt} dt of every term, k linear between the samples (exact
/// integration of the interpolant), symmetrised.
fn transfer_from_kernel(ret: &Retardation, omega: f64) -> DMatrix<C64> {
    let time = ret.time();
    let h = time[1] - time[0];
    let iw = C64::new(0.0, omega);
    let e_h = (-iw * h).exp();
    // Per interval: e^{−iωa}[k_a J0 + s J1], s = (k_b − k_a)/h.
    let j0 = (1.0 - e_h) / iw;
    let j1 = -h * e_h / iw + j0 / iw;
    let n = ret.n_dof();
    let mut out = DMatrix::from_element(n, n, C64::new(0.0, 0.0));
    for j in 0..n {
        for i in 0..n {
            let k = ret.kernel(i, j);
            if k.iter().all(|v| *v == 0.0) {
                continue;
            }
            let mut phase = C64::new(1.0, 0.0);
            let mut sum = C64::new(0.0, 0.0);
            for w in k.windows(2) {
                sum += phase * (j0 * w[0] + j1 * ((w[1] - w[0]) / h));
                phase *= e_h;
            }
            out[(i, j)] = sum;
        }
    }
    (&out + out.transpose()) * C64::new(0.5, 0.0)
}
