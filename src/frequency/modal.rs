//! Modal analysis of the hydroelastic system: undamped modes K φ = ω² (M + A(ω)) φ with the
//! pontoons' added mass taken at each mode's own frequency (iterated per mode), labels in the
//! paper's style (Y, Z, RX + number of half waves), potential and structural damping ratios and
//! the damped poles of the frequency-dependent system.
//!
//! Method. (1) Modes with A∞ (or A at `start_omega`) from the dense generalised symmetric
//! eigenproblem (Cholesky of the mass, symmetric QR: [`crate::numeric::eigen`]). (2) For each mode, the
//! Ritz problem in the span of the first `basis` modes is re-solved with A(ω_n) until ω_n changes
//! less than `tol`, following the mode by its modal assurance criterion. (3) One full-size solve
//! with the converged A(ω_n) confirms the period. (4) Damped poles: the quadratic eigenproblem
//! (λ²(M + A) + λ(C + B) + K) q = 0 in the same Ritz basis, with A and B at the pole's damped
//! frequency Im λ (tabulated coefficients cannot be evaluated at complex frequency), iterated to
//! a fixed point ([`crate::frequency::poles`]); the damped period is 2π/Im λ and the damping
//! ratio −Re λ/|λ|.

use crate::error::{Error, Result};
use crate::frequency::poles;
use crate::numeric::blocktri::BlockTridiag;
use crate::numeric::eigen::generalized_symmetric;
use crate::structure::Bridge;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// Pontoon added mass and damping at ω, assembled over the pontoon nodes in node frames:
/// (A, B) each 6P × 6P for P pontoons, rows/cols ordered pontoon by pontoon.
pub type RadiationFn<'a> = dyn Fn(f64) -> Result<(DMatrix<f64>, DMatrix<f64>)> + Sync + 'a;

/// The system's frequency-dependent radiation terms, attached at the pontoon nodes.
pub struct HydroAttachment<'a> {
    /// Node of each pontoon, in the order of the rows of the radiation matrices.
    pub nodes: Vec<usize>,
    /// Added mass and radiation damping (A(ω), B(ω)) at ω [rad/s], see [`RadiationFn`].
    pub radiation: &'a RadiationFn<'a>,
    /// Infinite-frequency added mass (6P × 6P), if known.
    pub a_inf: Option<DMatrix<f64>>,
}

/// Modal options.
#[derive(Debug, Clone)]
pub struct ModalOptions {
    /// Number of modes to report.
    pub n_modes: usize,
    /// Iterate the added mass to each mode's own frequency (false: A∞ only).
    pub frequency_dependent: bool,
    /// Ritz basis size for the per-mode iterations and the damped poles.
    pub basis: usize,
    /// Relative tolerance on ω for the per-mode iteration.
    pub tol: f64,
    /// Frequency at which the starting added mass is taken when A∞ is not available [rad/s].
    pub start_omega: f64,
}

impl Default for ModalOptions {
    fn default() -> Self {
        ModalOptions { n_modes: 20, frequency_dependent: true, basis: 60, tol: 1e-6, start_omega: 1.0 }
    }
}

/// Dominant motion of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dominant {
    /// Horizontal (Y_G).
    Y,
    /// Vertical (Z_G).
    Z,
    /// Torsion (rotation about X_G).
    RX,
}

impl Dominant {
    /// Short name used in mode labels: `"Y"`, `"Z"` or `"RX"`.
    pub fn name(&self) -> &'static str {
        match self {
            Dominant::Y => "Y",
            Dominant::Z => "Z",
            Dominant::RX => "RX",
        }
    }
    fn dof(&self) -> usize {
        match self {
            Dominant::Y => 1,
            Dominant::Z => 2,
            Dominant::RX => 3,
        }
    }
}

