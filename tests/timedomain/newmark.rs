//! Newmark integrator: energy conservation, algorithmic damping, decay identification and the
//! nonlinear-force corrector.

use floatbridge::C64;
use floatbridge::timedomain::{
    Bodies, BodyLoads, HarmonicLoad, NewmarkParams, NoLoads, RunOptions, Simulator, StructuralSystem, decay_test,
    estimate_decay, ramp,
};
use nalgebra::{DMatrix, DVector};

fn three_dof() -> (DMatrix<f64>, DMatrix<f64>) {
    let m = DMatrix::from_diagonal(&DVector::from_vec(vec![2.0, 1.0, 3.0]));
    let k = DMatrix::from_row_slice(3, 3, &[300.0, -100.0, 0.0, -100.0, 250.0, -150.0, 0.0, -150.0, 150.0]);
    (m, k)
}

fn energy(m: &DMatrix<f64>, k: &DMatrix<f64>, u: &DVector<f64>, v: &DVector<f64>) -> f64 {
    0.5 * v.dot(&(m * v)) + 0.5 * u.dot(&(k * u))
}

/// Runs free vibration in `chunks` consecutive runs, each continuing from the previous final
/// state (equivalent to one run for a system without memory), returning the energy after each.
fn energies(
    sim: &mut Simulator,
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
    u0: DVector<f64>,
    chunk: f64,
    chunks: usize,
) -> Vec<f64> {
    let mut e = vec![energy(m, k, &u0, &DVector::zeros(3))];
    let (mut u, mut v) = (u0, DVector::zeros(3));
    for _ in 0..chunks {
        let opts = RunOptions {
            duration: chunk,
            ramp: 0.0,
            output_every: 1000,
            initial_displacement: Some(u.clone()),
            initial_velocity: Some(v.clone()),
            ..Default::default()
        };
        let out = sim.run(&mut NoLoads, &DMatrix::identity(3, 3), &opts, None).unwrap();
        u = out.final_state.u;
        v = out.final_state.v;
        e.push(energy(m, k, &u, &v));
    }
    e
}

