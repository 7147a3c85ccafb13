//! The drag effects of the library: `drag_strips` (drag with moment arms over the hull instead
//! of the paper's point element) and `bottom_drag_scale` (the heave drag coefficient, i.e. the
//! flat bottom's edge separation). A synthetic truth with each is identified from tests 532
//! (calibration) and 530 (held out), and data from the nominal model add neither.

use crate::support::calibrate::*;

const DRAG: [&str; 3] = ["drag_strips", "bottom_drag_scale", "drag_scale"];

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = stds("532", -89.0, &TABLE6);
    t.extend(stds("532", -89.0, &[("RXG", "Pos3"), ("QZG", "End1"), ("QZG", "End2")]));
    t.extend(stds("530", -89.0, &TABLE6));
    t
}

#[test]
fn drag_with_moment_arms_is_identified() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured_scaled(&s, &template(), &["pontoon_type.drag.distribution=\"strips\""], 5, 0.3);
    let r = run(&input(s, data, &DRAG, &["case=530"]));
    eprintln!("strips truth: {}", summary(&r));
    assert!(names(&r).iter().any(|n| n == "drag_strips"), "{}", summary(&r));
    assert!(r.holdout_after.rms_log < r.holdout_before.rms_log, "{}", summary(&r));
    assert!(r.error_after.chi2 < 0.5 * r.error_before.chi2, "{}", summary(&r));
}

#[test]
fn bottom_drag_scale_is_identified() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured_scaled(&s, &template(), &["analysis.bottom_drag_scale=2.5"], 9, 0.3);
    let r = run(&input(s, data, &DRAG, &["case=530"]));
    eprintln!("C_z × 2.5 truth: {}", summary(&r));
    let (v, u) = found(&r, "bottom_drag_scale", "bottom_drag_scale");
    eprintln!("bottom drag scale {v:.3} ± {u:.3} (true 2.5)");
    assert!(u > 0.0 && (v - 2.5).abs() < 3.0 * u.max(0.05), "{v} ± {u}");
    assert!(r.holdout_after.rms_log < r.holdout_before.rms_log, "{}", summary(&r));
}

#[test]
fn nominal_data_add_no_drag_effect() {
    for seed in [21, 22] {
        let s = setup(&["analysis.n_omega=80"]);
        let data = measured(&s, &template(), &[], seed);
        let r = run(&input(s, data, &DRAG, &["case=530"]));
        eprintln!("nominal truth, seed {seed}: {}", summary(&r));
        assert!(names(&r).is_empty(), "{}", summary(&r));
    }
}
