//! Synthetic hydrodynamic databases with analytic coefficients, shared by the hydro tests.

use floatbridge::C64;
use floatbridge::hydro::{ExcitationTable, HydroData, HydroDatabase, RadiationPoint};
use nalgebra::DMatrix;

/// Analytic added mass: symmetric base pattern plus a deliberately non-symmetric (1,5) vs
/// (5,1) pair so that index swaps are detectable. Mode indices 0-based.
pub fn added_mass(n: usize, omega: f64) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| {
        let base = if i == j { 1000.0 * (1.0 + i as f64) } else { 10.0 * ((i + j) as f64).cos() };
        let swap = if (i % 6, j % 6) == (0, 4) { 37.0 } else { 0.0 };
        (base + swap) * (1.0 + 0.3 / (1.0 + omega * omega))
    })
}

/// Analytic damping, zero at ω = 0, non-negative on the diagonal.
pub fn damping(n: usize, omega: f64) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| {
        let base = if i == j { 500.0 * (1.0 + 0.5 * i as f64) } else { 5.0 * ((i * 7 + j) as f64).sin() };
        base * omega * omega * (-omega).exp()
    })
}

/// Analytic excitation of mode m at (ω, β), smooth and 2π-periodic in β.
pub fn excitation(m: usize, omega: f64, beta: f64) -> C64 {
    let amp = 100.0 * (1.0 + m as f64) / (1.0 + omega);
    let shape = C64::new(beta.cos() + 0.2, 0.5 * (2.0 * beta).sin());
    amp * shape * C64::from_polar(1.0, -omega * (1.0 + m as f64) / 7.0)
}

/// Hydrostatics with heave, roll, pitch and a heave-pitch coupling per body.
pub fn hydrostatics(n: usize) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| match (i % 6, j % 6, i / 6 == j / 6) {
        (2, 2, true) => 8900.0,
        (3, 3, true) => 1.25e6,
        (4, 4, true) => 3.2e5,
        (2, 4, true) | (4, 2, true) => -150.0,
        _ => 0.0,
    })
}

pub fn omegas(n: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect()
}

pub fn headings_deg(step: f64, to: f64) -> Vec<f64> {
    let n = (to / step).round() as usize;
    (0..n).map(|k| (k as f64 * step).to_radians()).collect()
}

/// A synthetic database of `n_modes` modes on the given grids.
pub fn database(n_modes: usize, w: &[f64], betas: &[f64], limits: bool, hst: bool) -> HydroDatabase {
    let radiation = w
        .iter()
        .map(|&omega| RadiationPoint {
            omega,
            added_mass: added_mass(n_modes, omega),
            damping: damping(n_modes, omega),
        })
        .collect();
    let mut values = Vec::new();
    for &omega in w {
        for &b in betas {
            values.extend((0..n_modes).map(|m| excitation(m, omega, b)));
        }
    }
    let excitation = ExcitationTable::new(w.to_vec(), betas.to_vec(), n_modes, values).expect("table");
    let data = HydroData {
        radiation,
        added_mass_zero: limits.then(|| added_mass(n_modes, 0.0)),
        added_mass_inf: limits.then(|| added_mass(n_modes, 1e9)),
        excitation,
        hydrostatics: hst.then(|| hydrostatics(n_modes)),
    };
    HydroDatabase::new("synthetic", data).expect("valid synthetic database")
}

/// Largest |a − b| relative to the largest |b|.
pub fn rel_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax().max(1e-300)
}

/// A fresh scratch directory under the target dir.
pub fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}
