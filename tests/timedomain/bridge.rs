//! The bridge-level time-domain model against the frequency domain on the paper's bridge:
//! regular-wave amplitudes against the RAOs, irregular-sea standard deviations against the
//! stochastic analysis within their sampling error, nonlinear against linearised drag, the Y2
//! decay period against the modal analysis, energy conservation and passivity of the reduced
//! model, and the effect of the radiation-fit accuracy on a standard deviation.
//!
//! Sampling error of a std from a Gaussian record of length T: ε = √(π ∫S² dω / (2 T m0²))
//! ([`relative_std_sampling_error`]); for case 532 and T = 1800 s it is 3.5–4.9 % depending on
//! the response (printed).

use crate::support::common;

use std::sync::OnceLock;

use floatbridge::frequency::modal;
use floatbridge::frequency::response::{self, Quantity, Response};
use floatbridge::hydro::PontoonHydro;
use floatbridge::model::ModelFile;
use floatbridge::statistics::relative_std_sampling_error;
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::structure::Bridge;
use floatbridge::timedomain::bridge::driver::{RunConfig, Simulation, decay, simulate};
use floatbridge::timedomain::bridge::loads::{BridgeLoads, DragModel};
use floatbridge::timedomain::bridge::reduced::{ReducedBridge, ReductionOptions, stiffness_only};
use floatbridge::timedomain::bridge::synthesis::{Amplitudes, SynthesisOptions, WaveRecord};
use floatbridge::timedomain::core::signal::series_stats;
use floatbridge::timedomain::verify::{self, Drag, Models, RegularWave};
use floatbridge::timedomain::{Bodies, FitOptions, NewmarkParams, NoLoads, RunOptions, Simulator, StructuralSystem};
use floatbridge::waves::{SeaState, SeaStates};
use nalgebra::{DMatrix, DVector};

struct Fixture {
    bridge: Bridge,
    hydro: PontoonHydro,
    model: ReducedBridge,
    seas: SeaStates,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let root = env!("CARGO_MANIFEST_DIR");
        let file = ModelFile::load(std::path::Path::new(&format!("{root}/inputs/bridge.toml")), &[]).unwrap();
        let bridge = Bridge::build(&file).unwrap();
        let hydro = PontoonHydro::load(&bridge).unwrap();
        let model = ReducedBridge::build(&bridge, &hydro, &ReductionOptions::default()).unwrap();
        let seas = SeaStates::load(format!("{root}/inputs/seastates.toml")).unwrap();
        Fixture { bridge, hydro, model, seas }
    })
}

/// (quantity, position) pairs of the regular-wave check: displacements at Pos3 and Pos1 and
/// section forces at the gauges.
const CHECKED: [(Quantity, &str); 10] = [
    (Quantity::YG, "Pos3"),
    (Quantity::ZG, "Pos3"),
    (Quantity::RXG, "Pos3"),
    (Quantity::YG, "Pos1"),
    (Quantity::FXG, "Pos3"),
    (Quantity::MYG, "Pos3"),
    (Quantity::MZG, "Pos3"),
    (Quantity::QYG, "Pos1"),
    (Quantity::MYG, "Pos1"),
    (Quantity::MZG, "Pos1"),
];

fn checked_responses(bridge: &Bridge) -> Vec<Response> {
    let all = response::standard_set(bridge);
    CHECKED.iter().map(|(q, p)| response::find(&all, *q, p).unwrap().1.clone()).collect()
}

/// Largest relative amplitude error and phase error [deg] of the steady state against the RAOs
/// at `periods` for the model `m` (the library's regular-wave check), printing each.
fn rao_errors(m: &ReducedBridge, periods: &[f64], verbose: bool) -> (f64, f64) {
    let f = fixture();
    let resp = checked_responses(&f.bridge);
    let (mut amp_err, mut phase_err) = (0.0f64, 0.0f64);
    for &period in periods {
        let wave = RegularWave { period, amplitude: 1.0, direction_deg: -90.0, drag: Drag::None };
        let cfg = RunConfig { lead_in: 400.0, duration: 10.0 * period, output_dt: 0.05, ..Default::default() };
        let c =
            verify::regular_wave(Models { bridge: &f.bridge, hydro: &f.hydro, reduced: m }, &resp, &wave, &cfg, None)
                .unwrap();
        for (resp, row) in c.responses.iter().zip(&c.rows) {
            let (ea, ep) = (row.ratio() - 1.0, row.phase_error_deg());
            if verbose {
                println!(
                    "T = {period:5.2} s {:>4} {:>5}: RAO {:.4e}, TD {:.4e}, error {:+.3} %, phase {:+.2} deg",
                    resp.quantity.name(),
                    resp.position,
                    row.fd.norm(),
                    row.td.norm(),
                    100.0 * ea,
                    ep
                );
            }
            amp_err = amp_err.max(ea.abs());
            phase_err = phase_err.max(ep.abs());
        }
    }
    (amp_err, phase_err)
}

