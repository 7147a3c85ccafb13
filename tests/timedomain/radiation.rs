//! Retardation functions, Kramers–Kronig and the state-space memory against a synthetic floating
//! body whose kernel transfer functions are known rational functions, so that A(ω), B(ω), A∞ and
//! k(t) are known exactly.

use floatbridge::C64;
use floatbridge::timedomain::{
    FitOptions, RadiationData, RadiationModel, RetardationOptions, Tail, kramers_kronig, retardation_functions,
};
use nalgebra::DMatrix;

/// c·s/(s² + 2ζω₀s + ω₀²): a passive second-order radiation term with K(0) = 0.
#[derive(Clone, Copy)]
struct Term {
    c: f64,
    w0: f64,
    zeta: f64,
}

impl Term {
    fn transfer(&self, w: f64) -> C64 {
        let s = C64::new(0.0, w);
        self.c * s / (s * s + 2.0 * self.zeta * self.w0 * s + self.w0 * self.w0)
    }
    /// k(t) = c e^{−σt}(cos ω_d t − (σ/ω_d) sin ω_d t).
    fn impulse(&self, t: f64) -> f64 {
        let sigma = self.zeta * self.w0;
        let wd = self.w0 * (1.0 - self.zeta * self.zeta).sqrt();
        self.c * (-sigma * t).exp() * ((wd * t).cos() - sigma / wd * (wd * t).sin())
    }
}

/// Synthetic 6-DOF pontoon: two terms per diagonal, surge–pitch and sway–roll couplings that
/// share the shape of one diagonal term (B(ω) positive semi-definite), everything else zero.
struct Synthetic {
    terms: Vec<Vec<Vec<Term>>>,
    a_inf: DMatrix<f64>,
}

impl Synthetic {
    fn new() -> Self {
        let mut terms = vec![vec![Vec::new(); 6]; 6];
        let diag = [
            (300.0, 0.9, 0.35, 120.0, 2.2, 0.5),
            (500.0, 0.8, 0.40, 150.0, 2.0, 0.45),
            (900.0, 1.1, 0.30, 300.0, 2.5, 0.5),
            (4.0e4, 1.0, 0.35, 1.0e4, 2.4, 0.5),
            (6.0e4, 0.95, 0.3, 2.0e4, 2.1, 0.45),
            (3.0e4, 0.85, 0.4, 8.0e3, 1.9, 0.5),
        ];
        for (i, &(c1, w1, z1, c2, w2, z2)) in diag.iter().enumerate() {
            terms[i][i] = vec![Term { c: c1, w0: w1, zeta: z1 }, Term { c: c2, w0: w2, zeta: z2 }];
        }
        for &(i, j) in &[(0usize, 4usize), (1, 3)] {
            let t = terms[i][i][0];
            let shape = Term { c: 0.4 * (terms[i][i][0].c * terms[j][j][0].c).sqrt(), ..t };
            // Same ω₀, ζ as the first term of i; the first term of j is given that shape too.
            terms[j][j][0] = Term { c: terms[j][j][0].c, w0: t.w0, zeta: t.zeta };
            terms[i][j] = vec![shape];
            terms[j][i] = vec![shape];
        }
        let a_inf = DMatrix::from_fn(6, 6, |i, j| match (i, j) {
            (0, 0) => 800.0,
            (1, 1) => 1200.0,
            (2, 2) => 2500.0,
            (3, 3) => 9.0e4,
            (4, 4) => 1.5e5,
            (5, 5) => 7.0e4,
            (0, 4) | (4, 0) => -2.0e3,
            (1, 3) | (3, 1) => 1.5e3,
            _ => 0.0,
        });
        Self { terms, a_inf }
    }

    fn k_of_iw(&self, i: usize, j: usize, w: f64) -> C64 {
        self.terms[i][j].iter().map(|t| t.transfer(w)).sum()
    }
    fn impulse(&self, i: usize, j: usize, t: f64) -> f64 {
        self.terms[i][j].iter().map(|x| x.impulse(t)).sum()
    }
    fn added_mass(&self, w: f64) -> DMatrix<f64> {
        DMatrix::from_fn(6, 6, |i, j| self.a_inf[(i, j)] + self.k_of_iw(i, j, w).im / w)
    }
    fn damping(&self, w: f64) -> DMatrix<f64> {
        DMatrix::from_fn(6, 6, |i, j| self.k_of_iw(i, j, w).re)
    }
    fn data(&self, omega: &[f64], with_a_inf: bool) -> RadiationData {
        RadiationData::new(
            omega.to_vec(),
            omega.iter().map(|w| self.added_mass(*w)).collect(),
            omega.iter().map(|w| self.damping(*w)).collect(),
            with_a_inf.then(|| self.a_inf.clone()),
        )
        .unwrap()
    }
}

