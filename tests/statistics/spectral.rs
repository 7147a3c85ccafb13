//! Spectral statistics: SDOF oscillator under white noise, extreme-value statistics.

use std::f64::consts::PI;

use floatbridge::statistics::{
    ResponseStats, expected_max_asymptotic, expected_max_rayleigh, relative_std_sampling_error, spectral_moment,
};

/// |H|² of m ẍ + c ẋ + k x = F.
fn h2(m: f64, c: f64, k: f64, w: f64) -> f64 {
    1.0 / ((k - m * w * w).powi(2) + (c * w).powi(2))
}

#[test]
fn sdof_under_white_noise_matches_the_closed_form() {
    // One-sided force spectrum S0: σ_x² = ∫₀^∞ S0 |H|² dω = π S0 / (2 k c);
    // σ_ẋ² = π S0 / (2 m c), hence Tz = 2π√(m0/m2) = 2π√(m/k) exactly.
    let (m, k, c, s0): (f64, f64, f64, f64) = (3500.0, 8920.0, 350.0, 2.0e4);
    let wn = (k / m).sqrt();
    // Non-uniform grid: fine near resonance, coarse elsewhere; tail beyond Ω ∝ S0/(3 m² Ω³).
    let mut omegas: Vec<f64> = (0..4000).map(|i| wn * 20.0 * (i as f64 / 3999.0).powi(3)).collect();
    omegas.extend((1..20_000).map(|i| wn * (0.8 + 0.4 * i as f64 / 20_000.0)));
    omegas.sort_by(f64::total_cmp);
    omegas.dedup();
    let response: Vec<f64> = omegas.iter().map(|w| s0 * h2(m, c, k, *w)).collect();
    let omega_max = omegas[omegas.len() - 1];
    let m0 = spectral_moment(&omegas, &response, 0).unwrap() + s0 / (3.0 * m * m * omega_max.powi(3));
    let m2 = spectral_moment(&omegas, &response, 2).unwrap() + s0 / (m * m * omega_max);
    let exact0 = PI * s0 / (2.0 * k * c);
    let exact2 = PI * s0 / (2.0 * m * c);
    assert!((m0 / exact0 - 1.0).abs() < 1e-4, "m0 {m0} vs {exact0}");
    assert!((m2 / exact2 - 1.0).abs() < 1e-4, "m2 {m2} vs {exact2}");
    let stats = ResponseStats::from_spectrum(&omegas, &response, 10800.0).unwrap();
    assert!((stats.std / exact0.sqrt() - 1.0).abs() < 1e-4);
    assert!((stats.tz_s / (2.0 * PI / wn) - 1.0).abs() < 1e-3, "Tz {} vs {}", stats.tz_s, 2.0 * PI / wn);
}

#[test]
fn rayleigh_expected_maximum_exact_small_n_and_asymptotic_large_n() {
    // N = 1: mean of a Rayleigh variable, √(π/2).
    assert!((expected_max_rayleigh(1.0) - (PI / 2.0).sqrt()).abs() < 1e-10);
    // N = 2: 2E[X] − E[min], min of two Rayleigh(1) is Rayleigh(1/√2).
    let two = (PI / 2.0).sqrt() * (2.0 - 0.5f64.sqrt());
    assert!((expected_max_rayleigh(2.0) - two).abs() < 1e-10);
    // Clamped below one peak.
    assert_eq!(expected_max_rayleigh(0.2), expected_max_rayleigh(1.0));
    // Large N: the Cartwright & Longuet-Higgins asymptote, error O(1/(2 ln N)^{3/2}).
    let mut previous = 0.0;
    for n in [1e3, 1e4, 1e6, 1e9] {
        let exact = expected_max_rayleigh(n);
        let asym = expected_max_asymptotic(n);
        let a = (2.0 * f64::ln(n)).sqrt();
        assert!((exact - asym).abs() < 1.0 / a.powi(3), "N {n}: {exact} vs {asym}");
        assert!(exact > previous);
        previous = exact;
    }
}

#[test]
fn response_stats_of_a_narrow_band_spectrum() {
    // A narrow band around ω0 = 1.2: std = √m0, Tz → 2π/ω0, E[max] = σ·f(T/Tz).
    let w0 = 1.2;
    let omegas: Vec<f64> = (0..2001).map(|i| w0 * (0.99 + 0.02 * i as f64 / 2000.0)).collect();
    let density: Vec<f64> = omegas.iter().map(|w| (-((w - w0) / 0.002).powi(2)).exp()).collect();
    let stats = ResponseStats::from_spectrum(&omegas, &density, 3600.0).unwrap();
    let m0 = spectral_moment(&omegas, &density, 0).unwrap();
    assert!((stats.std - m0.sqrt()).abs() < 1e-15);
    assert!((stats.tz_s / (2.0 * PI / w0) - 1.0).abs() < 1e-5);
    let expected = stats.std * expected_max_rayleigh(3600.0 / stats.tz_s);
    assert!((stats.expected_max - expected).abs() < 1e-12 * expected);
    // Zero response: zeros, no NaN; bad input is an error.
    let zero = ResponseStats::from_spectrum(&omegas, &vec![0.0; omegas.len()], 3600.0).unwrap();
    assert_eq!((zero.std, zero.tz_s, zero.expected_max), (0.0, 0.0, 0.0));
    assert!(ResponseStats::from_spectrum(&omegas, &density[1..], 3600.0).is_err());
    assert!(ResponseStats::from_spectrum(&omegas, &density, 0.0).is_err());
}

#[test]
fn sampling_error_of_band_limited_white_noise() {
    // Ideal band of B_Hz: relative std error of σ̂ = √(1/(4 T B_Hz)).
    let (lo, hi) = (1.0, 1.0 + 2.0 * PI * 0.05);
    let omegas: Vec<f64> = (0..1001).map(|i| lo + (hi - lo) * i as f64 / 1000.0).collect();
    let density = vec![3.0; omegas.len()];
    let e = relative_std_sampling_error(&omegas, &density, 1000.0).unwrap();
    assert!((e - (1.0f64 / (4.0 * 1000.0 * 0.05)).sqrt()).abs() < 1e-12);
}
