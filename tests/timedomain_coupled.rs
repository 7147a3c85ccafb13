//! The time-domain model with the coupled 8-pontoon database (`hydrodynamics.interaction`):
//! the common-pole matrix fit of the radiation memory (accuracy in a matrix norm, passivity,
//! high-frequency damping against the single-body database), regular-wave amplitudes against
//! the coupled frequency-domain RAOs, and energy decay of the free reduced bridge.

use std::f64::consts::PI;
use std::sync::OnceLock;
use std::time::Instant;

use floatbridge::fem::Bridge;
use floatbridge::model::ModelFile;
use floatbridge::response::{self, Quantity, Response};
use floatbridge::solve::{self, PontoonHydro};
use floatbridge::timedomain::bridge::{BridgeLoads, DragModel, ReducedBridge, ReductionOptions, RunConfig, simulate, stiffness_only};
use floatbridge::timedomain::signal::harmonic_fit;
use floatbridge::timedomain::synthesis::WaveRecord;
use floatbridge::timedomain::{Bodies, NewmarkParams, NoLoads, RunOptions, Simulator, StructuralSystem};
use nalgebra::{DMatrix, DVector};

struct Fixture {
    bridge: Bridge,
    hydro: PontoonHydro,
    model: ReducedBridge,
}

fn bridge(interaction: bool) -> Bridge {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut ov = vec!["analysis.omega_range=[0.2, 2.0]".to_string()];
    if interaction {
        ov.push("hydrodynamics.interaction=true".into());
    }
    let file = ModelFile::load(std::path::Path::new(&format!("{root}/inputs/bridge.toml")), &ov).unwrap();
    Bridge::build(&file).unwrap()
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let bridge = bridge(true);
        let hydro = PontoonHydro::load(&bridge).unwrap();
        assert!(hydro.is_coupled());
        let t = Instant::now();
        let model = ReducedBridge::build(&bridge, &hydro, &ReductionOptions::default()).unwrap();
        println!("coupled model build {:.1} s", t.elapsed().as_secs_f64());
        Fixture { bridge, hydro, model }
    })
}

/// Node → body force transform T (6P × 6P), from the model's own map of node forces.
fn node_to_body(m: &ReducedBridge, n: usize) -> DMatrix<f64> {
    let mut t = DMatrix::zeros(n, n);
    for c in 0..n {
        let e = DVector::from_fn(n, |r, _| floatbridge::C64::new(if r == c { 1.0 } else { 0.0 }, 0.0));
        for (r, v) in m.body_forces(&e).iter().enumerate() {
            t[(r, c)] = v.re;
        }
    }
    t
}