fn grid() -> Vec<f64> {
    (1..=160).map(|k| 0.05 * k as f64).collect() // 0.05 … 8 rad/s
}

const NONZERO: [(usize, usize); 10] = [(0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (0, 4), (4, 0), (1, 3), (3, 1)];

#[test]
fn retardation_matches_analytic_kernels() {
    let body = Synthetic::new();
    let data = body.data(&grid(), true);
    let opts = RetardationOptions { dt: Some(0.05), t_max: 60.0, tail: Tail::Auto };
    let ret = retardation_functions(&data, &opts).unwrap();
    for &(i, j) in &NONZERO {
        let k = ret.kernel(i, j);
        let exact: Vec<f64> = ret.time().iter().map(|t| body.impulse(i, j, *t)).collect();
        let peak = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let err = k.iter().zip(&exact).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())) / peak;
        println!("k_{i}{j}: tail n = {:?}, max error / peak = {err:.2e}", ret.tail_exponent(i, j));
        assert!(err < 0.01, "k_{i}{j}: error {err}");
        // B ~ 1/ω² for these terms: the automatic tail must find n = 2.
        assert_eq!(ret.tail_exponent(i, j), Some(2.0));
    }
    // Zero terms stay zero.
    assert!(ret.kernel(2, 0).iter().all(|v| *v == 0.0));
}

#[test]
fn truncated_tail_is_worse_than_power_law() {
    // The tail carries a visible part of k(0) when the data stop at 3 rad/s.
    let body = Synthetic::new();
    let omega: Vec<f64> = (1..=60).map(|k| 0.05 * k as f64).collect();
    let data = body.data(&omega, true);
    let err = |tail| {
        let ret = retardation_functions(&data, &RetardationOptions { dt: Some(0.05), t_max: 40.0, tail }).unwrap();
        let k = ret.kernel(2, 2);
        let peak = body.impulse(2, 2, 0.0).abs();
        ret.time().iter().zip(k).fold(0.0f64, |m, (t, v)| m.max((v - body.impulse(2, 2, *t)).abs())) / peak
    };
    let (e_trunc, e_tail) = (err(Tail::Truncate), err(Tail::PowerLaw { exponent: 2.0 }));
    println!("short band: truncated {e_trunc:.3e}, power-law tail {e_tail:.3e}");
    assert!(e_tail < 0.25 * e_trunc, "{e_tail} vs {e_trunc}");
    assert!(e_tail < 0.05);
}

#[test]
fn kramers_kronig_recovers_added_mass_and_a_inf() {
    let body = Synthetic::new();
    let data = body.data(&grid(), false);
    let ret =
        retardation_functions(&data, &RetardationOptions { dt: Some(0.02), t_max: 60.0, tail: Tail::Auto }).unwrap();
    let kk = kramers_kronig(&data, &ret);
    assert!(kk.estimated);
    for &(i, j) in &NONZERO {
        let t = kk.term(i, j);
        let a_ref = body.a_inf[(i, j)];
        // A∞ relative to the diagonal scale √(A∞_ii A∞_jj).
        let scale = (body.a_inf[(i, i)] * body.a_inf[(j, j)]).sqrt();
        println!(
            "KK {i}{j}: A∞ {:.4e} (exact {a_ref:.4e}), rel error {:.2e}, diag-rel {:.2e}",
            t.a_inf, t.rel_error, t.diag_rel_error
        );
        assert!((t.a_inf - a_ref).abs() < 2e-3 * scale, "A∞_{i}{j} {} vs {a_ref}", t.a_inf);
        assert!(t.rel_error < 0.01, "KK {i}{j}: {}", t.rel_error);
    }
    // With the exact A∞ given, the check uses it and still passes.
    let kk2 = kramers_kronig(&body.data(&grid(), true), &ret);
    assert!(!kk2.estimated);
    assert_eq!(kk2.term(2, 2).a_inf, body.a_inf[(2, 2)]);
    assert!(kk2.term(2, 2).rel_error < 0.01);
    // A wrong A∞ is detected: +5 % on heave gives a large KK error.
    let mut wrong = body.a_inf.clone();
    wrong[(2, 2)] *= 1.05;
    let omega = grid();
    let bad = RadiationData::new(
        omega.clone(),
        omega.iter().map(|w| body.added_mass(*w)).collect(),
        omega.iter().map(|w| body.damping(*w)).collect(),
        Some(wrong),
    )
    .unwrap();
    assert!(kramers_kronig(&bad, &ret).term(2, 2).rel_error > 0.2);
}

