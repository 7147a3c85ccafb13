//! Doppler-shifted dispersion for a fixed structure in a current, and particle velocities.

use std::f64::consts::PI;

use floatbridge::C64;
use floatbridge::waves::{
    Current, Depth, encounter_frequency, intrinsic_frequency, particle_velocity, wave_number, wave_number_in_current,
};

const G: f64 = 9.81;

fn residual(omega: f64, k: f64, u: f64, depth: Depth) -> f64 {
    let sigma = intrinsic_frequency(omega, k, u);
    let t = match depth {
        Depth::Deep => 1.0,
        Depth::Finite(h) => (k * h).tanh(),
    };
    assert!(sigma > 0.0, "intrinsic frequency {sigma} must be positive");
    (sigma * sigma - G * k * t) / (sigma * sigma)
}

#[test]
fn zero_and_perpendicular_current_give_the_still_water_wave_number() {
    for depth in [Depth::Deep, Depth::Finite(30.0), Depth::Finite(4.0)] {
        for omega in [0.3, 1.3, 3.0] {
            let k0 = wave_number(omega, depth, G).unwrap();
            assert_eq!(wave_number_in_current(omega, 0.0, depth, G).unwrap(), k0);
            let c = Current { speed_m_s: 0.92, direction_deg: 0.0 };
            let k = wave_number_in_current(omega, c.along(0.5 * PI), depth, G).unwrap();
            assert!((k - k0).abs() < 1e-12 * k0);
        }
    }
}

#[test]
fn following_current_lengthens_and_opposing_current_shortens_the_waves() {
    for depth in [Depth::Deep, Depth::Finite(30.0), Depth::Finite(5.0)] {
        for omega in [0.5, 1.0, 1.33, 2.0] {
            let k0 = wave_number(omega, depth, G).unwrap();
            let kf = wave_number_in_current(omega, 0.92, depth, G).unwrap();
            let ko = wave_number_in_current(omega, -0.5, depth, G).unwrap();
            assert!(kf < k0 && ko > k0, "omega {omega} {depth:?}: {kf} < {k0} < {ko}");
            // The Doppler-shifted relation holds to rounding with σ = ω − kU > 0.
            assert!(residual(omega, kf, 0.92, depth).abs() < 1e-12);
            assert!(residual(omega, ko, -0.5, depth).abs() < 1e-12);
            // The current k is monotone in U: stronger following current, longer waves.
            let kf2 = wave_number_in_current(omega, 1.5, depth, G).unwrap();
            assert!(kf2 < kf);
        }
    }
}

#[test]
fn deep_water_root_matches_the_closed_form_and_blocking_limit() {
    // Deep water: √(g k) = ω − k u  ⇔  u q² + √g q − ω = 0 with q = √k.
    for (omega, u) in [(1.3f64, 0.92f64), (1.3, -0.92), (2.5, -0.9), (0.5, 3.0)] {
        let q = (-G.sqrt() + (G + 4.0 * u * omega).sqrt()) / (2.0 * u);
        let k = wave_number_in_current(omega, u, Depth::Deep, G).unwrap();
        assert!((k / (q * q) - 1.0).abs() < 1e-12, "omega {omega} u {u}: {k} vs {}", q * q);
    }
    // Blocking at u = −g/(4ω).
    let omega = 2.0;
    let u_block = -G / (4.0 * omega);
    assert!(wave_number_in_current(omega, 0.999 * u_block, Depth::Deep, G).is_ok());
    let err = wave_number_in_current(omega, 1.001 * u_block, Depth::Deep, G).unwrap_err();
    assert!(err.to_string().contains("blocking"), "{err}");
    // Finite depth: no wave can go against a current faster than √(gh).
    let h = 2.0;
    assert!(wave_number_in_current(0.2, -1.01 * (G * h).sqrt(), Depth::Finite(h), G).is_err());
    let k = wave_number_in_current(0.2, -0.5 * (G * h).sqrt(), Depth::Finite(h), G).unwrap();
    assert!(residual(0.2, k, -0.5 * (G * h).sqrt(), Depth::Finite(h)).abs() < 1e-12);
}