/// Fit accuracy in the matrix norm over the database band, stability, passivity of Re K_fit on
/// a dense grid (0.01–6 rad/s, i.e. between the database frequencies, below them and above),
/// and the diagonal damping above the coupled database's 2 rad/s against the single-body
/// database (which extends to 3 rad/s): the fit must not invent high-frequency damping.
#[test]
fn matrix_fit_accuracy_passivity_and_tail() {
    let f = fixture();
    let s = f.model.radiation_summary();
    let mx = s.matrix.expect("coupled model uses the matrix fit");
    let rad = f.model.radiation();
    let m = rad.matrix().unwrap();
    println!(
        "matrix fit: {} poles, {} states; error (matrix norm) {:.4} in band, {:.4} with continuation; worst block {:.4} at pontoons {:?}; LS error {:.4}",
        mx.poles, s.states, mx.band.matrix, mx.all.matrix, mx.band.block, mx.band.block_pair, m.ls_error()
    );
    let dense: Vec<f64> = (1..=600).map(|k| 0.01 * k as f64).collect();
    let (worst, at) = rad.passivity(&dense);
    println!("passivity: min eigenvalue of S Re K_fit S {worst:+.4e} at {at:.2} rad/s");
    println!("Kramers–Kronig: largest diagonal relative error {:.3e}", s.kk_max_rel_error);
    assert!(mx.band.matrix < 0.03 && mx.band.block < 0.05, "fit error {:?}", mx.band);
    assert!(m.poles().iter().all(|(p, _)| p.re < 0.0), "unstable pole");
    assert!(worst > -0.02, "non-passive by {worst} at {at} rad/s");

    // Diagonal damping of each pontoon's heave, sway and roll above 2 rad/s: single-body
    // database against the coupled fit (body axes), relative to the single-body peak.
    let single = bridge(false);
    let hydro1 = PontoonHydro::load(&single).unwrap();
    let n = 6 * hydro1.n_pontoons();
    let t = node_to_body(&f.model, n);
    let peak: Vec<f64> = (0..n)
        .map(|i| (1..=30).map(|k| (t.row(i) * hydro1.radiation(0.1 * k as f64).unwrap().damping * t.row(i).transpose())[0]).fold(0.0, f64::max))
        .collect();
    let mut worst_tail: f64 = 0.0;
    for w in [2.25, 2.5, 3.0] {
        let b1 = &t * hydro1.radiation(w).unwrap().damping * t.transpose();
        let (_, bfit) = rad.hydro_at(w);
        for i in (0..n).filter(|i| matches!(i % 6, 1..=3)) {
            let d = (bfit[(i, i)] - b1[(i, i)]) / peak[i];
            worst_tail = worst_tail.max(d.abs());
            if i < 6 {
                println!("ω {w:.2}: pontoon 1 DOF {}: B single {:.4e}, B fit {:.4e} ({:+.2} % of peak)", i % 6 + 1, b1[(i, i)], bfit[(i, i)], 100.0 * d);
            }
        }
    }
    println!("largest tail damping difference (heave, sway, roll) {:.2} % of the peak", 100.0 * worst_tail);
    assert!(worst_tail < 0.1, "tail damping differs by {worst_tail} of the peak");
}

fn periods() -> Vec<f64> {
    match std::env::var("FB_PERIODS") {
        Ok(_) => vec![2.0 * PI / 1.24, 2.0 * PI / 0.88, 2.0 * PI / 0.64],
        Err(_) => vec![5.0, 7.0, 10.0],
    }
}

/// Regular waves from −90° (beam sea): steady-state amplitudes of displacements and section
/// forces against the frequency-domain RAOs of the coupled system.
#[test]
fn regular_wave_steady_state_equals_coupled_rao() {
    let f = fixture();
    let checked = [
        (Quantity::YG, "Pos3"),
        (Quantity::ZG, "Pos3"),
        (Quantity::RXG, "Pos3"),
        (Quantity::YG, "Pos1"),
        (Quantity::MYG, "Pos3"),
        (Quantity::MZG, "Pos1"),
    ];
    let all = response::standard_set(&f.bridge);
    let resp: Vec<Response> =
        stiffness_only(&checked.iter().map(|(q, p)| response::find(&all, *q, p).unwrap().1.clone()).collect::<Vec<_>>());
    let rao = solve::raos(&f.bridge, &resp, &periods(), &[-90.0]).unwrap();
    let m = &f.model;
    let rmat = m.response_matrix(&resp);
    let mut worst: f64 = 0.0;
    for (i, &w) in rao.omegas.iter().enumerate() {
        let waves = WaveRecord::regular(m, &f.bridge, &f.hydro, w, 1.0, (-90.0f64).to_radians()).unwrap();
        let mut loads = BridgeLoads::new(m, &waves, DragModel::Off, vec![[0.0; 3]; 8]).unwrap();
        let period = 2.0 * PI / w;
        let cfg = RunConfig { lead_in: 400.0, duration: 10.0 * period, output_dt: 0.05, ..Default::default() };
        let t = Instant::now();
        let sim = simulate(m, &mut loads, &rmat, &cfg, None).unwrap();
        let steps = (cfg.lead_in + cfg.duration) / cfg.dt;
        println!("T = {period:.2} s: {:.0} steps/s", steps / t.elapsed().as_secs_f64());
        for (r, x) in resp.iter().enumerate() {
            let (z, _) = harmonic_fit(&sim.time, sim.values.column(r).as_slice(), w).unwrap();
            let h = rao.values[i][(r, 0)];
            let e = z.norm() / h.norm() - 1.0;
            println!(
                "T = {period:5.2} s {:>4} {:>5}: RAO {:.4e}, TD {:.4e}, error {:+.3} %, phase {:+.2} deg",
                x.quantity.name(),
                x.position,
                h.norm(),
                z.norm(),
                100.0 * e,
                (z / h).arg().to_degrees()
            );
            worst = worst.max(e.abs());
        }
    }
    println!("largest amplitude error {:.3} %", 100.0 * worst);
    assert!(worst < 0.02, "amplitude error {worst}");
}