#[test]
fn state_space_fit_reproduces_kernels() {
    let body = Synthetic::new();
    let data = body.data(&grid(), true);
    let model = RadiationModel::fit(&data, &body.a_inf, &FitOptions::default()).unwrap();
    assert_eq!(model.kernels().len(), NONZERO.len());
    assert_eq!(model.skipped().len(), 36 - NONZERO.len());
    for k in model.kernels() {
        println!("fit {}{}: order {}, error {:.2e}", k.i, k.j, k.order, k.fit_error);
        assert!(k.fit_error < 0.01, "kernel {}{}: {}", k.i, k.j, k.fit_error);
        assert!(k.order <= 4, "two second-order terms need at most 4 states");
        assert!(k.poles().iter().all(|p| p.re < 0.0));
        // Off the data grid (between points and beyond the band) within 1 % of the peak.
        let peak = grid().iter().map(|w| body.k_of_iw(k.i, k.j, *w).norm()).fold(0.0, f64::max);
        for w in [0.013, 0.777, 3.333, 12.0] {
            let e = (k.transfer(w) - body.k_of_iw(k.i, k.j, w)).norm() / peak;
            assert!(e < 0.01, "kernel {}{} at {w}: {e}", k.i, k.j);
        }
        // The fitted retardation function equals the analytic one.
        let kpeak = body.impulse(k.i, k.j, 0.0).abs();
        for t in [0.0, 0.5, 2.0, 7.5, 20.0] {
            let e = (k.impulse(t) - body.impulse(k.i, k.j, t)).abs() / kpeak;
            assert!(e < 0.01, "k_fit {}{} at t={t}: {e}", k.i, k.j);
        }
    }
    // Frequency-domain hydrodynamics represented by the model.
    let (a, b) = model.hydro_at(1.3);
    let (a_ex, b_ex) = (body.added_mass(1.3), body.damping(1.3));
    assert!((a - &a_ex).amax() < 1e-3 * a_ex.amax());
    assert!((b - &b_ex).amax() < 1e-3 * b_ex.amax());
}

#[test]
fn memory_stepper_equals_convolution() {
    // μ(t) = ∫₀ᵗ k(t−τ) v(τ) dτ for a smooth velocity, compared with a fine quadrature of the
    // analytic kernel; the stepper is exact for piecewise-linear v, so the error is O(h²).
    let body = Synthetic::new();
    let model = RadiationModel::fit(&body.data(&grid(), true), &body.a_inf, &FitOptions::default()).unwrap();
    let dt = 0.02;
    let mut mem = model.discretize(dt).unwrap();
    let g = mem.feedthrough();
    let vel = |t: f64| [0.3 * (0.7 * t).sin() * (1.0 - (-t).exp()), 0.0, 0.0, 0.0, 0.02 * (1.3 * t).sin(), 0.0];
    let n_steps = 1000; // 20 s
    let (mut mu_hat, mut mu) = (vec![0.0; 6], vec![0.0; 6]);
    let mut v = vel(0.0).to_vec();
    for step in 1..=n_steps {
        mem.predict(&v, &mut mu_hat);
        v = vel(step as f64 * dt).to_vec();
        mem.correct(&v);
        mem.force(&mut mu);
        for i in 0..6 {
            let gv: f64 = (0..6).map(|j| g[(i, j)] * v[j]).sum();
            assert!((mu[i] - mu_hat[i] - gv).abs() <= 1e-9 * (1.0 + mu[i].abs()), "feed-through");
        }
    }
    let t_end = n_steps as f64 * dt;
    let n_q = 40000;
    let hq = t_end / n_q as f64;
    for i in [0usize, 4] {
        let mut conv = 0.0;
        for q in 0..=n_q {
            let tau = q as f64 * hq;
            let w = if q == 0 || q == n_q { 0.5 } else { 1.0 };
            let vt = vel(tau);
            conv += w * hq * (0..6).map(|j| body.impulse(i, j, t_end - tau) * vt[j]).sum::<f64>();
        }
        let scale = body.impulse(i, i, 0.0).abs() * 0.3;
        println!("μ_{i}(20 s): stepper {:.6e}, convolution {conv:.6e}", mu[i]);
        assert!((mu[i] - conv).abs() < 1e-3 * scale, "μ_{i}: {} vs {conv}", mu[i]);
    }
}

