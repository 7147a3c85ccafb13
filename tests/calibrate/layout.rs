//! The `pontoon_layout` effect: symmetric pontoon positions with the ballast that follows them,
//! and the mass-balance prior on the end reaction and on what each pontoon pair carries.
//!
//! The synthetic truth moves the layout along the direction the mass balance constrains least
//! (all pairs outwards, the outer pairs most: P5/P4 +3.8, P6/P3 +4.2, P7/P2 +9.2, P8/P1 +5.2 m,
//! end spans 24.0 → 18.8 m); its end reaction and pair excesses stay within the ±40 t of the
//! tables' rounding (checked below).

use crate::support::calibrate::*;
use crate::support::common::default_model;
use floatbridge::calibrate::Observation;
use floatbridge::calibrate::effects::{self, Effect};
use floatbridge::calibrate::layout::mass_balance;
use floatbridge::hydro::PontoonHydro;
use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;

/// The truth's positive-half positions (P5..P8) \[m\].
const TRUTH: [f64; 4] = [71.5, 177.2, 308.6, 403.6];

fn layout_effect() -> Effect {
    let file = default_model(&[]);
    let lib = effects::library(&file, None);
    lib.into_iter().find(|e| e.name == "pontoon_layout").expect("pontoon_layout in the library")
}