fn energy(sys: &StructuralSystem, added: &DMatrix<f64>, u: &DVector<f64>, v: &DVector<f64>) -> f64 {
    0.5 * v.dot(&((&sys.mass + added) * v)) + 0.5 * u.dot(&(&sys.stiffness * u))
}

/// Free vibration of the reduced bridge without structural damping (average-acceleration rule,
/// energy-conserving without memory): with the coupled radiation memory the mechanical energy
/// can only decrease, every 50 s over 500 s, from a state exciting every basis vector.
#[test]
fn free_vibration_energy_decreases() {
    let m = &fixture().model;
    let n = m.n_modes();
    let sys = StructuralSystem { damping: DMatrix::zeros(n, n), ..m.system.clone() };
    let rad = m.radiation();
    let added = m.bodies.map.transpose() * rad.a_inf() * &m.bodies.map;
    let added = (&added + added.transpose()) * 0.5;
    let bodies = Bodies { map: m.bodies.map.clone(), radiation: Some(rad.clone()) };
    let mut sim = Simulator::new(&sys, Some(&bodies), 0.01, NewmarkParams::AVERAGE_ACCELERATION).unwrap();
    let (mut u, mut v) = (DVector::from_fn(n, |i, _| 0.05 / (1.0 + i as f64)), DVector::zeros(n));
    let mut e = vec![energy(&sys, &added, &u, &v)];
    for _ in 0..10 {
        let o = RunOptions {
            duration: 50.0,
            ramp: 0.0,
            output_every: 1000,
            initial_displacement: Some(u.clone()),
            initial_velocity: Some(v.clone()),
            ..Default::default()
        };
        let out = sim.run(&mut NoLoads, &DMatrix::identity(n, n), &o, None).unwrap();
        (u, v) = (out.final_state.u, out.final_state.v);
        e.push(energy(&sys, &added, &u, &v));
    }
    println!("energy every 50 s {e:.4?}");
    assert!(e.windows(2).all(|w| w[1] < w[0]), "energy must decrease: {e:?}");
}

#[test]
#[ignore]
fn diagnose_added_mass() {
    let f = fixture();
    let n = 48;
    let t = node_to_body(&f.model, n);
    let rad = f.model.radiation();
    let d = &f.model.fit_data.data;
    for w in [0.2, 0.3, 0.64, 0.88, 1.24, 1.6, 2.0] {
        let r = f.hydro.radiation(w).unwrap();
        let a_db = &t * r.added_mass * t.transpose();
        let b_db = &t * r.damping * t.transpose();
        let (a_fit, b_fit) = rad.hydro_at(w);
        let k = d.omega().iter().position(|x| (x - w).abs() < 1e-6);
        let heave = |m: &DMatrix<f64>| DMatrix::from_fn(8, 8, |p, q| m[(6 * p + 2, 6 * q + 2)]);
        let sway = |m: &DMatrix<f64>| DMatrix::from_fn(8, 8, |p, q| m[(6 * p + 1, 6 * q + 1)]);
        let rel = |a: DMatrix<f64>, b: DMatrix<f64>| (&a - &b).norm() / b.norm();
        print!("ω {w}: heave A fit/db {:.4} B {:.4}; sway A {:.4} B {:.4}", rel(heave(&a_fit), heave(&a_db)), rel(heave(&b_fit), heave(&b_db)), rel(sway(&a_fit), sway(&a_db)), rel(sway(&b_fit), sway(&b_db)));
        if let Some(k) = k {
            print!("; data: heave A {:.4} B {:.4}", rel(heave(&d.added_mass()[k]), heave(&a_db)), rel(heave(&d.damping()[k]), heave(&b_db)));
        }
        println!("  A33 p4 db {:.1} fit {:.1}", a_db[(20, 20)], a_fit[(20, 20)]);
    }
}