// ---------------------------------------------------------------------------------------------
// Regular-wave steady state through the whole chain: data → KK A∞ → fit → Newmark.

use floatbridge::timedomain::{Bodies, HarmonicLoad, NewmarkParams, RunOptions, Simulator, StructuralSystem};

/// Complex amplitude X of u(t) = Re{X e^{iωt}} by least squares of a cos + b sin over the last
/// `n_periods` periods of the record.
fn steady_amplitude(time: &[f64], x: &[f64], omega: f64, n_periods: f64) -> C64 {
    let t_end = *time.last().unwrap();
    let t0 = t_end - n_periods * 2.0 * std::f64::consts::PI / omega;
    let (mut scc, mut scs, mut sss, mut sxc, mut sxs) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (t, v) in time.iter().zip(x).filter(|(t, _)| **t >= t0) {
        let (s, c) = (omega * t).sin_cos();
        scc += c * c;
        scs += c * s;
        sss += s * s;
        sxc += v * c;
        sxs += v * s;
    }
    let det = scc * sss - scs * scs;
    let a = (sxc * sss - sxs * scs) / det;
    let b = (sxs * scc - sxc * scs) / det;
    C64::new(a, -b)
}

/// Sub-matrix of the synthetic body's data for the listed DOFs.
fn sub_data(body: &Synthetic, dofs: &[usize]) -> RadiationData {
    let omega = grid();
    let pick = |m: DMatrix<f64>| DMatrix::from_fn(dofs.len(), dofs.len(), |i, j| m[(dofs[i], dofs[j])]);
    RadiationData::new(
        omega.clone(),
        omega.iter().map(|w| pick(body.added_mass(*w))).collect(),
        omega.iter().map(|w| pick(body.damping(*w))).collect(),
        None,
    )
    .unwrap()
}

/// Radiation model from data without A∞: A∞ from Kramers–Kronig, then the state-space fit.
fn model_from(data: &RadiationData) -> RadiationModel {
    let ret = retardation_functions(data, &RetardationOptions::default()).unwrap();
    let kk = kramers_kronig(data, &ret);
    RadiationModel::fit(data, &kk.a_inf, &FitOptions::default()).unwrap()
}

#[test]
fn regular_wave_heave_amplitude_equals_frequency_domain() {
    let body = Synthetic::new();
    let model = model_from(&sub_data(&body, &[2]));
    let (m, c) = (3000.0, 5000.0); // t, kN/m
    let system = StructuralSystem {
        mass: DMatrix::from_element(1, 1, m),
        damping: DMatrix::zeros(1, 1),
        stiffness: DMatrix::from_element(1, 1, c),
    };
    let bodies = Bodies { map: DMatrix::identity(1, 1), radiation: Some(model) };
    let mut sim = Simulator::new(&system, Some(&bodies), 0.01, NewmarkParams::default()).unwrap();
    let f = 1000.0; // kN
    for period in [10.5, 6.6, 4.5] {
        let w = 2.0 * std::f64::consts::PI / period;
        let mut load = HarmonicLoad { omega: w, amplitude: vec![C64::new(f, 0.0)] };
        let opts = RunOptions { duration: 400.0, ramp: 100.0, output_every: 2, ..Default::default() };
        let out = sim.run(&mut load, &DMatrix::identity(1, 1), &opts, None).unwrap();
        let x = steady_amplitude(&out.time, out.responses.column(0).as_slice(), w, 10.0);
        let z = -w * w * (m + body.added_mass(w)[(2, 2)]) + C64::new(0.0, w * body.damping(w)[(2, 2)]) + c;
        let x_ref = f / z;
        let err = (x - x_ref).norm() / x_ref.norm();
        println!(
            "T = {period} s: |x| = {:.5} m, frequency domain {:.5} m, complex error {err:.2e}",
            x.norm(),
            x_ref.norm()
        );
        assert!(err < 0.02, "T = {period}: {err}");
    }
}