/// One mode of the hydroelastic system.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Undamped natural frequency with A(ω_n) [rad/s].
    pub omega: f64,
    /// Undamped natural period 2π/ω_n \[s\].
    pub period: f64,
    /// Period with the starting added mass (A∞) \[s\].
    pub period_start: f64,
    /// Mode shape over all DOFs (girder frames), mass-normalised.
    pub shape: DVector<f64>,
    /// Component with the largest share of the modal kinetic energy (see [`Mode::energy`]).
    pub dominant: Dominant,
    /// Number of half waves of the dominant component along the girder.
    pub half_waves: usize,
    /// Label in the paper's style, e.g. "Y2", "Z1", "RX1".
    pub label: String,
    /// Fractions of the modal kinetic energy in Y, Z, RX.
    pub energy: [f64; 3],
    /// Potential (radiation) damping ratio φᵀBφ / (2 ω φᵀ(M + A)φ).
    pub potential_damping_ratio: f64,
    /// Structural (Rayleigh) damping ratio.
    pub structural_damping_ratio: f64,
    /// Damped period 2π/Im λ of the pole λ of the frequency-dependent system \[s\].
    pub damped_period: f64,
    /// Total damping ratio of the pole, −Re λ / |λ| (potential plus structural).
    pub damping_ratio: f64,
    /// Added-mass iterations used.
    pub iterations: usize,
    /// Period of the peak of the mode's forced response \[s\] (filled by
    /// [`analyse_bridge`] through the frequency-domain solver), if a peak exists.
    pub forced_peak_period: Option<f64>,
}

/// Dense matrices restricted to the free DOFs.
struct FreeSystem {
    free: Vec<usize>,
    k: DMatrix<f64>,
    m: DMatrix<f64>,
    c: DMatrix<f64>,
}

impl FreeSystem {
    fn new(bridge: &Bridge) -> FreeSystem {
        let n = bridge.n_dof();
        let free: Vec<usize> = (0..n).filter(|d| !bridge.fixed.contains(d)).collect();
        let pick_dense = |d: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| d[(free[i], free[j])]);
        let pick = |bt: &BlockTridiag<f64>| pick_dense(&bt.to_dense());
        let mut k = pick(&bridge.matrices.stiffness());
        k = (&k + k.transpose()) * 0.5;
        let c = pick_dense(&bridge.matrices.damping_dense());
        FreeSystem { k, m: pick(&bridge.matrices.mass), c, free }
    }

    /// Adds a 6P×6P pontoon matrix into a free-DOF matrix.
    fn add_pontoon(&self, dst: &mut DMatrix<f64>, nodes: &[usize], x: &DMatrix<f64>) {
        let pos: Vec<Option<usize>> =
            (0..6 * nodes.len()).map(|r| self.free.binary_search(&(6 * nodes[r / 6] + r % 6)).ok()).collect();
        for (r, pr) in pos.iter().enumerate() {
            for (c, pc) in pos.iter().enumerate() {
                if let (Some(i), Some(j)) = (pr, pc) {
                    dst[(*i, *j)] += x[(r, c)];
                }
            }
        }
    }

    fn expand(&self, v: &DVector<f64>, n: usize) -> DVector<f64> {
        let mut out = DVector::zeros(n);
        for (i, &d) in self.free.iter().enumerate() {
            out[d] = v[i];
        }
        out
    }
}