/// Generalised eigenpairs of (K, M) for diagonal M: (ω², mode).
fn modes(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<(f64, DVector<f64>)> {
    let s = m.diagonal().map(|x| 1.0 / x.sqrt());
    let a = DMatrix::from_fn(3, 3, |i, j| s[i] * k[(i, j)] * s[j]);
    let eig = a.symmetric_eigen();
    (0..3).map(|i| (eig.eigenvalues[i], eig.eigenvectors.column(i).component_mul(&s))).collect()
}

#[test]
fn average_acceleration_conserves_energy() {
    let (m, k) = three_dof();
    let system = StructuralSystem { mass: m.clone(), damping: DMatrix::zeros(3, 3), stiffness: k.clone() };
    let w_max = modes(&m, &k).iter().map(|(w2, _)| w2.sqrt()).fold(0.0, f64::max);
    let dt = 0.3 / w_max; // coarse: ω_max Δt = 0.3
    let mut sim = Simulator::new(&system, None, dt, NewmarkParams::AVERAGE_ACCELERATION).unwrap();
    let u0 = DVector::from_vec(vec![0.1, -0.05, 0.2]);
    let e = energies(&mut sim, &m, &k, u0, 2000.0 * dt, 10);
    for (i, ei) in e.iter().enumerate() {
        let rel = (ei - e[0]).abs() / e[0];
        assert!(rel < 1e-11, "chunk {i}: relative energy change {rel:e}");
    }
}

#[test]
fn paper_parameters_damp_each_mode_as_the_amplification_matrix_predicts() {
    // β = 0.256, γ = 0.505: energy of mode j decays per step by ρ(Ω_j)², ρ the spectral radius of
    // the Newmark amplification matrix of ü + ω²u = 0 at Ω = ωΔt (computed here independently).
    let (m, k) = three_dof();
    let p = NewmarkParams::default();
    let system = StructuralSystem { mass: m.clone(), damping: DMatrix::zeros(3, 3), stiffness: k.clone() };
    let w_max = modes(&m, &k).iter().map(|(w2, _)| w2.sqrt()).fold(0.0, f64::max);
    let dt = 0.5 / w_max;
    let mut sim = Simulator::new(&system, None, dt, p).unwrap();
    for (w2, shape) in modes(&m, &k) {
        let omega = w2.sqrt() * dt;
        // Amplification of (u, h v) with a = −ω²u: (1 + βΩ²) u₊ = (1 − (½−β)Ω²) u + h v.
        let den = 1.0 + p.beta * omega * omega;
        let a11 = (1.0 - (0.5 - p.beta) * omega * omega) / den;
        let a12 = 1.0 / den;
        // h v₊ = h v − Ω²[(1−γ) u + γ u₊]
        let a21 = -omega * omega * ((1.0 - p.gamma) + p.gamma * a11);
        let a22 = 1.0 - omega * omega * p.gamma * a12;
        let (tr, det) = (a11 + a22, a11 * a22 - a12 * a21);
        let disc = tr * tr / 4.0 - det;
        assert!(disc < 0.0, "complex pair expected");
        let rho = det.sqrt(); // |λ|² = det for a complex pair
        let n_steps = 4000usize;
        let e = energies(&mut sim, &m, &k, shape.clone() * 0.1, n_steps as f64 * dt, 4);
        let rate = (e[4] / e[0]).ln() / (2.0 * 4.0 * n_steps as f64);
        let expected = rho.ln();
        // Small-Ω estimate ξ ≈ (γ − ½)Ω/2 for orientation.
        let xi_approx = (p.gamma - 0.5) * omega / 2.0;
        println!("Ω = {omega:.3}: ln ρ per step {expected:.4e}, measured {rate:.4e}, −ξΩ ≈ {:.4e}", -xi_approx * omega);
        assert!(expected < 0.0);
        assert!((rate - expected).abs() < 0.01 * expected.abs(), "Ω = {omega}: {rate} vs {expected}");
    }
}

#[test]
fn decay_test_recovers_period_and_damping() {
    let (m, k, zeta) = (2.0f64, 8.0, 0.05);
    let wn = (k / m).sqrt();
    let c = 2.0 * zeta * m * wn;
    let system = StructuralSystem {
        mass: DMatrix::from_element(1, 1, m),
        damping: DMatrix::from_element(1, 1, c),
        stiffness: DMatrix::from_element(1, 1, k),
    };
    let mut sim = Simulator::new(&system, None, 0.01, NewmarkParams::default()).unwrap();
    let (est, _) = decay_test(&mut sim, &DVector::from_element(1, 0.5), None, 40.0).unwrap();
    let td = 2.0 * std::f64::consts::PI / (wn * (1.0 - zeta * zeta).sqrt());
    println!(
        "decay: T = {:.5} s (exact {td:.5}), ζ = {:.5} (exact {zeta}), {} cycles",
        est.period, est.damping_ratio, est.cycles
    );
    assert!((est.period - td).abs() < 0.01 * td);
    assert!((est.damping_ratio - zeta).abs() < 0.01 * zeta);
    assert!(est.cycles >= 10);
}

#[test]
fn decay_estimate_of_analytic_record() {
    // x = e^{−ζω t} cos(ω_d t + 0.3) sampled irregularly enough to need interpolation.
    let (wn, zeta) = (1.3, 0.08);
    let wd = wn * (1.0f64 - zeta * zeta).sqrt();
    let time: Vec<f64> = (0..6000).map(|i| 0.013 * i as f64).collect();
    let x: Vec<f64> = time.iter().map(|t| (-zeta * wn * t).exp() * (wd * t + 0.3).cos()).collect();
    let est = estimate_decay(&time, &x).unwrap();
    assert!((est.period - 2.0 * std::f64::consts::PI / wd).abs() < 1e-4);
    assert!((est.damping_ratio - zeta).abs() < 1e-3 * zeta);
    assert!(estimate_decay(&time[..100], &x[..100]).is_err());
}

/// Linear damping −c v applied through the nonlinear callback.
struct CallbackDamper {
    c: f64,
}

impl BodyLoads for CallbackDamper {
    fn excitation(&mut self, t: f64, out: &mut [f64]) {
        out[0] = 100.0 * (0.9 * t).cos();
    }
    fn has_nonlinear(&self) -> bool {
        true
    }
    fn nonlinear(&mut self, _t: f64, _r: f64, v: &[f64], out: &mut [f64]) {
        out[0] = -self.c * v[0];
    }
}

#[test]
fn nonlinear_callback_reproduces_equivalent_linear_damping() {
    // Two DOFs, the body attached to DOF 0 via the map [1, 0]. The callback force −c v must give
    // the response of the damping matrix c e₀e₀ᵀ: to round-off with enough correctors, and to
    // O(Δt²) with none (the extrapolated predictor).
    let c = 40.0;
    let mass = DMatrix::from_diagonal(&DVector::from_vec(vec![10.0, 5.0]));
    let stiffness = DMatrix::from_row_slice(2, 2, &[300.0, -100.0, -100.0, 100.0]);
    let linear = StructuralSystem {
        mass: mass.clone(),
        damping: DMatrix::from_row_slice(2, 2, &[c, 0.0, 0.0, 0.0]),
        stiffness: stiffness.clone(),
    };
    let plain = StructuralSystem { damping: DMatrix::zeros(2, 2), ..linear.clone() };
    let bodies = Bodies { map: DMatrix::from_row_slice(1, 2, &[1.0, 0.0]), radiation: None };
    let r = DMatrix::identity(2, 2);
    let run = |system: &StructuralSystem, dt: f64, loads: &mut dyn BodyLoads, corr: usize| {
        let mut sim = Simulator::new(system, Some(&bodies), dt, NewmarkParams::default()).unwrap();
        let opts = RunOptions {
            duration: 60.0,
            ramp: 10.0,
            output_every: 1,
            corrector_iterations: corr,
            ..Default::default()
        };
        let out = sim.run(loads, &r, &opts, None).unwrap();
        out.final_state.u
    };
    struct Harmonic(HarmonicLoad);
    impl BodyLoads for Harmonic {
        fn excitation(&mut self, t: f64, out: &mut [f64]) {
            self.0.excitation(t, out)
        }
    }
    let mut errors = Vec::new();
    for dt in [0.02, 0.01] {
        let mut lin_load = Harmonic(HarmonicLoad { omega: 0.9, amplitude: vec![C64::new(100.0, 0.0)] });
        let u_lin = run(&linear, dt, &mut lin_load, 0);
        let u_conv = run(&plain, dt, &mut CallbackDamper { c }, 6);
        let u_expl = run(&plain, dt, &mut CallbackDamper { c }, 0);
        let scale = u_lin.amax();
        let (e_conv, e_expl) = ((&u_conv - &u_lin).amax() / scale, (&u_expl - &u_lin).amax() / scale);
        println!("dt = {dt}: converged corrector {e_conv:.2e}, no corrector {e_expl:.2e}");
        assert!(e_conv < 1e-9, "{e_conv}");
        assert!(e_expl < 1e-3, "{e_expl}");
        errors.push(e_expl);
    }
    // Second order: halving Δt divides the predictor error by about four.
    assert!(errors[0] / errors[1] > 3.0, "order: {errors:?}");
}

#[test]
fn ramp_is_smooth_half_cosine() {
    assert_eq!(ramp(0.0, 100.0), 0.0);
    assert!((ramp(50.0, 100.0) - 0.5).abs() < 1e-15);
    assert_eq!(ramp(100.0, 100.0), 1.0);
    assert_eq!(ramp(5.0, 0.0), 1.0);
    // Zero slope at both ends: r(ε) = O(ε²).
    assert!(ramp(0.1, 100.0) < 1e-5 && 1.0 - ramp(99.9, 100.0) < 1e-5);
}

#[test]
fn invalid_inputs_are_reported() {
    let (m, k) = three_dof();
    let bad = StructuralSystem { mass: m.clone(), damping: DMatrix::zeros(2, 2), stiffness: k.clone() };
    assert!(Simulator::new(&bad, None, 0.01, NewmarkParams::default()).is_err());
    let ok = StructuralSystem { mass: m, damping: DMatrix::zeros(3, 3), stiffness: k };
    assert!(Simulator::new(&ok, None, -0.01, NewmarkParams::default()).is_err());
    let mut sim = Simulator::new(&ok, None, 0.01, NewmarkParams::default()).unwrap();
    let opts = RunOptions { duration: 1.0, ..Default::default() };
    assert!(sim.run(&mut NoLoads, &DMatrix::identity(2, 2), &opts, None).is_err());
}
