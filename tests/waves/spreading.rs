//! Paper Eq. 4 cos^s spreading: normalisation, moments, discretisation, long-crested limit.

use std::f64::consts::PI;

use floatbridge::waves::{DirectionWeight, Spreading};

/// Composite Simpson over |Δ| ≤ π/2 of g(Δ)·D(Δ).
fn integrate(spreading: &Spreading, g: impl Fn(f64) -> f64) -> f64 {
    let n = 20_000;
    let h = PI / n as f64;
    (0..=n)
        .map(|i| {
            let d = -0.5 * PI + i as f64 * h;
            let c = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            c * g(d) * spreading.density(d)
        })
        .sum::<f64>()
        * h
        / 3.0
}

fn mean(set: &[DirectionWeight], theta0: f64, g: impl Fn(f64) -> f64) -> f64 {
    set.iter().map(|d| d.weight * g(d.theta - theta0)).sum()
}

#[test]
fn continuous_density_integrates_to_one() {
    for s in [2.0, 10.0, 50.0, 1000.0, 0.5] {
        let sp = Spreading::cos_power(s).unwrap();
        let total = integrate(&sp, |_| 1.0);
        assert!((total - 1.0).abs() < 1e-6, "s {s}: integral {total}");
        // Zero outside the half circle, and periodic in 2π.
        assert_eq!(sp.density(0.5 * PI + 1e-9), 0.0);
        assert_eq!(sp.density(-2.0), 0.0);
        assert!((sp.density(0.3 + 2.0 * PI) - sp.density(0.3)).abs() < 1e-12);
    }
}

#[test]
fn paper_normalisation_constant_for_s_2_is_2_over_pi() {
    // Γ(2)/(√π Γ(3/2)) = 1/(√π·√π/2) = 2/π.
    let sp = Spreading::cos_power(2.0).unwrap();
    assert!((sp.density(0.0) - 2.0 / PI).abs() < 1e-14);
    assert!((sp.density(PI / 3.0) - 2.0 / PI * 0.25).abs() < 1e-14);
}

#[test]
fn discrete_weights_sum_to_one_are_symmetric_and_match_the_continuous_moments() {
    let theta0 = (-89.5f64).to_radians();
    for s in [2.0, 10.0, 50.0] {
        let sp = Spreading::cos_power(s).unwrap();
        for n in [11, 51, 101] {
            let set = sp.discretise(theta0, n);
            assert_eq!(set.len(), n);
            let total: f64 = set.iter().map(|d| d.weight).sum();
            assert!((total - 1.0).abs() < 1e-14, "s {s} n {n}: sum {total}");
            // Midpoints: equally spaced by π/n, first at θ0 − π/2 + π/(2n); odd n contains θ0.
            let dt = PI / n as f64;
            assert!((set[0].theta - (theta0 - 0.5 * PI + 0.5 * dt)).abs() < 1e-13);
            assert!(set.windows(2).all(|p| ((p[1].theta - p[0].theta) - dt).abs() < 1e-13));
            assert!((set[n / 2].theta - theta0).abs() < 1e-13);
            for i in 0..n {
                assert!((set[i].weight - set[n - 1 - i].weight).abs() < 1e-15);
            }
            // E[cos²(θ − θ0)] = ∫cos^{s+2}/∫cos^s = (s + 1)/(s + 2).
            let exact = (s + 1.0) / (s + 2.0);
            let discrete = mean(&set, theta0, |d| d.cos().powi(2));
            let continuous = integrate(&sp, |d| d.cos().powi(2));
            assert!((continuous - exact).abs() < 1e-8, "continuous {continuous} vs {exact}");
            // n = 11 (16° apart) under-resolves s = 50 (half-width ≈ 1/√s ≈ 8°).
            let tol = if n >= 51 { 1e-6 } else { 5e-3 };
            assert!((discrete - exact).abs() < tol, "s {s} n {n}: discrete {discrete} vs {exact}");
        }
    }
}

#[test]
fn angular_spread_decreases_with_s() {
    let mut previous = f64::INFINITY;
    for s in [1.0, 2.0, 5.0, 10.0, 50.0, 200.0] {
        let sp = Spreading::cos_power(s).unwrap();
        let second = integrate(&sp, |d| d * d);
        let discrete = mean(&sp.discretise(0.0, 101), 0.0, |d| d * d);
        assert!(second < previous, "s {s}: second moment {second} not below {previous}");
        assert!((discrete - second).abs() < 1e-3 * second, "s {s}: {discrete} vs {second}");
        previous = second;
    }
}

#[test]
fn very_large_s_tends_to_the_long_crested_sea() {
    let theta0 = 1.0;
    let long = Spreading::LongCrested.discretise(theta0, 101);
    assert_eq!(long, vec![DirectionWeight { theta: theta0, weight: 1.0 }]);
    let sp = Spreading::cos_power(2.0).unwrap();
    assert_eq!(sp.discretise(theta0, 1), long, "n = 1 is long-crested");
    let mut previous = 0.0;
    for s in [1e2, 1e3, 1e4] {
        let sp = Spreading::cos_power(s).unwrap();
        let c2 = mean(&sp.discretise(theta0, 1001), theta0, |d| d.cos().powi(2));
        assert!(c2 > previous && (c2 - (s + 1.0) / (s + 2.0)).abs() < 1e-6, "s {s}: {c2}");
        previous = c2;
    }
    assert!(1.0 - previous < 2e-4);
    // Extreme s, coarse and even n: no underflow to 0/0, all weight next to θ0.
    for n in [100, 101] {
        let set = Spreading::cos_power(1e9).unwrap().discretise(theta0, n);
        let total: f64 = set.iter().map(|d| d.weight).sum();
        assert!(set.iter().all(|d| d.weight.is_finite()) && (total - 1.0).abs() < 1e-14);
        let near: f64 = set.iter().filter(|d| (d.theta - theta0).abs() < PI / n as f64).map(|d| d.weight).sum();
        assert!((near - 1.0).abs() < 1e-14);
    }
}

#[test]
fn invalid_exponents_are_rejected() {
    for s in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(Spreading::cos_power(s).is_err(), "s {s}");
    }
}
