//! Statistics of a stationary zero-mean Gaussian response from its one-sided spectrum.

use std::f64::consts::PI;

use crate::error::{Error, Result};
use crate::numeric::quadrature_weights;

/// Spectral moment m_n = Σ w_i ω_iⁿ S_i with the trapezoid weights of [`quadrature_weights`]
/// (`density` one-sided, [unit²·s/rad]; m_n in unit²·(rad/s)ⁿ).
pub fn spectral_moment(omegas: &[f64], density: &[f64], n: i32) -> Result<f64> {
    check_lengths(omegas, density)?;
    let weights = quadrature_weights(omegas)?;
    Ok(weights.iter().zip(omegas).zip(density).map(|((w, o), s)| w * o.powi(n) * s).sum())
}

/// Standard deviation, zero-up-crossing period and expected largest value of a response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseStats {
    /// Standard deviation √m0 [unit].
    pub std: f64,
    /// Zero-up-crossing period Tz = 2π√(m0/m2) \[s\] (0 for a zero response).
    pub tz_s: f64,
    /// Expected largest value in the duration [unit] (0 for a zero response); see
    /// [`ResponseStats::from_spectrum`].
    pub expected_max: f64,
}

impl ResponseStats {
    /// Statistics of a zero-mean Gaussian response with one-sided spectrum `density` [unit²·s/rad]
    /// on the grid `omegas` [rad/s], over `duration_s` \[s\].
    ///
    /// Expected maximum: narrow-band Gaussian process, i.e. N = duration/Tz independent
    /// Rayleigh-distributed peaks (N clamped to ≥ 1), E\[max\] = σ ∫₀^∞ [1 − (1 − e^{−x²/2})^N] dx,
    /// evaluated by quadrature (exact for any N; for large N it tends to the Cartwright &
    /// Longuet-Higgins asymptote σ(√(2 ln N) + 0.5772/√(2 ln N)), see [`expected_max_asymptotic`]).
    /// Bandwidth corrections are not applied (conservative for broad-band responses).
    pub fn from_spectrum(omegas: &[f64], density: &[f64], duration_s: f64) -> Result<Self> {
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(Error::Numerical(format!("response statistics: duration {duration_s} s must be > 0")));
        }
        let m0 = spectral_moment(omegas, density, 0)?;
        let m2 = spectral_moment(omegas, density, 2)?;
        if !(m0.is_finite() && m2.is_finite() && m0 >= 0.0 && m2 >= 0.0) {
            return Err(Error::Numerical(format!("response statistics: invalid moments m0 {m0}, m2 {m2}")));
        }
        if m0 == 0.0 || m2 == 0.0 {
            return Ok(ResponseStats { std: m0.sqrt(), tz_s: 0.0, expected_max: 0.0 });
        }
        let std = m0.sqrt();
        let tz_s = 2.0 * PI * (m0 / m2).sqrt();
        let expected_max = std * expected_max_rayleigh(duration_s / tz_s);
        Ok(ResponseStats { std, tz_s, expected_max })
    }
}

/// Expected largest of N independent unit-σ Rayleigh peaks, ∫₀^∞ [1 − (1 − e^{−x²/2})^N] dx
/// (N real, clamped to ≥ 1; N = 1 gives √(π/2)). Composite Simpson on [0, √(2 ln N) + 9].
pub fn expected_max_rayleigh(n_peaks: f64) -> f64 {
    if n_peaks.is_nan() || n_peaks == f64::INFINITY {
        return n_peaks;
    }
    let n = n_peaks.max(1.0);
    let upper = (2.0 * n.ln()).sqrt() + 9.0;
    let intervals = 4000;
    let h = upper / intervals as f64;
    // 1 − (1 − p)^N with p = e^{−x²/2}, written with ln1p/expm1 to keep precision in the tail.
    let f = |x: f64| -(n * (-(-0.5 * x * x).exp()).ln_1p()).exp_m1();
    let sum: f64 = (1..intervals).map(|i| f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum();
    h / 3.0 * (f(0.0) + sum + f(upper))
}

/// Cartwright & Longuet-Higgins large-N asymptote of [`expected_max_rayleigh`]:
/// √(2 ln N) + γ_E/√(2 ln N), γ_E = 0.5772 (N > 1).
pub fn expected_max_asymptotic(n_peaks: f64) -> f64 {
    let a = (2.0 * n_peaks.ln()).sqrt();
    a + 0.577_215_664_901_532_9 / a
}

/// Expected relative sampling error (standard deviation of σ̂/σ) of a standard deviation
/// estimated from a Gaussian record of length `duration_s` \[s\]: √(π ∫S² dω / (2 T m0²)),
/// i.e. √(π/(2 T B_eff)) with the effective bandwidth B_eff = m0²/∫S² dω [rad/s]
/// (= √(1/(4 T B_Hz)) for ideal band-limited noise of bandwidth B_Hz). Large-T approximation.
pub fn relative_std_sampling_error(omegas: &[f64], density: &[f64], duration_s: f64) -> Result<f64> {
    let m0 = spectral_moment(omegas, density, 0)?;
    let squared: Vec<f64> = density.iter().map(|s| s * s).collect();
    let s2 = spectral_moment(omegas, &squared, 0)?;
    Ok((PI * s2 / (2.0 * duration_s * m0 * m0)).sqrt())
}

fn check_lengths(omegas: &[f64], density: &[f64]) -> Result<()> {
    if omegas.len() == density.len() {
        Ok(())
    } else {
        Err(Error::Numerical(format!("spectrum: {} frequencies but {} density values", omegas.len(), density.len())))
    }
}