#[test]
fn regular_wave_steady_state_equals_rao() {
    let (amp, phase) = rao_errors(&fixture().model, &[5.0, 7.0, 10.0], true);
    println!("largest amplitude error {:.3} %, phase error {:.2} deg", 100.0 * amp, phase);
    assert!(amp < 0.02, "amplitude error {amp}");
    assert!(phase < 2.0, "phase error {phase} deg");
}

/// Modal truncation: the RAO error of the reduced model for fewer modes and without the static
/// correction vectors. The axial force and the in-plane moments respond quasi-statically through
/// modes far above the wave band, so the modes alone converge slowly; the static correction
/// restores them.
#[test]
fn truncation_study() {
    let f = fixture();
    let mut rows = Vec::new();
    for (omega_max, stat) in [(9.0, false), (20.0, false), (4.0, true)] {
        let opts = ReductionOptions { omega_max, static_correction: stat, ..Default::default() };
        let m = f.model.with_basis(&f.bridge, &f.hydro, &opts).unwrap();
        let (amp, phase) = rao_errors(&m, &[5.0, 7.0, 10.0], false);
        println!(
            "modes up to {omega_max:4.1} rad/s ({:3} modes), static correction {stat:5}: {} vectors, largest RAO amplitude error {:6.2} %, phase {:6.2} deg",
            m.n_eigenmodes,
            m.n_modes(),
            100.0 * amp,
            phase
        );
        rows.push((stat, m.n_modes(), amp));
    }
    // Without static correction, even 3× the wave band leaves a large error (the axial force).
    assert!(rows[0].2 > 0.1, "modes to 9 rad/s without static correction: {}", rows[0].2);
    // The static correction makes the reduced model converge, with fewer vectors than modes alone.
    assert!(
        rows[2].2 < 0.02 && rows[2].2 < rows[1].2 && rows[2].1 < 2 * rows[1].1,
        "static correction must converge: {rows:?}"
    );
}

fn sea(case: &str) -> &'static SeaState {
    fixture().seas.case(case).unwrap()
}

/// Frequency-domain stochastic response of the standard set (stiffness coefficients only).
fn frequency_domain(case: &str) -> (Vec<Response>, SeaResponse) {
    let f = fixture();
    let resp = stiffness_only(&response::standard_set(&f.bridge));
    let fd = sea_response::analyse(
        &f.bridge,
        &f.hydro,
        &resp,
        sea(case),
        &sea_response::omega_grid(&f.bridge),
        0.0,
        &DragOptions::default(),
    )
    .unwrap();
    (resp, fd)
}

fn run_sea(
    m: &ReducedBridge,
    case: &str,
    resp: &[Response],
    drag: DragModel,
    synth: &SynthesisOptions,
    cfg: &RunConfig,
) -> Simulation {
    let f = fixture();
    let waves = WaveRecord::irregular(m, &f.bridge, &f.hydro, sea(case), synth).unwrap();
    let mut loads = BridgeLoads::new(m, &waves, drag, m.mean_current(Some(sea(case)))).unwrap();
    simulate(m, &mut loads, &m.response_matrix(resp), cfg, None).unwrap()
}

fn stds(sim: &Simulation) -> Vec<f64> {
    (0..sim.values.ncols()).map(|r| series_stats(sim.values.column(r).as_slice(), sim.sample_dt).unwrap().std).collect()
}