/// Runs the modal analysis.
pub fn analyse(bridge: &Bridge, hydro: &HydroAttachment, opts: &ModalOptions) -> Result<Vec<Mode>> {
    let sys = FreeSystem::new(bridge);
    let start = match &hydro.a_inf {
        Some(a) => a.clone(),
        None => (hydro.radiation)(opts.start_omega)?.0,
    };
    let mut m0 = sys.m.clone();
    sys.add_pontoon(&mut m0, &hydro.nodes, &start);
    let (lam0, phi0) = generalized_symmetric(&sys.k, &m0)?;
    let nb = opts.basis.max(opts.n_modes + 10).min(lam0.len());
    let basis = phi0.columns(0, nb).into_owned();
    let k_r = basis.transpose() * &sys.k * &basis;
    let m_r = basis.transpose() * &sys.m * &basis;
    let c_r = basis.transpose() * &sys.c * &basis;
    // Rows of the basis at the pontoon DOFs (zero where a DOF is constrained).
    let bp = DMatrix::from_fn(6 * hydro.nodes.len(), nb, |r, j| {
        sys.free.binary_search(&(6 * hydro.nodes[r / 6] + r % 6)).map_or(0.0, |i| basis[(i, j)])
    });
    let project = |x: &DMatrix<f64>| bp.transpose() * x * &bp;
    let mut modes = Vec::with_capacity(opts.n_modes);
    for n in 0..opts.n_modes.min(nb) {
        let omega0 = lam0[n].max(0.0).sqrt();
        let target = basis.transpose() * &m0 * phi0.column(n);
        let (omega, q, iterations) = if opts.frequency_dependent {
            match iterate_mode(omega0, &target, &k_r, &m_r, &project, hydro, opts) {
                Ok(r) => r,
                // Modes above the hydrodynamic database are not reported (the list stops there).
                Err(Error::OutOfRange { .. }) if !modes.is_empty() => break,
                Err(e) => return Err(e),
            }
        } else {
            (omega0, DVector::from_fn(nb, |i, _| if i == n { 1.0 } else { 0.0 }), 0)
        };
        let rad_n = if opts.frequency_dependent {
            (hydro.radiation)(omega)
        } else {
            (hydro.radiation)(omega0).map(|r| (start.clone(), r.1))
        };
        let (a_n, b_n) = match rad_n {
            Ok(r) => r,
            Err(Error::OutOfRange { .. }) if !modes.is_empty() => break,
            Err(e) => return Err(e),
        };
        let mut m_full = sys.m.clone();
        sys.add_pontoon(&mut m_full, &hydro.nodes, &a_n);
        let phi_free = refine_full(&sys, &m_full, &(&basis * &q), omega, opts.frequency_dependent)?;
        let omega = phi_free.0;
        let phi_free = phi_free.1;
        let mut b_full = DMatrix::zeros(sys.free.len(), sys.free.len());
        sys.add_pontoon(&mut b_full, &hydro.nodes, &b_n);
        let mm = (phi_free.transpose() * &m_full * &phi_free)[0];
        let xi_pot = (phi_free.transpose() * &b_full * &phi_free)[0] / (2.0 * omega * mm);
        let xi_str = (phi_free.transpose() * &sys.c * &phi_free)[0] / (2.0 * omega * mm);
        let shape = sys.expand(&(phi_free / mm.sqrt()), bridge.n_dof());
        let (dominant, energy) = classify(&shape, &m_full, &sys);
        let half_waves = count_half_waves(bridge, &shape, dominant);
        let coefficients = |w: f64| -> Result<(DMatrix<f64>, DMatrix<f64>)> {
            let (a, b) = (hydro.radiation)(w)?;
            Ok((&m_r + project(&a), &c_r + project(&b)))
        };
        let target = basis.transpose() * &m_full * &shape_free(&sys, &shape);
        let (damped_period, damping_ratio) = poles::damped_pole(omega, &target, &k_r, &coefficients)?;
        modes.push(Mode {
            omega,
            period: 2.0 * PI / omega,
            period_start: 2.0 * PI / omega0,
            label: format!("{}{}", dominant.name(), half_waves),
            shape,
            dominant,
            half_waves,
            energy,
            potential_damping_ratio: xi_pot,
            structural_damping_ratio: xi_str,
            damped_period,
            damping_ratio,
            iterations,
            forced_peak_period: None,
        });
    }
    modes.sort_by(|a, b| b.period.total_cmp(&a.period));
    unique_labels(&mut modes);
    Ok(modes)
}

