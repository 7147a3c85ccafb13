//! Signal processing of the time-domain records: FFT against the direct DFT, Welch spectra
//! (Parseval normalisation, one-sided in ω, peak position), record statistics and the harmonic
//! fit on signals with known answers.

use std::f64::consts::PI;

use floatbridge::C64;
use floatbridge::timedomain::core::signal::{fft_in_place, harmonic_fit, series_stats, welch};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn fft_equals_direct_dft_both_signs() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    // A power of two (the synthesis and Welch lengths) and a mixed-radix length.
    for n in [256usize, 12 * 7] {
        fft_matches_dft(&mut rng, n);
    }
    assert!(fft_in_place(&mut [], false).is_err());
}

fn fft_matches_dft(rng: &mut ChaCha8Rng, n: usize) {
    let x: Vec<C64> = (0..n).map(|_| C64::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))).collect();
    for inverse in [false, true] {
        let sign = if inverse { 1.0 } else { -1.0 };
        let mut y = x.clone();
        fft_in_place(&mut y, inverse).unwrap();
        for (k, yk) in y.iter().enumerate() {
            let direct: C64 = x
                .iter()
                .enumerate()
                .map(|(j, xj)| xj * C64::from_polar(1.0, sign * 2.0 * PI * (j * k) as f64 / n as f64))
                .sum();
            assert!((yk - direct).norm() < 1e-11 * n as f64, "n = {n}, k = {k}: {yk} vs {direct}");
        }
    }
}

#[test]
fn welch_integrates_to_the_variance_and_peaks_at_the_frequency() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (dt, n) = (0.1, 1 << 16);
    let (a, w0, noise) = (2.0, 1.3, 0.5);
    // Sinusoid plus white noise of standard deviation `noise` (flat spectrum up to Nyquist).
    let x: Vec<f64> = (0..n)
        .map(|i| a * (w0 * i as f64 * dt).sin() + noise * (12.0f64.sqrt() * (rng.random::<f64>() - 0.5)))
        .collect();
    let omega_nyquist = PI / dt;
    let s = welch(&x, dt, 1024, omega_nyquist).unwrap();
    let d_omega = s.omega[1] - s.omega[0];
    assert!((d_omega - 2.0 * PI / (1024.0 * dt)).abs() < 1e-12);
    let total: f64 = s.density.iter().sum::<f64>() * d_omega;
    let var = a * a / 2.0 + noise * noise;
    assert!((total / var - 1.0).abs() < 0.01, "∫S dω = {total}, variance {var}");
    let peak = s.omega[(0..s.density.len()).max_by(|&i, &j| s.density[i].total_cmp(&s.density[j])).unwrap()];
    assert!((peak - w0).abs() <= d_omega, "peak at {peak}");
    // One-sided white-noise level: σ² / (π/dt) per rad/s, away from the sinusoid.
    let level = noise * noise / omega_nyquist;
    let far: Vec<f64> =
        s.omega.iter().zip(&s.density).filter(|(w, _)| **w > 5.0 && **w < 25.0).map(|(_, d)| *d).collect();
    let mean = far.iter().sum::<f64>() / far.len() as f64;
    assert!((mean / level - 1.0).abs() < 0.05, "noise level {mean} vs {level}");
}

#[test]
fn record_statistics_and_harmonic_fit_of_a_sinusoid() {
    let (dt, period, amp, phase) = (0.01, 7.0, 1.7, 0.6);
    let w = 2.0 * PI / period;
    let time: Vec<f64> = (0..70_000).map(|i| i as f64 * dt).collect();
    let x: Vec<f64> = time.iter().map(|t| 0.3 + amp * (w * t + phase).cos()).collect();
    let st = series_stats(&x, dt).unwrap();
    assert!((st.mean - 0.3).abs() < 1e-6);
    assert!((st.std / (amp / 2f64.sqrt()) - 1.0).abs() < 1e-4);
    assert!((st.tz_s / period - 1.0).abs() < 1e-3, "Tz {}", st.tz_s);
    assert!((st.max_abs_dev / amp - 1.0).abs() < 1e-4);
    let (z, c) = harmonic_fit(&time, &x, w).unwrap();
    assert!((z - C64::from_polar(amp, phase)).norm() < 1e-9 && (c - 0.3).abs() < 1e-9, "{z} {c}");
}