/// Responses with a non-negligible frequency-domain std (the shear forces and torsion at the
/// middle are zero by symmetry).
fn significant(fd: &SeaResponse) -> Vec<usize> {
    let big = fd.stats.iter().map(|s| s.std).fold(0.0, f64::max);
    (0..fd.stats.len()).filter(|&r| fd.stats[r].std > 1e-6 * big).collect()
}

/// Linearised drag, same coefficients as the frequency domain. (a) A Gaussian sea (Rayleigh
/// amplitudes), 30 min: every std within 3 sampling standard errors. (b) Deterministic
/// amplitudes and a window of exactly one repeat period: the realised wave variance is exact,
/// so the std must match closely (limited by the model differences: modal reduction, radiation
/// fit, frequency grids), here within 3 %.
#[test]
fn irregular_linearised_std_within_sampling_error() {
    let f = fixture();
    let (resp, fd) = frequency_domain("532");
    let drag = DragModel::Linearised(fd.drag.elements.clone());
    let cfg = RunConfig { duration: 1800.0, ..Default::default() };
    let synth = SynthesisOptions { length: 2100.0, seed: 7, amplitudes: Amplitudes::Rayleigh, ..Default::default() };
    let sim = run_sea(&f.model, "532", &resp, drag.clone(), &synth, &cfg);
    let td = stds(&sim);
    let eta = series_stats(&sim.elevation, sim.sample_dt).unwrap().std;
    println!(
        "(a) Gaussian sea, 1800 s: wave elevation std {eta:.4} m (Hs/4 = {:.4} m)",
        sea("532").spectrum.hs() / 4.0
    );
    let mut worst: f64 = 0.0;
    for r in significant(&fd) {
        let eps = relative_std_sampling_error(&fd.omegas, &fd.spectra[r], cfg.duration).unwrap();
        let z = (td[r] / fd.stats[r].std - 1.0) / eps;
        println!(
            "  {:>4} {:>5}: FD {:.4e}, TD {:.4e}, ratio {:.4}, sampling error {:.2} %, z {z:+.2}",
            resp[r].quantity.name(),
            resp[r].position,
            fd.stats[r].std,
            td[r],
            td[r] / fd.stats[r].std,
            100.0 * eps
        );
        assert!(eps > 0.02 && eps < 0.08, "sampling error {eps}");
        assert!(z.abs() < 3.0, "{} {}: z = {z}", resp[r].quantity.name(), resp[r].position);
        worst = worst.max(z.abs());
    }
    println!("  largest |z| = {worst:.2}");

    // (b) one full repeat period of 2^14 samples of 0.1 s.
    let period = 16384.0 * 0.1;
    let cfg = RunConfig { duration: period, output_dt: 0.1, ..Default::default() };
    let synth = SynthesisOptions { length: period, seed: 7, ..Default::default() };
    let sim = run_sea(&f.model, "532", &resp, drag, &synth, &cfg);
    let td = stds(&sim);
    let eta = series_stats(&sim.elevation, sim.sample_dt).unwrap().std;
    println!("(b) deterministic amplitudes, one repeat period ({period} s): wave elevation std {eta:.5} m");
    assert!((eta / (sea("532").spectrum.hs() / 4.0) - 1.0).abs() < 1e-3, "elevation std {eta}");
    let mut worst: f64 = 0.0;
    for r in significant(&fd) {
        let ratio = td[r] / fd.stats[r].std;
        worst = worst.max((ratio - 1.0).abs());
        assert!((ratio - 1.0).abs() < 0.03, "{} {}: ratio {ratio}", resp[r].quantity.name(), resp[r].position);
    }
    println!("  largest |TD/FD − 1| = {:.2} %", 100.0 * worst);
}

