//! A pontoon-like sway oscillator with quadratic drag on the relative velocity (water minus body),
//! driven by JONSWAP waves with and without a following current: the iterated statistical
//! linearisation (frequency domain) against a brute-force time-domain simulation (RK4, random
//! phases and Rayleigh amplitudes, seeded ChaCha).
//!
//! Sampling error: a std estimated from a Gaussian record of length T has relative standard
//! deviation √(π/(2 T B_eff)), B_eff = m0²/∫S² dω ([`relative_std_sampling_error`]); averaging K
//! independent records divides it by √K. With T = 1000 s, K = 64 this is 1.0–1.3 % here. The tests
//! accept |TD/FD − 1| < 3·max(formula, seed scatter)/√K (no allowance for linearisation error),
//! check that the seed scatter agrees with the formula, and that the check is discriminating
//! (no drag, or the zero-mean √(8/π)σ formula with current, miss by > 10 standard errors).
//! Measured (also printed): TD/FD = 0.984 (U = 0), 1.001 (U = 0.92 m/s); with 128 seeds 0.992, 0.997.

use std::f64::consts::PI;

use floatbridge::C64;
use floatbridge::numeric::quadrature_weights;
use floatbridge::statistics::{linearise_drag, mean_signed_square, relative_std_sampling_error};
use floatbridge::waves::{Depth, Spectrum, intrinsic_frequency, wave_number_in_current};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const G: f64 = 9.81;
/// Frequency band of both the frequency-domain grid and the simulated components [rad/s].
const OMEGA_MIN: f64 = 0.4;
const OMEGA_MAX: f64 = 4.0;
/// Record length per seed [s] and number of seeds.
const DURATION: f64 = 1000.0;
const SEEDS: u64 = 64;

/// M ẍ + b ẋ + k x = F(t) + c·r|r|, r = U + u(t) − ẋ (sway along the wave direction).
struct Pontoon {
    /// Mass plus added mass [t].
    mass: f64,
    /// Stiffness [kN/m].
    stiffness: f64,
    /// Linear (potential + structural) damping [kN·s/m].
    damping: f64,
    /// Drag coefficient c = ½ρ C A [kN·s²/m²].
    drag: f64,
    /// Wave force per unit water acceleration [t] (inertia-type excitation F = m_F · i ω u).
    force_mass: f64,
    /// Depth of the drag/kinematics point [m] (negative).
    z: f64,
}

const PONTOON: Pontoon =
    Pontoon { mass: 3850.0, stiffness: 4222.0, damping: 80.0, drag: 150.0, force_mass: 800.0, z: -1.29 };

/// One wave component per unit amplitude: wave-induced force and water velocity.
struct Component {
    omega: f64,
    force: C64,
    velocity: C64,
}

fn component(p: &Pontoon, omega: f64, current: f64) -> Component {
    let k = wave_number_in_current(omega, current, Depth::Deep, G).unwrap();
    let velocity = C64::from(intrinsic_frequency(omega, k, current) * (k * p.z).exp());
    Component { omega, force: C64::i() * omega * p.force_mass * velocity, velocity }
}

/// Body response X and relative velocity R per unit wave amplitude for linear drag damping b_eq.
fn transfer(p: &Pontoon, c: &Component, b_eq: f64) -> (C64, C64) {
    let w = c.omega;
    let x = (c.force + b_eq * c.velocity) / C64::new(p.stiffness - p.mass * w * w, w * (p.damping + b_eq));
    (x, c.velocity - C64::i() * w * x)
}

struct Linearised {
    std_x: f64,
    std_r: f64,
    iterations: usize,
    /// Response spectrum of x on the grid [m²·s/rad].
    spectrum_x: Vec<f64>,
}

/// Iterates σ_r → b_eq = 2c E|r| (Gaussian r with mean U) → σ_r to a relative change < 1e-10.
/// `zero_mean` uses the (wrong with current) √(8/π)σ_r formula instead.
fn linearise(p: &Pontoon, current: f64, omegas: &[f64], s_eta: &[f64], zero_mean: bool) -> Linearised {
    let w = quadrature_weights(omegas).unwrap();
    let comps: Vec<Component> = omegas.iter().map(|o| component(p, *o, current)).collect();
    let mut b_eq = 0.0;
    for iterations in 1..200 {
        let tf: Vec<(C64, C64)> = comps.iter().map(|c| transfer(p, c, b_eq)).collect();
        let var_r: f64 = tf.iter().zip(&w).zip(s_eta).map(|((t, w), s)| w * s * t.1.norm_sqr()).sum();
        let mean = if zero_mean { 0.0 } else { current };
        let next = linearise_drag(p.drag, mean, var_r.sqrt()).damping;
        if (next - b_eq).abs() <= 1e-10 * next {
            let spectrum_x: Vec<f64> = tf.iter().zip(s_eta).map(|(t, s)| s * t.0.norm_sqr()).collect();
            let var_x: f64 = spectrum_x.iter().zip(&w).map(|(s, w)| s * w).sum();
            return Linearised { std_x: var_x.sqrt(), std_r: var_r.sqrt(), iterations, spectrum_x };
        }
        b_eq = next;
    }
    panic!("linearisation did not converge");
}