#[test]
fn regular_wave_six_dof_reduced_system_equals_frequency_domain() {
    // A 6-DOF body seen through a 4-DOF Ritz basis Φ (body DOFs = Φ q), with structural damping,
    // coupled radiation kernels and a complex (phased) load on several DOFs.
    let body = Synthetic::new();
    let model = model_from(&sub_data(&body, &[0, 1, 2, 3, 4, 5]));
    let phi = DMatrix::from_row_slice(
        6,
        4,
        &[
            1.0, 0.2, 0.0, 0.1, //
            0.1, 1.0, 0.3, 0.0, //
            0.0, 0.1, 1.0, 0.2, //
            0.0, 0.02, 0.01, 0.03, //
            0.01, 0.0, 0.02, 0.04, //
            0.003, 0.01, 0.0, 0.02,
        ],
    );
    let m_b = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![3000.0, 3000.0, 3000.0, 2.0e5, 4.0e5, 5.0e5]));
    let c_b = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1500.0, 1800.0, 5000.0, 3.0e5, 6.0e5, 4.0e5]));
    let mass = phi.transpose() * &m_b * &phi;
    let stiffness = phi.transpose() * &c_b * &phi;
    let damping = &mass * 0.01 + &stiffness * 0.01;
    let system = StructuralSystem { mass: mass.clone(), damping: damping.clone(), stiffness: stiffness.clone() };
    let bodies = Bodies { map: phi.clone(), radiation: Some(model) };
    let mut sim = Simulator::new(&system, Some(&bodies), 0.01, NewmarkParams::default()).unwrap();
    let load: Vec<C64> = vec![
        C64::new(300.0, 100.0),
        C64::new(-200.0, 400.0),
        C64::new(800.0, 0.0),
        C64::new(0.0, 2.0e3),
        C64::new(5.0e3, -1.0e3),
        C64::new(1.0e3, 0.0),
    ];
    for period in [9.0, 6.0, 4.0] {
        let w = 2.0 * std::f64::consts::PI / period;
        let mut harmonic = HarmonicLoad { omega: w, amplitude: load.clone() };
        let opts = RunOptions { duration: 500.0, ramp: 100.0, output_every: 2, ..Default::default() };
        let out = sim.run(&mut harmonic, &phi, &opts, None).unwrap();
        let to_c = |m: &DMatrix<f64>| m.map(|v| C64::new(v, 0.0));
        let (a_w, b_w) = (body.added_mass(w), body.damping(w));
        let z = to_c(&stiffness) - to_c(&(&mass + phi.transpose() * &a_w * &phi)) * C64::new(w * w, 0.0)
            + to_c(&(&damping + phi.transpose() * &b_w * &phi)) * C64::new(0.0, w);
        let f = to_c(&phi.transpose()) * nalgebra::DVector::from_vec(load.clone());
        let x_ref = to_c(&phi) * z.lu().solve(&f).unwrap();
        for dof in 0..6 {
            let x = steady_amplitude(&out.time, out.responses.column(dof).as_slice(), w, 10.0);
            let err = (x - x_ref[dof]).norm() / x_ref[dof].norm();
            println!(
                "T = {period} s, DOF {dof}: |x| = {:.4e}, frequency domain {:.4e}, error {err:.2e}",
                x.norm(),
                x_ref[dof].norm()
            );
            assert!(err < 0.02, "T = {period}, DOF {dof}: {err}");
        }
    }
}

#[test]
fn passivity_check_accepts_passive_fit_and_flags_active_one() {
    let body = Synthetic::new();
    let dense: Vec<f64> = (0..400).map(|k| 0.01 * 1.02f64.powi(k)).collect(); // 0.01 … ~27 rad/s
    let model = RadiationModel::fit(&body.data(&grid(), true), &body.a_inf, &FitOptions::default()).unwrap();
    let (ratio, _) = model.passivity(&dense);
    assert!(ratio > -1e-8, "passive synthetic body judged active: {ratio}");
    // A causal but active heave term (negative residue, sharp at 1.5 rad/s) added to A and B.
    let extra = Term { c: -210.0, w0: 1.5, zeta: 0.05 };
    let omega = grid();
    let with_extra = |w: f64, m: DMatrix<f64>, part: fn(C64, f64) -> f64| {
        let mut m = m;
        m[(2, 2)] += part(extra.transfer(w), w);
        m
    };
    let active = RadiationData::new(
        omega.clone(),
        omega.iter().map(|w| with_extra(*w, body.added_mass(*w), |k, w| k.im / w)).collect(),
        omega.iter().map(|w| with_extra(*w, body.damping(*w), |k, _| k.re)).collect(),
        None,
    )
    .unwrap();
    let model = RadiationModel::fit(&active, &body.a_inf, &FitOptions::default()).unwrap();
    let (ratio, at) = model.passivity(&dense);
    println!("active band: ratio {ratio:.3}, at ω = {at:.2}");
    assert!(ratio < -0.05 && (at - 1.5).abs() < 0.5);
}
