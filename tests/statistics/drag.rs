//! Statistical linearisation of quadratic drag against closed forms and brute-force Monte Carlo.

use std::f64::consts::PI;

use floatbridge::statistics::{PontoonDrag, linearise_drag, mean_abs, mean_signed_square};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Standard normal samples by Box–Muller.
fn normals(seed: u64, n: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let u1: f64 = 1.0 - rng.random::<f64>();
        let u2: f64 = rng.random::<f64>();
        let r = (-2.0 * u1.ln()).sqrt();
        out.push(r * (2.0 * PI * u2).cos());
        out.push(r * (2.0 * PI * u2).sin());
    }
    out.truncate(n);
    out
}

/// Sample mean and its standard error.
fn mean_and_error(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut n, mut s, mut s2) = (0.0, 0.0, 0.0);
    for v in values {
        n += 1.0;
        s += v;
        s2 += v * v;
    }
    let mean = s / n;
    (mean, ((s2 / n - mean * mean) / n).sqrt())
}

#[test]
fn zero_mean_reduces_to_sqrt_8_over_pi() {
    for (c, sigma) in [(1.0, 1.0), (73.3, 0.37), (1e3, 2.5)] {
        let lin = linearise_drag(c, 0.0, sigma);
        assert!((lin.damping - (8.0 / PI).sqrt() * sigma * c).abs() < 1e-12 * lin.damping);
        assert_eq!(lin.mean_force, 0.0);
    }
}

#[test]
fn deterministic_limit_has_no_nan() {
    for mu in [-0.92f64, 0.0, 1.5] {
        for sigma in [0.0, 1e-300, 1e-12 * mu.abs().max(1e-300)] {
            let lin = linearise_drag(2.0, mu, sigma);
            assert!(lin.damping.is_finite() && lin.mean_force.is_finite());
            assert!(
                (lin.damping - 4.0 * mu.abs()).abs() <= 1e-9 * mu.abs() + 4.0 * sigma,
                "mu {mu} sigma {sigma}: {lin:?}"
            );
            assert!((lin.mean_force - 2.0 * mu * mu.abs()).abs() <= 1e-9 * mu * mu + 4.0 * sigma * sigma);
        }
    }
    // Large |μ|/σ approaches the deterministic values continuously.
    let lin = linearise_drag(1.0, 1.0, 0.05);
    assert!((lin.damping - 2.0).abs() < 1e-12 && (lin.mean_force - 1.0025).abs() < 1e-12);
}

#[test]
fn formulas_match_monte_carlo_for_nonzero_mean() {
    let z = normals(20_250_101, 1_000_000);
    for (mu, sigma) in [(0.0, 1.0), (0.5, 1.0), (-0.92, 0.4), (2.0, 0.3), (0.1, 0.7)] {
        let u = || z.iter().map(|x| mu + sigma * x);
        let (f_mc, f_se) = mean_and_error(u().map(|v| v * v.abs()));
        let (a_mc, a_se) = mean_and_error(u().map(f64::abs));
        // Stein: the least-squares linear coefficient E[f (u − μ)]/σ² equals E[∂f/∂u] = 2E|u|.
        let (b_mc, b_se) = mean_and_error(u().map(|v| v * v.abs() * (v - mu) / (sigma * sigma)));
        let f = mean_signed_square(mu, sigma);
        let a = mean_abs(mu, sigma);
        assert!((f - f_mc).abs() < 4.0 * f_se, "mu {mu} sigma {sigma}: E[u|u|] {f} vs MC {f_mc} ± {f_se}");
        assert!((a - a_mc).abs() < 4.0 * a_se, "mu {mu} sigma {sigma}: E|u| {a} vs MC {a_mc} ± {a_se}");
        assert!((2.0 * a - b_mc).abs() < 4.0 * b_se, "mu {mu} sigma {sigma}: b {} vs MC {b_mc} ± {b_se}", 2.0 * a);
    }
}

#[test]
fn damping_is_the_mean_derivative_of_the_mean_force() {
    // Price's theorem: ∂E[f]/∂μ = E[∂f/∂u] = b.
    for (mu, sigma) in [(0.3, 0.5), (-1.2, 0.2), (0.0, 2.0)] {
        let h = 1e-6;
        let numeric = (mean_signed_square(mu + h, sigma) - mean_signed_square(mu - h, sigma)) / (2.0 * h);
        let lin = linearise_drag(1.0, mu, sigma);
        assert!((numeric - lin.damping).abs() < 1e-8, "mu {mu}: {numeric} vs {}", lin.damping);
    }
}

#[test]
fn pontoon_reference_areas_and_orientation() {
    let p = PontoonDrag::default();
    assert_eq!(p.cd, [0.5, 1.0, 5.0]);
    // Flow along X_P meets the 45 m side (45 × 2.58), along Y_P the 22 m end (22 × 2.58).
    assert!((p.area_m2[0] - 116.1).abs() < 1e-9);
    assert!((p.area_m2[1] - 56.76).abs() < 1e-9);
    assert!((p.area_m2[2] - (23.0 * 22.0 + PI * 121.0)).abs() < 1e-9);
    // Table 2 confirms the water plane: ρ g A_z = heave stiffness 8.92e3 kN/m ...
    let rho_g = 1.025 * 9.81;
    assert!((rho_g * p.area_m2[2] / 8.92e3 - 1.0).abs() < 0.005);
    // ... and that the 45 m length lies along Y_P: roll (about X_P) water-plane stiffness
    // ρ g ∫y² dA = 1.25e6 kN·m/rad, pitch ρ g ∫x² dA = 3.21e5 (Table 2).
    let (r, half) = (11.0f64, 11.5f64);
    let half_disc_area = 0.5 * PI * r * r;
    let centroid = 4.0 * r / (3.0 * PI);
    let i_yy_along = 22.0 * (2.0 * half).powi(3) / 12.0
        + 2.0 * (PI * r.powi(4) / 8.0 + half_disc_area * (half * half + 2.0 * half * centroid));
    let i_xx_across = 2.0 * half * 22.0f64.powi(3) / 12.0 + PI * r.powi(4) / 4.0;
    assert!((rho_g * i_yy_along / 1.25e6 - 1.0).abs() < 0.01, "roll {}", rho_g * i_yy_along);
    assert!((rho_g * i_xx_across / 3.21e5 - 1.0).abs() < 0.01, "pitch {}", rho_g * i_xx_across);
    let c = p.coefficients(1.025);
    assert!((c[2] - 0.5 * 1.025 * 5.0 * p.area_m2[2]).abs() < 1e-9);
}