/// Makes the labels unique: when several modes share a dominant direction and half-wave count
/// (e.g. two `Y5` on a long bridge), the one with the longest period keeps the plain label and
/// the others get a letter suffix in order of decreasing period: `Y5`, `Y5b`, `Y5c`, ...
/// (after `z`: `Y5_27`, ...). `modes` must be sorted by decreasing period.
pub fn unique_labels(modes: &mut [Mode]) {
    let mut seen: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    for m in modes.iter_mut() {
        let base = format!("{}{}", m.dominant.name(), m.half_waves);
        let n = seen.entry(base.clone()).or_insert(0);
        *n += 1;
        m.label = match *n {
            1 => base,
            k if k <= 26 => format!("{base}{}", (b'a' + (k - 1) as u8) as char),
            k => format!("{base}_{k}"),
        };
    }
}

fn shape_free(sys: &FreeSystem, shape: &DVector<f64>) -> DVector<f64> {
    DVector::from_iterator(sys.free.len(), sys.free.iter().map(|&d| shape[d]))
}

type Projector<'a> = dyn Fn(&DMatrix<f64>) -> DMatrix<f64> + 'a;

/// Per-mode solution of ω = ω_n(A(ω)) in the Ritz basis, following the mode whose
/// M-weighted projection best matches `target`: under-relaxed fixed-point iteration, and if that
/// does not settle (strongly frequency-dependent coupled added mass), bisection of
/// g(ω) = ω_n(A(ω)) − ω on a bracket found by stepping away from the start.
fn iterate_mode(
    omega0: f64,
    target: &DVector<f64>,
    k_r: &DMatrix<f64>,
    m_r: &DMatrix<f64>,
    project: &Projector,
    hydro: &HydroAttachment,
    opts: &ModalOptions,
) -> Result<(f64, DVector<f64>, usize)> {
    let eval = |omega: f64| -> Result<(f64, DVector<f64>)> {
        let m = m_r + project(&(hydro.radiation)(omega)?.0);
        let (lam, vecs) = generalized_symmetric(k_r, &m)?;
        let best = (0..lam.len())
            .max_by(|&i, &j| (target.dot(&vecs.column(i))).abs().total_cmp(&(target.dot(&vecs.column(j))).abs()))
            .unwrap_or(0);
        Ok((lam[best].max(0.0).sqrt(), vecs.column(best).into_owned()))
    };
    let mut omega = omega0;
    for it in 1..=60 {
        let (new, q) = eval(omega)?;
        if (new - omega).abs() <= opts.tol * omega {
            return Ok((new, q, it));
        }
        omega += if it <= 5 { new - omega } else { 0.5 * (new - omega) };
    }
    // Bracket a root of g(ω) = ω_n(ω) − ω and bisect.
    let g = |w: f64| eval(w).map(|(n, _)| n - w);
    let (mut lo, mut hi) = (omega0, omega0);
    let mut g_lo = g(lo)?;
    let mut g_hi = g_lo;
    let mut steps = 0;
    while g_lo * g_hi > 0.0 && steps < 60 {
        lo /= 1.02;
        hi *= 1.02;
        g_lo = g(lo)?;
        g_hi = g(hi)?;
        steps += 1;
    }
    if g_lo * g_hi > 0.0 {
        return Err(Error::Numerical(format!(
            "added-mass iteration found no fixed point for the mode starting at T = {:.3} s",
            2.0 * PI / omega0
        )));
    }
    for it in 0..200 {
        let mid = 0.5 * (lo + hi);
        let gm = g(mid)?;
        if gm == 0.0 || (hi - lo) <= opts.tol * mid {
            let (w, q) = eval(mid)?;
            return Ok((w, q, 60 + steps + it));
        }
        if gm * g_lo > 0.0 {
            lo = mid;
            g_lo = gm;
        } else {
            hi = mid;
        }
    }
    let (w, q) = eval(0.5 * (lo + hi))?;
    Ok((w, q, 260 + steps))
}