/// Nonlinear drag against the linearisation, same waves: with the following current of test
/// 533 the mean drag force (paper Eq. 5 with U = 0.92 m/s) dominates. Per response type the
/// std ratio is printed; the test asserts loose physical bounds (the quadratic drag is
/// equivalent-linearised about the same Gaussian statistics, so the std may differ by the
/// non-Gaussian part only: within −25 % … +50 %) and that the static mean response to the drag agrees
/// with the frequency domain's E[f] (exact for a Gaussian relative velocity) within 5 %.
#[test]
fn nonlinear_drag_against_linearised() {
    let f = fixture();
    let cfg = RunConfig { duration: 1200.0, ..Default::default() };
    let synth = SynthesisOptions { length: 1500.0, seed: 3, ..Default::default() };
    for case in ["532", "533"] {
        let (resp, fd) = frequency_domain(case);
        let lin = stds(&run_sea(&f.model, case, &resp, DragModel::Linearised(fd.drag.elements.clone()), &synth, &cfg));
        let sim = run_sea(&f.model, case, &resp, DragModel::Nonlinear, &synth, &cfg);
        let nl = stds(&sim);
        println!("case {case}: nonlinear / linearised drag std ratio per response type (mean, min, max)");
        let sig = significant(&fd);
        for q in Quantity::ALL {
            let r: Vec<f64> = sig.iter().filter(|&&r| resp[r].quantity == q).map(|&r| nl[r] / lin[r]).collect();
            if r.is_empty() {
                continue;
            }
            let (lo, hi) = r.iter().fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(*v), b.max(*v)));
            println!("  {:>4}: {:.4} ({lo:.4} … {hi:.4})", q.name(), r.iter().sum::<f64>() / r.len() as f64);
            assert!(lo > 0.75 && hi < 1.5, "{case} {}: ratios {lo} … {hi}", q.name());
        }
        if case == "533" {
            // Responses with a clear static part (axial force, torsion, end moments).
            let clear: Vec<usize> =
                sig.iter().copied().filter(|&r| fd.mean[r].abs() > 0.04 * fd.stats[r].std).collect();
            assert!(clear.len() >= 5, "the current must load the bridge");
            for r in clear {
                let mean = sim.values.column(r).mean();
                println!(
                    "  mean {:>4} {:>5}: time domain {mean:+.4e}, frequency domain {:+.4e} ({:.1} % of the std)",
                    resp[r].quantity.name(),
                    resp[r].position,
                    fd.mean[r],
                    100.0 * fd.mean[r].abs() / fd.stats[r].std
                );
                assert!((mean / fd.mean[r] - 1.0).abs() < 0.05, "mean {mean} against {}", fd.mean[r]);
            }
        }
    }
}

/// Decay test of Y2: the damped period and the damping ratio of the time-domain model (radiation
/// memory, Rayleigh damping) against the damped pole of the modal analysis.
#[test]
fn decay_y2_matches_modal_analysis() {
    let f = fixture();
    let modes = modal::analyse_bridge(&f.bridge, 3, true).unwrap();
    let y2 = modes.iter().find(|m| m.label == "Y2").unwrap();
    let (est, _) = decay(&f.model, &y2.shape, 1.0, 30.0 * y2.damped_period, 0.01, NewmarkParams::default()).unwrap();
    println!(
        "Y2: decay period {:.3} s, modal damped period {:.3} s (undamped {:.3} s); damping ratio {:.4} against {:.4}; {} cycles",
        est.period, y2.damped_period, y2.period, est.damping_ratio, y2.damping_ratio, est.cycles
    );
    assert!((est.period / y2.damped_period - 1.0).abs() < 0.01);
    assert!((est.damping_ratio / y2.damping_ratio - 1.0).abs() < 0.1);
}

