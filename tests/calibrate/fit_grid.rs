//! No false effects from the fit grid (issue 11 §3). Data made by the nominal model on its own
//! reporting grid (300 frequencies, drag tolerance 1e-4), with multiplicative noise of one size
//! and a stated uncertainty of another, are calibrated on the default fit grid (120
//! frequencies, drag tolerance 2e-2): no effect may be accepted, for several seeds, noise
//! levels and uncertainties, including small noise with a generous uncertainty (where a fit-grid
//! bias of a few per cent would otherwise dominate χ²). A real effect (an undeclared direction
//! offset) must still be found and confirmed on the reporting model.

use crate::support::calibrate::{found, names, setup};
use floatbridge::calibrate::convert::synthesize;
use floatbridge::calibrate::evaluate::{Evaluator, Grid};
use floatbridge::calibrate::residual::log_error;
use floatbridge::calibrate::{self, Filter, Input, Observation, Setup};
use floatbridge::statistics::sea_response::DragOptions;

const CANDIDATES: [&str; 3] = ["pontoon_added_mass", "drag_scale", "wave_direction_offset"];

/// The 29 observables of the paper's Table 6 (test 532), as in `validation/measured`.
fn table6() -> Vec<Observation> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/validation/measured/table6_test532_std.csv");
    floatbridge::calibrate::measured::read(std::path::Path::new(path)).expect("table 6 reads")
}

/// Table-6 stds from the nominal model (`variant` applied) on the default grid, noise of
/// relative size `noise`, stated relative uncertainty `stated`.
fn data(s: &Setup, variant: &[&str], seed: u64, noise: f64, stated: f64) -> Vec<Observation> {
    let v: Vec<String> = variant.iter().map(|x| x.to_string()).collect();
    let mut d = synthesize(s, &table6(), &v, seed, &|_: &Observation, x: f64| noise * x).expect("synthetic data");
    for o in &mut d {
        o.uncertainty = stated * o.value;
    }
    d
}

/// Default fit grid (120 frequencies, drag tolerance 2e-2) and reporting grid; nothing held out.
fn default_input(s: Setup, obs: Vec<Observation>) -> Input {
    let mut i = Input::new(s, obs, Some(120));
    i.effects = CANDIDATES.iter().map(|x| x.to_string()).collect();
    i.holdout = vec![Filter::parse("case=none").expect("filter")];
    i
}

fn assert_nothing_added(seed: u64, noise: f64, stated: f64) {
    let s = setup(&[]);
    let obs = data(&s, &[], seed, noise, stated);
    let r = calibrate::calibrate(&default_input(s, obs)).expect("calibration runs");
    report_and_check(seed, noise, stated, r);
}

fn report_and_check(seed: u64, noise: f64, stated: f64, r: floatbridge::calibrate::Report) {
    eprintln!(
        "seed {seed}, noise {noise}, stated {stated}: χ² {:.2} (n = {}), effects {:?}, best rejected {:?}",
        r.error_before.chi2,
        r.error_before.n,
        names(&r),
        r.rejected.first().map(|x| (&x.name, x.best_fit_improvement, &x.reason))
    );
    assert!(names(&r).is_empty(), "added {:?}", names(&r));
    assert_eq!(r.error_before.chi2, r.error_after.chi2);
}

/// The case (3 % noise, 7 % stated).
#[test]
fn nominal_data_add_no_effect_noise_3_stated_7() {
    assert_nothing_added(1, 0.03, 0.07);
}

#[test]
fn nominal_data_add_no_effect_other_seed() {
    assert_nothing_added(2, 0.03, 0.07);
}

#[test]
fn nominal_data_add_no_effect_small_noise_generous_uncertainty() {
    assert_nothing_added(3, 0.005, 0.10);
}

#[test]
fn nominal_data_add_no_effect_noise_equal_to_uncertainty() {
    assert_nothing_added(4, 0.05, 0.05);
}

/// The offset makes the fit grid's nominal values those of the reporting grid, while an effect
/// still moves them.
#[test]
fn fit_grid_offset_reproduces_the_reporting_grid_at_the_nominal_model() {
    let s = setup(&[]);
    let obs = data(&s, &[], 9, 0.0, 0.05);
    let effects = calibrate::effects::choose(
        &calibrate::effects::library(&s.load(&[]).expect("model"), None),
        &["drag_scale".to_string()],
    )
    .expect("effect");
    let fine =
        Evaluator::new(&s, &effects, &obs, Grid { overrides: vec![], drag: DragOptions::default() }).expect("fine");
    let coarse_grid =
        Grid { overrides: vec!["analysis.n_omega=120".into()], drag: DragOptions { tol: 2e-2, ..Default::default() } };
    let mut coarse = Evaluator::new(&s, &effects, &obs, coarse_grid).expect("coarse");
    let all = vec![true; fine.groups.len()];
    let off = vec![None];
    let f = fine.evaluate(&off, &all).expect("fine values");
    let c = coarse.evaluate(&off, &all).expect("coarse values");
    // Differences in the residuals' own scale (log of value + instrument floor).
    let diff = |a: &[f64], b: &[f64]| {
        obs.iter()
            .zip(a.iter().zip(b))
            .map(|(o, (x, y))| (log_error(o, *x) - log_error(o, *y)).abs())
            .fold(0.0, f64::max)
    };
    eprintln!("largest nominal fine/coarse log difference {:.2e}", diff(&f, &c));
    coarse.set_reference(&f, &c);
    let c2 = coarse.evaluate(&off, &all).expect("corrected values");
    assert!(diff(&f, &c2) < 1e-9, "corrected nominal differs by {}", diff(&f, &c2));
    // With the drag doubled, the corrected coarse model follows the fine one to a small fraction of
    // the effect itself.
    let on = vec![Some(vec![2.0])];
    let (f2, c3) = (fine.evaluate(&on, &all).expect("fine"), coarse.evaluate(&on, &all).expect("coarse"));
    let (effect, left) = (diff(&f2, &f), diff(&f2, &c3));
    eprintln!("drag ×2: effect {effect:.3}, corrected coarse − fine {left:.2e}");
    assert!(effect > 0.05, "drag ×2 changes the stds by {effect}");
    assert!(left < 0.1 * effect, "left {left} of effect {effect}");
}

/// A real effect on the same grids: found on the fit grid and confirmed on the reporting model.
#[test]
fn a_true_direction_offset_is_found_and_confirmed() {
    let s = setup(&[]);
    let obs = data(&s, &["analysis.direction_offset=0.6"], 5, 0.03, 0.07);
    let r = calibrate::calibrate(&default_input(s, obs)).expect("calibration runs");
    eprintln!("effects {:?}, χ² {:.1} -> {:.1}", names(&r), r.error_before.chi2, r.error_after.chi2);
    assert_eq!(names(&r), ["wave_direction_offset"]);
    let (v, u) = found(&r, "wave_direction_offset", "offset_deg");
    assert!((v - 0.6).abs() < 2.0 * u.max(0.05), "offset {v} ± {u}, true 0.6");
    let d = r.effects[0].delta_ebic_reporting.expect("confirmed on the reporting model");
    assert!(d < 0.0, "reporting-model ΔEBIC {d}");
    assert!(r.error_after.chi2 < r.error_before.chi2);
}
