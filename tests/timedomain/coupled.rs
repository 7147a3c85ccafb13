//! The time-domain model with the coupled 8-pontoon database (`hydrodynamics.interaction`):
//! the common-pole matrix fit of the radiation memory (accuracy in a matrix norm, passivity,
//! high-frequency damping against the single-body database), regular-wave amplitudes against
//! the coupled frequency-domain RAOs, and energy decay of the free reduced bridge.

use crate::support::common;

use std::f64::consts::PI;
use std::sync::OnceLock;
use std::time::Instant;

use floatbridge::frequency::response::{self, Quantity, Response};
use floatbridge::hydro::PontoonHydro;
use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;
use floatbridge::timedomain::bridge::driver::RunConfig;
use floatbridge::timedomain::bridge::reduced::{ReducedBridge, ReductionOptions};
use floatbridge::timedomain::verify::{self, Drag, Models, RegularWave};
use floatbridge::timedomain::{Bodies, NewmarkParams, NoLoads, RunOptions, Simulator};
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
        let opts = ReductionOptions::default();
        let model = ReducedBridge::build(&bridge, &hydro, &opts).unwrap();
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
        mx.poles,
        s.states,
        mx.band.matrix,
        mx.all.matrix,
        mx.band.block,
        mx.band.block_pair,
        m.ls_error()
    );
    let dense: Vec<f64> = (1..=600).map(|k| 0.01 * k as f64).collect();
    let (worst, at) = rad.passivity(&dense);
    println!("passivity: min eigenvalue of S Re K_fit S {worst:+.4e} at {at:.2} rad/s");
    let d = &f.model.fit_data;
    let db = d.a_inf_database.as_ref().expect("the coupled database has A∞");
    let mut worst_a_inf: f64 = 0.0;
    for i in (0..db.nrows()).filter(|i| matches!(i % 6, 1..=3)) {
        let kk = d.kramers_kronig.term(i, i);
        worst_a_inf = worst_a_inf.max((rad.a_inf()[(i, i)] / db[(i, i)] - 1.0).abs());
        if i < 6 {
            println!(
                "pontoon 1 DOF {}: A∞ KK {:.4e}, database {:.4e}; KK relative error of A(ω) {:.3e}",
                i + 1,
                rad.a_inf()[(i, i)],
                db[(i, i)],
                kk.rel_error
            );
        }
    }
    println!(
        "Kramers–Kronig: largest A∞ difference (sway, heave, roll) {:.2} %; largest relative error of a diagonal term {:.3e}",
        100.0 * worst_a_inf,
        s.kk_max_rel_error
    );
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
        .map(|i| {
            (1..=30)
                .map(|k| (t.row(i) * hydro1.radiation(0.1 * k as f64).unwrap().damping * t.row(i).transpose())[0])
                .fold(0.0, f64::max)
        })
        .collect();
    let (mut worst_tail, mut excess): (f64, f64) = (0.0, 0.0);
    for w in [2.25, 2.5, 3.0] {
        let b1 = &t * hydro1.radiation(w).unwrap().damping * t.transpose();
        let (_, bfit) = rad.hydro_at(w);
        for i in (0..n).filter(|i| matches!(i % 6, 1..=3)) {
            let d = (bfit[(i, i)] - b1[(i, i)]) / peak[i];
            worst_tail = worst_tail.max(d.abs());
            excess = excess.max(d);
            if i < 6 {
                println!(
                    "ω {w:.2}: pontoon 1 DOF {}: B single {:.4e}, B fit {:.4e} ({:+.2} % of peak)",
                    i % 6 + 1,
                    b1[(i, i)],
                    bfit[(i, i)],
                    100.0 * d
                );
            }
        }
    }
    println!(
        "tail damping (heave, sway, roll): largest difference {:.2} %, largest excess {:.2} % of the peak",
        100.0 * worst_tail,
        100.0 * excess
    );
    // No spurious damping above the data (excess), and the same order as the isolated pontoon.
    assert!(excess < 0.05 && worst_tail < 0.15, "tail damping: excess {excess}, difference {worst_tail}");
    // A∞: Kramers–Kronig estimate against the database's ω = ∞ value.
    assert!(worst_a_inf < 0.06, "A∞ differs by {worst_a_inf}");
}