/// Confirms the Ritz result on the full-size system at the converged added mass and returns
/// (ω, φ) of the full-size mode nearest the Ritz pair: inverse iteration with the fixed shift
/// σ = ω² of the Ritz value, see [`crate::numeric::eigen::nearest_generalized_symmetric`].
fn refine_full(
    sys: &FreeSystem,
    m_full: &DMatrix<f64>,
    ritz: &DVector<f64>,
    omega: f64,
    enabled: bool,
) -> Result<(f64, DVector<f64>)> {
    if !enabled {
        return Ok((omega, ritz.clone()));
    }
    let (lam, phi) = crate::numeric::eigen::nearest_generalized_symmetric(&sys.k, m_full, omega * omega, ritz)?;
    Ok((lam.max(0.0).sqrt(), phi))
}

/// Energy fractions (diagonal mass terms) in Y, Z and RX and the dominant one.
fn classify(shape: &DVector<f64>, m_full: &DMatrix<f64>, sys: &FreeSystem) -> (Dominant, [f64; 3]) {
    let mut e = [0.0; 3];
    for (i, &d) in sys.free.iter().enumerate() {
        let k = d % 6;
        let slot = match k {
            1 => 0,
            2 => 1,
            3 => 2,
            _ => continue,
        };
        e[slot] += m_full[(i, i)] * shape[d] * shape[d];
    }
    let total: f64 = e.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let frac = [e[0] / total, e[1] / total, e[2] / total];
    let dom = if frac[0] >= frac[1] && frac[0] >= frac[2] {
        Dominant::Y
    } else if frac[1] >= frac[2] {
        Dominant::Z
    } else {
        Dominant::RX
    };
    (dom, frac)
}

/// Sign changes + 1 of the dominant component along the girder, ignoring values below 5 % of
/// the largest.
pub fn count_half_waves(bridge: &Bridge, shape: &DVector<f64>, dom: Dominant) -> usize {
    let vals: Vec<f64> = (0..bridge.nodes.len()).map(|i| shape[6 * i + dom.dof()]).collect();
    let peak = vals.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let mut last = 0.0;
    let mut changes = 0;
    for v in vals {
        if v.abs() < 0.05 * peak {
            continue;
        }
        if last != 0.0 && v.signum() != last {
            changes += 1;
        }
        last = v.signum();
    }
    changes + 1
}

/// Modal analysis of a built bridge with its pontoons' hydrodynamic databases, read here; see
/// [`analyse_bridge_with`] for a caller that already holds them.
pub fn analyse_bridge(bridge: &Bridge, n_modes: usize, frequency_dependent: bool) -> Result<Vec<Mode>> {
    analyse_bridge_with(bridge, &crate::hydro::PontoonHydro::load(bridge)?, n_modes, frequency_dependent)
}

/// Modal analysis of a built bridge with the hydrodynamics `hydro` of its pontoons (as
/// [`crate::hydro::PontoonHydro::load`] gives them): the first `n_modes` modes in period order,
/// with the added mass at each mode's own frequency (`frequency_dependent`) or A∞.
pub fn analyse_bridge_with(
    bridge: &Bridge,
    hydro: &crate::hydro::PontoonHydro,
    n_modes: usize,
    frequency_dependent: bool,
) -> Result<Vec<Mode>> {
    let rad = |w: f64| hydro.radiation(w).map(|r| (r.added_mass, r.damping));
    let att = HydroAttachment { nodes: hydro.nodes.clone(), radiation: &rad, a_inf: hydro.added_mass_inf() };
    let mut modes = analyse(bridge, &att, &ModalOptions { n_modes, frequency_dependent, ..Default::default() })?;
    let sys = crate::frequency::solve::System { bridge, hydro, responses: &[], extra_damping: None };
    for m in &mut modes {
        m.forced_peak_period = sys.forced_peak_period(&m.shape, m.omega)?;
    }
    Ok(modes)
}
