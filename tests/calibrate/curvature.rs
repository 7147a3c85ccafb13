//! The `curvature_side` switch (which face of the arc meets the waves, an assumption of the
//! default model): a synthetic truth with the mirrored arc is identified from test 532
//! (calibration) and predicts test 530 (held out) better, and data from the nominal model do not
//! take it.

use crate::support::calibrate::*;

const CANDIDATES: [&str; 3] = ["curvature_side", "wave_direction_offset", "drag_scale"];

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = stds("532", -90.0, &TABLE6);
    t.extend(stds("530", -90.0, &TABLE6));
    t
}

#[test]
fn the_mirrored_arc_is_identified() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &["girder.curvature_centre=\"positive_y\""], 31);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    eprintln!("mirrored truth: {}", summary(&r));
    assert!(names(&r).iter().any(|n| n == "curvature_side"), "{}", summary(&r));
    assert!(r.holdout_after.rms_log < 0.5 * r.holdout_before.rms_log, "{}", summary(&r));
}

#[test]
fn nominal_data_keep_the_declared_side() {
    for seed in [32, 33] {
        let s = setup(&["analysis.n_omega=80"]);
        let data = measured(&s, &template(), &[], seed);
        let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
        eprintln!("nominal truth, seed {seed}: {}", summary(&r));
        assert!(names(&r).is_empty(), "{}", summary(&r));
    }
}