/// Largest relative amplitude errors (horizontal responses, vertical responses) of the
/// steady state under regular waves from −90° (beam sea) against the coupled frequency-domain
/// RAOs at `periods`, for the model `m`.
fn rao_errors(m: &ReducedBridge, periods: &[f64]) -> (f64, f64) {
    let f = fixture();
    let checked = [
        (Quantity::YG, "Pos3"),
        (Quantity::YG, "Pos1"),
        (Quantity::MZG, "Pos1"),
        (Quantity::RXG, "Pos3"),
        (Quantity::ZG, "Pos3"),
        (Quantity::MYG, "Pos3"),
    ];
    let all = response::standard_set(&f.bridge);
    let resp: Vec<Response> = checked.iter().map(|(q, p)| response::find(&all, *q, p).unwrap().1.clone()).collect();
    let (mut horizontal, mut vertical) = (0.0f64, 0.0f64);
    for &period in periods {
        let wave = RegularWave { period, amplitude: 1.0, direction_deg: -90.0, drag: Drag::None };
        // dt = 0.02 s: Newmark's period error (ωh)²/12 < 1e-4 at 5 s; the memory update is exact.
        let cfg =
            RunConfig { dt: 0.02, lead_in: 400.0, duration: 10.0 * period, output_dt: 0.04, ..Default::default() };
        let c =
            verify::regular_wave(Models { bridge: &f.bridge, hydro: &f.hydro, reduced: m }, &resp, &wave, &cfg, None)
                .unwrap();
        println!("T = {period:.2} s: {:.0} steps/s", (cfg.lead_in + cfg.duration) / cfg.dt / c.wall_s);
        for (r, (x, row)) in c.responses.iter().zip(&c.rows).enumerate() {
            let e = row.ratio() - 1.0;
            println!(
                "T = {period:5.2} s {:>4} {:>5}: RAO {:.4e}, TD {:.4e}, error {:+.3} %, phase {:+.2} deg",
                x.quantity.name(),
                x.position,
                row.fd.norm(),
                row.td.norm(),
                100.0 * e,
                row.phase_error_deg()
            );
            if r < 3 {
                horizontal = horizontal.max(e.abs());
            } else {
                vertical = vertical.max(e.abs());
            }
        }
    }
    println!(
        "largest amplitude error: horizontal {:.3} %, roll/vertical {:.3} %",
        100.0 * horizontal,
        100.0 * vertical
    );
    (horizontal, vertical)
}

/// Default model (memory from B by Eq. 2, passive) at 5, 7 and 10 s. Horizontal responses
/// (sway, in-plane moment) within 2 %: the coupled sway data are Kramers–Kronig consistent.
/// Roll and the vertical responses carry the database's own inconsistency between A(ω) and the
/// A implied by B(ω) (3–11 % of the heave block, Frobenius norm, at the database frequencies),
/// which the frequency domain uses and Eq. 2 cannot: bounded by 15 %.
#[test]
fn regular_wave_steady_state_equals_coupled_rao() {
    let (horizontal, vertical) = rao_errors(&fixture().model, &[5.0, 7.0, 10.0]);
    assert!(horizontal < 0.02, "horizontal amplitude error {horizontal}");
    assert!(vertical < 0.15, "vertical amplitude error {vertical}");
}

/// The same with the database's own A and B at its frequencies in the fit data (weight 10,
/// `FitDataOptions::knot_values`), at periods on the database grid (1.24, 0.88, 0.64 rad/s):
/// the time domain then reproduces the frequency domain within 2 % for every response, so the
/// remaining difference of the default model is the data's, not the integrator's or the
/// memory representation's. (This model is not passive between the database frequencies: a
/// diagnostic, not the default.)
#[test]
fn regular_wave_with_database_values_equals_rao_on_the_grid() {
    let f = fixture();
    let mut opts = ReductionOptions::default();
    opts.fit_data.knot_values = true;
    opts.matrix_fit.knot_weight = 10.0;
    let m = ReducedBridge::build(&f.bridge, &f.hydro, &opts).unwrap();
    let dense: Vec<f64> = (1..=300).map(|k| 0.02 * k as f64).collect();
    println!("knot-weighted fit: passivity {:?}", m.radiation().passivity(&dense));
    let periods: Vec<f64> = [1.24, 0.88, 0.64].iter().map(|w| 2.0 * PI / w).collect();
    let (horizontal, vertical) = rao_errors(&m, &periods);
    assert!(horizontal.max(vertical) < 0.02, "amplitude error {horizontal}, {vertical}");
}

/// Free vibration of the reduced bridge without structural damping (average-acceleration rule,
/// energy-conserving without memory): with the coupled radiation memory the mechanical energy
/// can only decrease, every 50 s over 500 s, from a state exciting every basis vector.
#[test]
fn free_vibration_energy_decreases() {
    let m = &fixture().model;
    let n = m.n_modes();
    let (sys, added) = common::undamped_reduced(m);
    let rad = m.radiation();
    let bodies = Bodies { map: m.bodies.map.clone(), radiation: Some(rad.clone()) };
    let mut sim = Simulator::new(&sys, Some(&bodies), 0.01, NewmarkParams::AVERAGE_ACCELERATION).unwrap();
    let (mut u, mut v) = (DVector::from_fn(n, |i, _| 0.05 / (1.0 + i as f64)), DVector::zeros(n));
    let mut e = vec![common::reduced_energy(&sys, &added, &u, &v)];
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
        e.push(common::reduced_energy(&sys, &added, &u, &v));
    }
    println!("energy every 50 s {e:.4?}");
    assert!(e.windows(2).all(|w| w[1] < w[0]), "energy must decrease: {e:?}");
}
