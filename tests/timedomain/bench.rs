//! Throughput of the time-domain core for a bridge-sized system: 80 DOFs, 8 floating bodies
//! (48 body DOFs), dense body map, state-space memory, quadratic drag callback. Ignored by
//! default; run with `cargo test --release --test timedomain_bench -- --ignored --nocapture`.
//! It prints steps per second and asserts only physics (bounded, finite response), never time.

use std::time::Instant;

use floatbridge::C64;
use floatbridge::timedomain::{
    Bodies, BodyLoads, FitOptions, HarmonicLoad, NewmarkParams, RadiationData, RadiationModel, RunOptions, Simulator,
    StructuralSystem,
};
use nalgebra::{DMatrix, DVector};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// CPU time of the calling thread [s] from /proc/thread-self/schedstat (Linux), so that the
/// rate is not distorted by other jobs on a shared machine; `None` elsewhere.
fn thread_cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    (ns > 0.0).then_some(ns * 1e-9)
}

/// c s/(s² + 2ζω₀ s + ω₀²) at s = iω.
fn term(c: f64, w0: f64, zeta: f64, w: f64) -> C64 {
    let s = C64::new(0.0, w);
    c * s / (s * s + 2.0 * zeta * w0 * s + w0 * w0)
}

/// 8 bodies × 6 DOFs. Within a body: diagonal kernels (two terms) plus surge–pitch and
/// sway–roll couplings; between bodies p, q (if `interaction`): same-DOF and the two coupling
/// pairs scaled by 0.3^|p−q|, i.e. a coupled database.
fn kernel(i: usize, j: usize, w: f64, interaction: bool) -> C64 {
    let (bi, bj, di, dj) = (i / 6, j / 6, i % 6, j % 6);
    let dist = bi.abs_diff(bj) as i32;
    if dist > 0 && !interaction {
        return C64::new(0.0, 0.0);
    }
    let scale = 0.3f64.powi(dist);
    let diag = [300.0, 500.0, 900.0, 4.0e4, 6.0e4, 3.0e4];
    let pair = matches!((di.min(dj), di.max(dj)), (0, 4) | (1, 3));
    if di == dj {
        let c = diag[di] * scale;
        term(c, 0.9 + 0.05 * di as f64, 0.35, w) + term(0.3 * c, 2.2, 0.5, w) * if dist == 0 { 1.0 } else { 0.0 }
    } else if pair {
        term(0.4 * (diag[di] * diag[dj]).sqrt() * scale, 0.9 + 0.05 * di.min(dj) as f64, 0.35, w)
    } else {
        C64::new(0.0, 0.0)
    }
}

fn radiation(interaction: bool) -> RadiationModel {
    let n = 48;
    let omega: Vec<f64> = (1..=100).map(|k| 0.06 * k as f64).collect();
    let a_inf =
        DMatrix::from_fn(n, n, |i, j| if i == j { [800.0, 1200.0, 2500.0, 9e4, 1.5e5, 7e4][i % 6] } else { 0.0 });
    let added = omega
        .iter()
        .map(|w| DMatrix::from_fn(n, n, |i, j| a_inf[(i, j)] + kernel(i, j, *w, interaction).im / w))
        .collect();
    let damping = omega.iter().map(|w| DMatrix::from_fn(n, n, |i, j| kernel(i, j, *w, interaction).re)).collect();
    let data = RadiationData::new(omega, added, damping, Some(a_inf.clone())).unwrap();
    RadiationModel::fit(&data, &a_inf, &FitOptions::default()).unwrap()
}