/// The reduced bridge without damping: with A∞ only (no memory) and the average-acceleration
/// rule the energy is conserved to rounding; with the fitted radiation memory it can only
/// decrease, monotonically over 1000 s, from a state exciting every basis vector (passivity, in
/// particular above the database band where the fit is constrained only by the causal
/// continuation; without it this test gains energy), and the bridge modes lose most of it.
#[test]
fn reduced_bridge_energy() {
    let m = &fixture().model;
    let n = m.n_modes();
    let (sys, added) = common::undamped_reduced(m);
    let rad = m.radiation();
    let mass_inf = StructuralSystem { mass: &sys.mass + &added, ..sys.clone() };
    let all = DVector::from_fn(n, |i, _| 0.05 / (1.0 + i as f64));
    let opts = RunOptions {
        duration: 200.0,
        ramp: 0.0,
        output_every: 1000,
        initial_displacement: Some(all.clone()),
        ..Default::default()
    };
    let zero = DMatrix::zeros(n, n);
    let mut sim = Simulator::new(&mass_inf, None, 0.01, NewmarkParams::AVERAGE_ACCELERATION).unwrap();
    let out = sim.run(&mut NoLoads, &DMatrix::identity(n, n), &opts, None).unwrap();
    let e0 = common::reduced_energy(&mass_inf, &zero, &all, &DVector::zeros(n));
    let e1 = common::reduced_energy(&mass_inf, &zero, &out.final_state.u, &out.final_state.v);
    println!("no memory: E0 = {e0:.6e}, E(200 s) = {e1:.6e}, relative change {:.2e}", e1 / e0 - 1.0);
    assert!((e1 / e0 - 1.0).abs() < 1e-9);

    let bodies = Bodies { map: m.bodies.map.clone(), radiation: Some(rad.clone()) };
    let mut sim = Simulator::new(&sys, Some(&bodies), 0.01, NewmarkParams::AVERAGE_ACCELERATION).unwrap();
    let modes_only = DVector::from_fn(n, |i, _| if i < m.n_eigenmodes { all[i] } else { 0.0 });
    for (name, u0) in [("every basis vector", all), ("eigenmodes only", modes_only)] {
        let (mut u, mut v) = (u0, DVector::zeros(n));
        let mut e = vec![common::reduced_energy(&sys, &added, &u, &v)];
        for _ in 0..10 {
            let o = RunOptions {
                duration: 100.0,
                initial_displacement: Some(u.clone()),
                initial_velocity: Some(v.clone()),
                ..opts.clone()
            };
            let out = sim.run(&mut NoLoads, &DMatrix::identity(n, n), &o, None).unwrap();
            (u, v) = (out.final_state.u, out.final_state.v);
            e.push(common::reduced_energy(&sys, &added, &u, &v));
        }
        println!("with radiation memory, {name}: energy every 100 s {e:.4?}");
        assert!(e.windows(2).all(|w| w[1] < w[0]), "{name}: energy must decrease: {e:?}");
        if name == "eigenmodes only" {
            assert!(e[10] < 0.1 * e[0], "radiation damping must act on the bridge modes: {e:?}");
        }
    }
}

/// Effect of the radiation-memory fit accuracy on the std of an irregular run (no drag, same
/// waves): a loose fit (1 % target, ≤ 10 states per kernel) and the default (0.3 %, ≤ 12)
/// against a tight one (0.1 %, ≤ 16). The std must move by less than the fit error.
#[test]
fn radiation_fit_accuracy_effect_on_std() {
    let f = fixture();
    let with_fit = |target_error: f64, max_order: usize| {
        let opts = ReductionOptions {
            fit: FitOptions { target_error, max_order, ..Default::default() },
            ..Default::default()
        };
        ReducedBridge::build(&f.bridge, &f.hydro, &opts).unwrap()
    };
    let (loose, tight) = (with_fit(1e-2, 10), with_fit(1e-3, 16));
    let models = [("loose", &loose), ("default", &f.model), ("tight", &tight)];
    for (name, m) in models {
        let s = m.radiation_summary();
        println!(
            "{name:>7} fit: {} states, largest kernel error {:.2e} in band, {:.2e} with continuation",
            s.states, s.max_fit_error_band, s.max_fit_error
        );
    }
    let resp = checked_responses(&f.bridge);
    let cfg = RunConfig { duration: 1200.0, ..Default::default() };
    let synth = SynthesisOptions { length: 1500.0, seed: 5, ..Default::default() };
    let reference = stds(&run_sea(&tight, "532", &resp, DragModel::Off, &synth, &cfg));
    for (name, m) in &models[..2] {
        let s = stds(&run_sea(m, "532", &resp, DragModel::Off, &synth, &cfg));
        let mut worst: f64 = 0.0;
        for (r, x) in resp.iter().enumerate() {
            let d = s[r] / reference[r] - 1.0;
            println!(
                "  {name:>7}: {:>4} {:>5} std {:.4e} against {:.4e} (tight), {:+.3} %",
                x.quantity.name(),
                x.position,
                s[r],
                reference[r],
                100.0 * d
            );
            worst = worst.max(d.abs());
        }
        println!("{name} fit: largest std difference to the tight fit {:.3} %", 100.0 * worst);
        assert!(worst < m.radiation_summary().max_fit_error, "{name}: {worst}");
    }
}
