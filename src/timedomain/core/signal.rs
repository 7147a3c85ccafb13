//! Signal processing for simulated records: the FFT (rustfft), Welch spectra, record statistics and
//! the least-squares harmonic fit used for steady-state amplitudes.
//!
//! Spectra are one-sided in angular frequency, S(ω) [unit²·s/rad] with ∫₀^∞ S dω = variance,
//! the normalisation of the frequency-domain response spectra.

use std::f64::consts::PI;

use crate::C64;
use crate::error::{Error, Result};

/// In-place FFT of `data` (any length ≥ 1): X_k = Σ_n x_n e^{∓2πi kn/N}, with the minus sign
/// for `inverse = false` and the plus sign (no 1/N scaling) for `inverse = true`.
///
/// The transform is `rustfft`'s (mixed radix, SIMD where the CPU has it); the crate does the job
/// well, so none is written here.
pub fn fft_in_place(data: &mut [C64], inverse: bool) -> Result<()> {
    let n = data.len();
    if n == 0 {
        return Err(Error::Numerical("fft: empty input".into()));
    }
    let direction = if inverse { rustfft::FftDirection::Inverse } else { rustfft::FftDirection::Forward };
    rustfft::FftPlanner::new().plan_fft(n, direction).process(data);
    Ok(())
}

/// Statistics of a record in the format of the frequency-domain `stats` table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesStats {
    /// Mean [unit].
    pub mean: f64,
    /// Standard deviation about the mean (1/N normalisation) [unit].
    pub std: f64,
    /// Mean zero-up-crossing period of x − mean: duration / number of up-crossings \[s\]
    /// (0 without crossings).
    pub tz_s: f64,
    /// Observed largest |x − mean| [unit].
    pub max_abs_dev: f64,
}

/// Statistics of a uniformly sampled record x with sample step `dt` \[s\].
pub fn series_stats(x: &[f64], dt: f64) -> Result<SeriesStats> {
    if x.len() < 2 || !(dt.is_finite() && dt > 0.0) {
        return Err(Error::Numerical("record statistics need >= 2 samples and dt > 0".into()));
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let crossings = x.windows(2).filter(|w| w[0] - mean < 0.0 && w[1] - mean >= 0.0).count();
    let duration = dt * (x.len() - 1) as f64;
    let tz_s = if crossings > 0 { duration / crossings as f64 } else { 0.0 };
    let max_abs_dev = x.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
    Ok(SeriesStats { mean, std: var.sqrt(), tz_s, max_abs_dev })
}

/// A one-sided spectral estimate S(ω_k) at ω_k = k Δω, k = 1.. [rad/s; unit²·s/rad].
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum1 {
    /// Frequencies ω_k = k Δω, k = 1.. [rad/s].
    pub omega: Vec<f64>,
    /// One-sided density S(ω_k) [unit²·s/rad]; ∫ S dω is the variance.
    pub density: Vec<f64>,
}

/// Welch's method: segments of `segment` samples (a power of two, at most the record length)
/// with 50 % overlap, each with its mean removed and a Hann window, averaged periodograms,
/// S(ω_k) = 2 Δt |X_k|² / (2π Σ w²) for 0 < k < N/2. Returns frequencies up to `omega_max`.
/// Σ S Δω equals the variance of the windowed segments (Parseval).
pub fn welch(x: &[f64], dt: f64, segment: usize, omega_max: f64) -> Result<Spectrum1> {
    if !segment.is_power_of_two() || segment < 8 || segment > x.len() {
        return Err(Error::Numerical(format!(
            "welch: segment of {segment} samples must be a power of two in 8..={}",
            x.len()
        )));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(Error::Numerical("welch: dt must be > 0".into()));
    }
    let window: Vec<f64> = (0..segment).map(|i| 0.5 * (1.0 - (2.0 * PI * i as f64 / segment as f64).cos())).collect();
    let w2: f64 = window.iter().map(|w| w * w).sum();
    let hop = segment / 2;
    let n_seg = (x.len() - segment) / hop + 1;
    let d_omega = 2.0 * PI / (segment as f64 * dt);
    let k_max = ((omega_max / d_omega).floor() as usize).min(segment / 2 - 1);
    let mut acc = vec![0.0; k_max + 1];
    let mut buf = vec![C64::new(0.0, 0.0); segment];
    for s in 0..n_seg {
        let seg = &x[s * hop..s * hop + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for ((b, v), w) in buf.iter_mut().zip(seg).zip(&window) {
            *b = C64::new((v - mean) * w, 0.0);
        }
        fft_in_place(&mut buf, false)?;
        for (a, b) in acc.iter_mut().zip(&buf) {
            *a += b.norm_sqr();
        }
    }
    let scale = 2.0 * dt / (2.0 * PI * w2 * n_seg as f64);
    let omega = (1..=k_max).map(|k| k as f64 * d_omega).collect();
    let density = acc[1..].iter().map(|a| a * scale).collect();
    Ok(Spectrum1 { omega, density })
}

/// Least-squares fit x(t) ≈ c + Re{X e^{iωt}} over the samples; returns (X, c).
pub fn harmonic_fit(time: &[f64], x: &[f64], omega: f64) -> Result<(C64, f64)> {
    if time.len() != x.len() || x.len() < 3 {
        return Err(Error::Numerical("harmonic fit needs >= 3 samples".into()));
    }
    let mut ata = nalgebra::Matrix3::<f64>::zeros();
    let mut atb = nalgebra::Vector3::<f64>::zeros();
    for (&t, &v) in time.iter().zip(x) {
        let (s, c) = (omega * t).sin_cos();
        let row = nalgebra::Vector3::new(1.0, c, s);
        ata += row * row.transpose();
        atb += row * v;
    }
    let sol = ata.lu().solve(&atb).ok_or_else(|| Error::Numerical("harmonic fit: singular normal equations".into()))?;
    // c cos ωt + s sin ωt = Re{(c − i s) e^{iωt}}.
    Ok((C64::new(sol[1], -sol[2]), sol[0]))
}