/// Std of x from a time-domain simulation of `duration` [s] after a 150 s ramp that is discarded.
/// Components are 0.9·2π/T apart (jittered within their bins, Rayleigh amplitudes, random phases),
/// so that the record is as random as a Gaussian process of that length: with coarser spacing the
/// seed-to-seed scatter exceeds the sampling-error formula because each component's random
/// amplitude no longer averages out over the record.
fn simulate(p: &Pontoon, current: f64, spectrum: &Spectrum, seed: u64, duration: f64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (lo, hi) = (OMEGA_MIN, OMEGA_MAX);
    let n = ((hi - lo) * duration / (0.9 * 2.0 * PI)).ceil() as usize;
    let dw = (hi - lo) / n as f64;
    let mut coef_f = Vec::with_capacity(n);
    let mut coef_u = Vec::with_capacity(n);
    let mut phasor = Vec::with_capacity(n);
    let mut rotate = Vec::with_capacity(n);
    let dt = 0.2;
    let half = 0.5 * dt;
    for j in 0..n {
        let omega = lo + (j as f64 + rng.random::<f64>()) * dw;
        let amplitude = (2.0 * spectrum.density(omega) * dw * -(1.0 - rng.random::<f64>()).ln()).sqrt();
        let c = component(p, omega, current);
        coef_f.push(c.force * amplitude);
        coef_u.push(c.velocity * amplitude);
        phasor.push(C64::from_polar(1.0, 2.0 * PI * rng.random::<f64>()));
        rotate.push(C64::from_polar(1.0, omega * half));
    }
    let ramp = 150.0;
    let samples = ((ramp + duration) / half) as usize + 2;
    let mut force = Vec::with_capacity(samples);
    let mut water = Vec::with_capacity(samples);
    for _ in 0..samples {
        let (mut f, mut u) = (0.0, 0.0);
        for j in 0..n {
            f += (coef_f[j] * phasor[j]).re;
            u += (coef_u[j] * phasor[j]).re;
            phasor[j] *= rotate[j];
        }
        force.push(f);
        water.push(u);
    }
    let accel = |i: usize, x: f64, v: f64| {
        let r = current + water[i] - v;
        (force[i] + p.drag * r * r.abs() - p.damping * v - p.stiffness * x) / p.mass
    };
    // Start at the static offset of the mean drag.
    let (mut x, mut v) = (p.drag * current * current / p.stiffness, 0.0);
    let (mut sum, mut sum2, mut count) = (0.0, 0.0, 0.0);
    let steps = (samples - 1) / 2;
    for s in 0..steps {
        let i = 2 * s;
        let (k1x, k1v) = (v, accel(i, x, v));
        let (k2x, k2v) = (v + half * k1v, accel(i + 1, x + half * k1x, v + half * k1v));
        let (k3x, k3v) = (v + half * k2v, accel(i + 1, x + half * k2x, v + half * k2v));
        let (k4x, k4v) = (v + dt * k3v, accel(i + 2, x + dt * k3x, v + dt * k3v));
        x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if (s + 1) as f64 * dt > ramp {
            sum += x;
            sum2 += x * x;
            count += 1.0;
        }
    }
    let mean = sum / count;
    (sum2 / count - mean * mean).sqrt()
}

fn compare(current: f64, first_seed: u64) {
    let spectrum = Spectrum::jonswap(1.32, 5.0, 3.3).unwrap();
    let omegas: Vec<f64> = (0..1800).map(|i| OMEGA_MIN + (OMEGA_MAX - OMEGA_MIN) * i as f64 / 1799.0).collect();
    let s_eta = spectrum.discretise(&omegas).unwrap();
    let p = &PONTOON;
    let lin = linearise(p, current, &omegas, &s_eta, false);
    let (duration, k) = (DURATION, SEEDS);
    let stds: Vec<f64> =
        (first_seed..first_seed + k).map(|seed| simulate(p, current, &spectrum, seed, duration)).collect();
    let td = stds.iter().sum::<f64>() / k as f64;
    let scatter = (stds.iter().map(|s| (s - td).powi(2)).sum::<f64>() / (k - 1) as f64).sqrt() / td;
    let single = relative_std_sampling_error(&omegas, &lin.spectrum_x, duration).unwrap();
    let combined = single.max(scatter) / (k as f64).sqrt();
    let wrong = linearise(p, current, &omegas, &s_eta, true).std_x;
    let no_drag = {
        let q = Pontoon { drag: 0.0, ..PONTOON };
        linearise(&q, current, &omegas, &s_eta, false).std_x
    };
    println!(
        "U = {current}: FD std {:.5} m ({} iterations, σ_r {:.4} m/s, mean drag {:.1} kN), TD {:.5} m over {k} × {duration} s \
         (ratio {:.4}); sampling error per record {:.4} (formula) vs {:.4} (seed scatter), of the mean {:.4}; \
         zero-mean formula {:.5}, no drag {:.5}",
        lin.std_x,
        lin.iterations,
        lin.std_r,
        p.drag * mean_signed_square(current, lin.std_r),
        td,
        td / lin.std_x,
        single,
        scatter,
        combined,
        wrong,
        no_drag
    );
    assert!((td / lin.std_x - 1.0).abs() < 3.0 * combined, "TD {td} vs FD {} (±{combined})", lin.std_x);
    // With 32 records the scatter itself is uncertain by ≈ 1/√62 ≈ 13 %.
    assert!(scatter < 1.5 * single && scatter > 0.6 * single, "seed scatter {scatter} vs formula {single}");
    // The check is discriminating: drag matters far beyond the sampling error.
    assert!((no_drag / lin.std_x - 1.0).abs() > 10.0 * combined);
    if current != 0.0 {
        assert!((wrong / lin.std_x - 1.0).abs() > 10.0 * combined, "zero-mean formula {wrong} too close");
    }
}

#[test]
fn linearised_std_matches_time_domain_without_current() {
    compare(0.0, 1);
}

#[test]
fn linearised_std_matches_time_domain_with_following_current() {
    compare(0.92, 101);
}