/// 80-DOF reduced system with a dense 48 × 80 body map.
fn system(rng: &mut ChaCha8Rng) -> (StructuralSystem, DMatrix<f64>) {
    let (n, nb) = (80, 48);
    let map = DMatrix::from_fn(nb, n, |_, _| rng.random_range(-0.1..0.1));
    let body_mass =
        DMatrix::from_fn(nb, nb, |i, j| if i == j { [3000.0, 3000.0, 3000.0, 2e5, 4e5, 5e5][i % 6] } else { 0.0 });
    let body_stiff =
        DMatrix::from_fn(nb, nb, |i, j| if i == j { [1500.0, 1800.0, 5000.0, 3e5, 6e5, 4e5][i % 6] } else { 0.0 });
    let mass = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| 500.0 + 10.0 * i as f64))
        + map.transpose() * body_mass * &map;
    let stiffness = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| 2000.0 * (1.0 + i as f64).powi(2)))
        + map.transpose() * body_stiff * &map;
    let damping = &mass * 0.0031 + &stiffness * 0.0024;
    (StructuralSystem { mass, damping, stiffness }, map)
}

/// Harmonic excitation plus quadratic drag on surge, sway and heave of every body.
struct WaveAndDrag {
    wave: HarmonicLoad,
}

impl BodyLoads for WaveAndDrag {
    fn excitation(&mut self, t: f64, out: &mut [f64]) {
        self.wave.excitation(t, out)
    }
    fn has_nonlinear(&self) -> bool {
        true
    }
    fn nonlinear(&mut self, _t: f64, ramp: f64, v: &[f64], out: &mut [f64]) {
        for b in 0..8 {
            for d in 0..3 {
                let vr = 0.5 * ramp - v[6 * b + d]; // relative velocity with a 0.5 m/s current
                out[6 * b + d] = 0.5 * 1.025 * [0.5, 1.0, 5.0][d] * 200.0 * vr * vr.abs();
            }
        }
    }
}

#[test]
#[ignore = "throughput measurement; run explicitly"]
fn throughput_80_dof_8_bodies() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (sys, map) = system(&mut rng);
    let amplitude: Vec<C64> =
        (0..48).map(|i| C64::from_polar(500.0 * [1.0, 1.0, 2.0, 50.0, 80.0, 30.0][i % 6], 0.3 * i as f64)).collect();
    let response = map.rows(0, 12).into_owned();
    for interaction in [false, true] {
        let t0 = Instant::now();
        let rad = radiation(interaction);
        let fit_time = t0.elapsed().as_secs_f64();
        println!(
            "interaction {interaction}: {} kernels, {} states, max fit error {:.2e}, fit {fit_time:.2} s",
            rad.kernels().len(),
            rad.n_states(),
            rad.max_fit_error()
        );
        let bodies = Bodies { map: map.clone(), radiation: Some(rad) };
        let mut sim = Simulator::new(&sys, Some(&bodies), 0.01, NewmarkParams::default()).unwrap();
        for drag in [false, true] {
            let steps = 200_000;
            let opts = RunOptions { duration: steps as f64 * 0.01, ramp: 100.0, output_every: 5, ..Default::default() };
            let wave = HarmonicLoad { omega: 0.9, amplitude: amplitude.clone() };
            let mut calls = 0usize;
            let mut progress = |_: usize, _: usize| calls += 1;
            let t = Instant::now();
            let cpu0 = thread_cpu_seconds();
            let out = if drag {
                sim.run(&mut WaveAndDrag { wave }, &response, &opts, Some(&mut progress)).unwrap()
            } else {
                let mut w = wave;
                sim.run(&mut w, &response, &opts, Some(&mut progress)).unwrap()
            };
            let wall = t.elapsed().as_secs_f64();
            let cpu = cpu0.zip(thread_cpu_seconds()).map_or(wall, |(a, b)| b - a);
            let rate = steps as f64 / cpu;
            println!(
                "  drag {drag}: {rate:.0} steps/s (CPU time; wall {:.0}), 3 h at dt = 0.01 s ≈ {:.1} s; max |response| {:.3e}",
                steps as f64 / wall,
                1.08e6 / rate,
                out.responses.amax()
            );
            assert!(out.responses.iter().all(|v| v.is_finite()));
            assert!(out.responses.amax() < 1e3, "bounded response");
            assert!(calls >= 100);
        }
    }
}