fn bridge_with(ov: &[String]) -> Bridge {
    Bridge::build(&ModelFile::load(&model_path(), ov).expect("model loads")).expect("bridge builds")
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn overrides_move_ballast_with_pontoons_and_keep_span_ballast_at_midpoints() {
    let e = layout_effect();
    let l = e.layout().expect("layout");
    assert_eq!(l.names, ["P5", "P6", "P7", "P8"]);
    assert_eq!(e.params.len(), 4);
    assert!(e.params.iter().all(|p| p.unit == "m" && p.prior_sigma == 10.0));
    // Identified by on_pontoon and equal s (Ballast 1–8) and by the span midpoints (9–17).
    assert_eq!(l.riders.len(), 8);
    assert_eq!(l.span_ballast.len(), 9);
    let file = ModelFile::load(&model_path(), &e.overrides(&TRUTH)).expect("model with the moved layout");
    let m = &file.model;
    let mut s: Vec<f64> = m.pontoons.iter().map(|p| p.s).collect();
    let expect = [-403.6, -308.6, -177.2, -71.5, 71.5, 177.2, 308.6, 403.6];
    for (a, b) in s.iter().zip(expect) {
        assert!((a - b).abs() < 1e-9, "{s:?}");
    }
    for (i, p) in m.pontoons.iter().enumerate() {
        let riding: Vec<&str> =
            m.point_masses.iter().filter(|pm| pm.on_pontoon && pm.s == p.s).map(|pm| pm.name.as_str()).collect();
        assert_eq!(riding, [format!("Ballast {}", i + 1)], "{}", p.name);
    }
    s.sort_by(f64::total_cmp);
    s.insert(0, -422.4);
    s.push(422.4);
    let span: Vec<f64> = m.point_masses.iter().filter(|pm| !pm.on_pontoon).map(|pm| pm.s).collect();
    assert_eq!(span.len(), 9);
    for (k, v) in span.iter().enumerate() {
        assert!((v - 0.5 * (s[k] + s[k + 1])).abs() < 1e-9, "Ballast {}: {v} vs span {k}", k + 9);
    }
    // Masses unchanged; the nominal values give back the input model's positions.
    assert_eq!(
        m.point_masses.iter().map(|p| p.mass).sum::<f64>(),
        default_model(&[]).model.point_masses.iter().map(|p| p.mass).sum::<f64>()
    );
    let nominal = ModelFile::load(&model_path(), &e.overrides(&l.nominal)).unwrap().model;
    for (a, b) in nominal.point_masses.iter().zip(&default_model(&[]).model.point_masses) {
        assert!((a.s - b.s).abs() < 1e-9, "{}: {} vs {}", a.name, a.s, b.s);
    }
}

#[test]
fn bounds_keep_clearance_and_invalid_layouts_are_rejected() {
    let e = layout_effect();
    let l = e.layout().unwrap();
    // Width along the girder 22 m (drag area 56.76 m² / draft 2.58 m); spacing ≥ 44 m.
    assert!((l.width - 22.0).abs() < 1e-9);
    let b = l.bounds();
    let lo: Vec<f64> = b.iter().map(|x| x.0).collect();
    let hi: Vec<f64> = b.iter().map(|x| x.1).collect();
    eprintln!("bounds {b:?}");
    assert!((hi[3] - (422.4 - 12.0)).abs() < 1e-9 && (lo[0] - 23.0).abs() < 1e-9);
    // Every corner of the box is a valid layout (neighbours at facing bounds stay ≥ 46 m apart).
    for k in 0..3 {
        let mut p = l.nominal.clone();
        p[k] = hi[k];
        p[k + 1] = lo[k + 1];
        l.validate(&p).expect("facing bounds valid");
        assert!(p[k + 1] - p[k] >= 46.0 - 1e-9);
    }
    l.validate(&lo).unwrap();
    l.validate(&hi).unwrap();
    let msg = |p: &[f64]| e.check(p).expect_err("invalid layout").to_string();
    let m = msg(&[67.7, 300.0, 173.0, 398.4]);
    assert!(m.contains("order of the pontoons must be kept") && m.contains("P7"), "{m}");
    let m = msg(&[67.7, 173.0, 200.0, 398.4]);
    assert!(m.contains("P6 and P7 are 27.00 m apart") && m.contains("44.0 m"), "{m}");
    let m = msg(&[67.7, 173.0, 299.4, 415.0]);
    assert!(m.contains("P8") && m.contains("from the abutment") && m.contains("12.0 m"), "{m}");
    let m = msg(&[15.0, 173.0, 299.4, 398.4]);
    assert!(m.contains("P5") && m.contains("mirror image"), "{m}");
    let m = msg(&[67.7, 173.0, 299.4]);
    assert!(m.contains("3 positions given"), "{m}");
    // The evaluator refuses to build an invalid layout.
    let s = setup(&["analysis.n_omega=80"]);
    let obs = periods(&[("Z1", true)]);
    let effects = [e.clone()];
    let grid = floatbridge::calibrate::Grid { overrides: Vec::new(), drag: Default::default() };
    let ev = floatbridge::calibrate::evaluate::Evaluator::new(&s, &effects, &obs, grid).unwrap();
    let err = ev.evaluate(&vec![Some(vec![67.7, 173.0, 200.0, 398.4])], &[true]).expect_err("rejected");
    assert!(err.to_string().contains("pontoon_layout:"), "{err}");
}

#[test]
fn truth_layout_respects_the_mass_balance() {
    let e = layout_effect();
    let l = e.layout().unwrap();
    let nominal = mass_balance(&bridge_with(&e.overrides(&l.nominal)), l).unwrap();
    let moved = mass_balance(&bridge_with(&e.overrides(&TRUTH)), l).unwrap();
    eprintln!("nominal {nominal:?}\ntruth {moved:?}");
    assert!(nominal.end_reaction_t.abs() < 1.0);
    assert!(moved.end_reaction_t.abs() < 40.0, "{moved:?}");
    assert!(moved.excess_t.iter().all(|(_, x)| x.abs() < 40.0), "{moved:?}");
    // A single outer pair moved 8 m would not be: the end reaction changes by ≈ 17 t/m.
    let mut p = l.nominal.clone();
    p[3] += 8.0;
    let one = mass_balance(&bridge_with(&e.overrides(&p)), l).unwrap();
    assert!(one.end_reaction_t.abs() > 100.0, "{one:?}");
    // Draft difference Δm/(ρ A_wp): 40 t ≈ 44 mm.
    let (_, ex) = &moved.excess_t[3];
    let (_, mm) = &moved.draft_mm[3];
    assert!((mm / ex - 1e3 / (1.025 * 8.92e3 / (1.025 * 9.81))).abs() < 1e-6);
}

#[test]
fn interaction_coupling_follows_the_layout() {
    // Heave cross term of the innermost pair (P4, P5) with the scattering interaction, for the
    // nominal layout and with that pair 5 m further out (chord +9.96 m): the radiation force
    // coefficient F = −ω²A + iωB (e^{+iωt}) turns its phase by ≈ −k Δd (an outgoing cylindrical
    // wave e^{i(ωt − kr)}), its modulus by ≈ √(d/d') (spreading).
    let e = layout_effect();
    let l = e.layout().unwrap();
    let mut moved = l.nominal.clone();
    moved[0] += 5.0;
    let cross = |half: &[f64], w: f64| {
        let mut ov = e.overrides(half);
        ov.push("hydrodynamics.interaction=scattering".into());
        let b = bridge_with(&ov);
        let (i, j) = (3, 4);
        let d = (b.pontoons[i].reference - b.pontoons[j].reference).norm();
        let r = PontoonHydro::load(&b).unwrap().radiation(w).unwrap();
        let (hi, hj) = (6 * i + 2, 6 * j + 2);
        (floatbridge::C64::new(-w * w * r.added_mass[(hi, hj)], w * r.damping[(hi, hj)]), d)
    };
    for w in [0.5, 0.6, 0.7, 0.8, 1.0] {
        let ((f0, d0), (f1, d1)) = (cross(&l.nominal, w), cross(&moved, w));
        let k = w * w / 9.81;
        let turn = (f1 / f0).arg();
        let expect = -k * (d1 - d0);
        let wrap = |x: f64| (x + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        eprintln!(
            "ω = {w}: d {d0:.2} → {d1:.2} m, |F| {:.4e} → {:.4e} (ratio {:.3}, √(d/d') {:.3}), phase turn {turn:+.3} rad, −kΔd {expect:+.3}",
            f0.norm(),
            f1.norm(),
            f1.norm() / f0.norm(),
            (d0 / d1).sqrt()
        );
        assert!((f1 - f0).norm() > 0.05 * f0.norm(), "ω = {w}: the coupling does not follow the layout");
        // At 0.6 rad/s the direct path dominates (measured: within 2 %); at other frequencies the
        // waves scattered by the neighbours (P3, P6, which do not move) add paths of other
        // lengths and the near field adds at low kd (measured: within 21–36 %).
        if w == 0.6 {
            assert!(wrap(turn - expect).abs() < 0.1 * expect.abs(), "ω = {w}: turn {turn} vs {expect}");
        } else {
            assert!(turn < 0.0 && wrap(turn - expect).abs() < 0.5 * expect.abs(), "ω = {w}: turn {turn} vs {expect}");
        }
    }
}

fn template() -> Vec<Observation> {
    let mut t =
        periods(&[("Y2", true), ("Z1", true), ("Z2", true), ("Z3", true), ("RX1", true), ("Y3", true), ("RX2", true)]);
    t.extend(stds("532", -90.0, &TABLE6));
    t.extend(stds("530", -90.0, &TABLE6));
    t.extend(stds("532", -90.0, &[("QZG", "End1"), ("QZG", "End2")]));
    t.extend(stds("530", -90.0, &[("QZG", "End1"), ("QZG", "End2")]));
    t
}

const CANDIDATES: [&str; 2] = ["pontoon_layout", "girder_bending_stiffness"];

fn report_layout(r: &floatbridge::calibrate::Report) {
    if let Some(l) = &r.layout {
        eprintln!("{}", l.markdown());
    }
}

#[test]
fn nominal_data_do_not_choose_a_layout() {
    let t0 = std::time::Instant::now();
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &[], 3);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    eprintln!(
        "nominal data: effects {:?}; rejected {:?}; {:.0} s",
        names(&r),
        r.rejected.iter().map(|x| (&x.name, x.best_fit_improvement, &x.reason)).collect::<Vec<_>>(),
        t0.elapsed().as_secs_f64()
    );
    report_layout(&r);
    assert!(!names(&r).iter().any(|n| n == "pontoon_layout"), "{:?}", names(&r));
}

/// Runs the calibration on data of the truth layout with the stated uncertainties × `scale`;
/// returns the report and prints the layout found.
fn identify(scale: f64, seed: u64) -> floatbridge::calibrate::Report {
    let t0 = std::time::Instant::now();
    let e = layout_effect();
    let truth = e.overrides(&TRUTH);
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured_scaled(&s, &template(), &strs(&truth), seed, scale);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    eprintln!(
        "σ × {scale}: effects {:?}; χ² {:.1} -> {:.1} (n = {}); held out rms {:.4} -> {:.4}; {:.0} s",
        names(&r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.error_before.n,
        r.holdout_before.rms_log,
        r.holdout_after.rms_log,
        t0.elapsed().as_secs_f64()
    );
    report_layout(&r);
    r
}

/// Every position within `n_sigma` posterior σ and `metres` of the truth.
fn check_found(r: &floatbridge::calibrate::Report, n_sigma: f64, metres: f64) {
    assert_eq!(names(r), ["pontoon_layout"]);
    let l = r.layout.as_ref().expect("layout section");
    assert_eq!(l.status, "chosen");
    for k in 0..4 {
        let (v, u) = (l.found[k], l.uncertainty[k]);
        eprintln!("{}: {v:.1} ± {u:.1} m (true {}, nominal {})", l.names[k], TRUTH[k], l.nominal[k]);
        assert!(u > 0.0 && (v - TRUTH[k]).abs() < n_sigma * u, "{}: {v} ± {u} vs {}", l.names[k], TRUTH[k]);
        assert!((v - TRUTH[k]).abs() < metres, "{}: {v} vs {}", l.names[k], TRUTH[k]);
    }
    // The mass balance of the layout found stays within the tables' rounding.
    assert!(l.found_balance.end_reaction_t.abs() < 40.0);
    assert!(l.found_balance.excess_t.iter().all(|(_, x)| x.abs() < 40.0));
    assert!(r.holdout_after.rms_log < r.holdout_before.rms_log);
    assert!(!r.residual_remains, "{}", r.verdict);
}

#[test]
fn a_moved_layout_is_identified_at_the_stated_accuracy() {
    // Measured: P5 72.7 ± 1.4, P6 173.7 ± 3.5, P7 304.2 ± 2.7, P8 401.2 ± 2.0 m; the
    // mass-balance prior pulls towards the balanced layouts (truth: end reaction −28 t).
    let r = identify(1.0, 11);
    check_found(&r, 2.0, 5.0);
}

#[test]
fn a_moved_layout_is_identified_with_precise_data() {
    // σ × 0.2. Measured: P5 71.8 ± 0.3, P6 175.6 ± 1.2, P7 307.3 ± 0.9, P8 402.5 ± 1.0 m.
    let r = identify(0.2, 11);
    check_found(&r, 2.0, 2.0);
}

/// The `hydrodynamic_interaction` effect of the default model (its overrides switch the
/// scattering interaction on and clip the grid to the far field's range).
fn interaction_overrides(s: &floatbridge::calibrate::Setup) -> Vec<String> {
    let mut inp = input(s.clone(), Vec::new(), &["hydrodynamic_interaction"], &[]);
    inp.effects = vec!["hydrodynamic_interaction".into()];
    floatbridge::calibrate::candidates(&inp).expect("candidates").remove(0).overrides(&[])
}

fn print_rounds(r: &floatbridge::calibrate::Report) {
    for (i, round) in r.rounds.iter().enumerate() {
        eprintln!(
            "round {}: winner {:?} accepted {}; {:?}",
            i + 1,
            round.winner,
            round.accepted,
            round
                .candidates
                .iter()
                .map(|c| (&c.effect, c.evaluated_delta_chi2, c.fitted_delta_chi2))
                .collect::<Vec<_>>()
        );
    }
}

// With the interaction on, the vertical periods depend strongly on the layout (Z1 at the truth
// layout: 6.21 s without, 5.70 s with interaction; at the nominal layout 6.20 / 6.36 s). A
// truth with both a moved layout and the interaction is not found (measured, σ × 0.5): from an
// input model without interaction the layout fitted alone goes astray (P6 −17 m, 150 t out of
// balance) and the interaction toggled on top of it is worse (Δχ² −1585); from an input model
// with the interaction on the layout fit stops in a local minimum (χ² 710 → 89 for n = 26,
// P8 −2.4 m instead of +5.2 m) and is not accepted. Not asserted here (9 min a run).

#[test]
fn layout_and_interaction_candidates_evaluate_together() {
    // Truth: the nominal layout with the scattering interaction on. The interaction is chosen,
    // then the layout is fitted on top of it — every layout tried with the interaction rebuilt
    // for it — and not accepted.
    let t0 = std::time::Instant::now();
    let s = setup(&["analysis.n_omega=80"]);
    let mut t =
        periods(&[("Y2", true), ("Z1", true), ("Z2", true), ("Z3", true), ("RX1", true), ("Y3", true), ("RX2", true)]);
    t.extend(stds("532", -90.0, &TABLE6[..11]));
    t.extend(stds("532", -90.0, &[("QZG", "End1")]));
    let data = measured_scaled(&s, &t, &strs(&interaction_overrides(&s)), 5, 0.5);
    let r = run(&input(s, data, &["pontoon_layout", "hydrodynamic_interaction"], &["kind=rao"]));
    eprintln!(
        "interaction truth (σ × 0.5): effects {:?}; χ² {:.1} -> {:.1}; rejected {:?}; {:.0} s",
        names(&r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.rejected.iter().map(|x| (&x.name, x.best_fit_improvement, &x.reason)).collect::<Vec<_>>(),
        t0.elapsed().as_secs_f64()
    );
    print_rounds(&r);
    report_layout(&r);
    assert_eq!(names(&r), ["hydrodynamic_interaction"]);
    let second = r.rounds.get(1).expect("a second round");
    let lay = second.candidates.iter().find(|c| c.effect == "pontoon_layout").expect("layout in round 2");
    assert!(
        lay.evaluated_delta_chi2.is_some() || lay.fitted_delta_chi2.is_some(),
        "layout not evaluated with interaction"
    );
    assert!(!r.residual_remains, "{}", r.verdict);
}