#[test]
fn paper_encounter_frequency_is_exact_in_deep_water_for_the_intrinsic_frequency() {
    // For a fixed structure the encounter frequency is the earth-fixed ω; with ω0 = σ the paper's
    // ω_e = ω0 + ω0² U cos β / g is the deep-water Doppler relation ω = σ + k U cos β exactly.
    let current = Current { speed_m_s: 0.92, direction_deg: -90.0 };
    for theta_deg in [-90.0f64, -67.5, 0.0, 90.0] {
        let theta = theta_deg.to_radians();
        let u = current.along(theta);
        for omega in [0.8, 1.29, 2.0] {
            let k = wave_number_in_current(omega, u, Depth::Deep, G).unwrap();
            let sigma = intrinsic_frequency(omega, k, u);
            let beta = theta - current.direction_deg.to_radians();
            let we = encounter_frequency(sigma, current.speed_m_s, beta, G);
            assert!((we - omega).abs() < 1e-12, "theta {theta_deg} omega {omega}: {we}");
        }
    }
    // The paper's §3.4 small-current number for Tp ≈ 4.9 s with a following current.
    let w0 = 2.0 * PI / 4.87;
    let ratio = 0.92 * encounter_frequency(w0, 0.92, 0.0, G) / G;
    assert!((ratio - 0.135).abs() < 0.001, "U ω_e / g = {ratio}");
}

#[test]
fn current_velocity_and_projection_follow_the_towards_convention() {
    let c = Current { speed_m_s: 2.0, direction_deg: -90.0 };
    let [vx, vy] = c.velocity();
    assert!(vx.abs() < 1e-15 && (vy + 2.0).abs() < 1e-15);
    assert!((c.along((-90.0f64).to_radians()) - 2.0).abs() < 1e-15);
    assert!((c.along((90.0f64).to_radians()) + 2.0).abs() < 1e-15);
}

fn velocity(sigma: f64, k: f64, theta: f64, p: [f64; 3], depth: Depth) -> [C64; 3] {
    particle_velocity(sigma, k, theta, p[0], p[1], p[2], depth)
}

#[test]
fn particle_velocity_satisfies_the_linear_wave_equations() {
    let theta = 0.7;
    let p = [13.0, -4.0, -1.3];
    let h = 1e-4;
    for depth in [Depth::Deep, Depth::Finite(12.0)] {
        let omega = 1.1;
        let k = wave_number(omega, depth, G).unwrap();
        let v = |q: [f64; 3]| velocity(omega, k, theta, q, depth);
        let d = |axis: usize, comp: usize| {
            let (mut a, mut b) = (p, p);
            a[axis] += h;
            b[axis] -= h;
            (v(a)[comp] - v(b)[comp]) / (2.0 * h)
        };
        // Incompressible and irrotational.
        let div = d(0, 0) + d(1, 1) + d(2, 2);
        let curl = [d(1, 2) - d(2, 1), d(2, 0) - d(0, 2), d(0, 1) - d(1, 0)];
        let scale = omega * k;
        assert!(div.norm() < 1e-6 * scale, "{depth:?}: div {div}");
        assert!(curl.iter().all(|c| c.norm() < 1e-6 * scale), "{depth:?}: curl {curl:?}");
        // Kinematic free surface condition: w(z=0) = ∂η/∂t = iω η̂.
        let eta = C64::from_polar(1.0, -k * (p[0] * theta.cos() + p[1] * theta.sin()));
        let w0 = v([p[0], p[1], 0.0])[2];
        assert!((w0 - C64::i() * omega * eta).norm() < 1e-12);
        // Horizontal velocity in phase with η, along θ.
        let u0 = v([p[0], p[1], 0.0]);
        let expected = match depth {
            Depth::Deep => omega,
            Depth::Finite(hh) => omega / (k * hh).tanh(),
        };
        assert!((u0[0] - eta * expected * theta.cos()).norm() < 1e-12);
        assert!((u0[1] - eta * expected * theta.sin()).norm() < 1e-12);
    }
    // Finite depth: no flow through the bottom; very deep finite water equals deep water.
    let k = wave_number(0.6, Depth::Finite(20.0), G).unwrap();
    assert!(velocity(0.6, k, theta, [0.0, 0.0, -20.0], Depth::Finite(20.0))[2].norm() < 1e-14);
    let k = wave_number(1.0, Depth::Deep, G).unwrap();
    let a = velocity(1.0, k, theta, p, Depth::Deep);
    let b = velocity(1.0, k, theta, p, Depth::Finite(1e4));
    assert!((0..3).all(|i| (a[i] - b[i]).norm() < 1e-12));
}
