//! Identification of stiffer force gauges (3× the girder's bending and torsional stiffness over
//! their 12 m) from the paper's static tests: calibrated on the vertical load tests, predicting
//! the horizontal ones; the global bending stiffness f_EI and the end springs compete.

use crate::support::calibrate::*;

fn static_tests() -> Vec<floatbridge::calibrate::Observation> {
    let mut list = Vec::new();
    for at in ["Pos1", "Pos3", "Pos5"] {
        for p in ["Pos1", "Pos2", "Pos3", "Pos4", "Pos5"] {
            list.push((format!("{at}:FZ=-6396"), "ZG", p));
            list.push((format!("{at}:FY=-6101"), "YG", p));
        }
    }
    let refs: Vec<(&str, &str, &str)> = list.iter().map(|(c, r, p)| (c.as_str(), *r, *p)).collect();
    statics(&refs)
}

#[test]
fn stiffer_gauges_are_told_apart_from_global_bending_stiffness() {
    let s = setup(&[]);
    let variant = ["gauges.0.stiffness_factor=3", "gauges.1.stiffness_factor=3", "gauges.2.stiffness_factor=3"];
    let data = measured(&s, &static_tests(), &variant, 11);
    let r = run(&input(
        s,
        data,
        &["gauge_stiffness", "girder_bending_stiffness", "end_spring_stiffness", "torsional_stiffness"],
        &["case~FY"],
    ));
    let (v, u) = found(&r, "gauge_stiffness", "stiffness_factor");
    eprintln!(
        "gauge factor {v:.3} ± {u:.3} (true 3); effects {:?}; calibration χ² {:.1} -> {:.1}; held out rms {:.4} -> {:.4}",
        names(&r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.holdout_before.rms_log,
        r.holdout_after.rms_log
    );
    assert_eq!(names(&r), ["gauge_stiffness"]);
    assert!(u > 0.0 && (v - 3.0).abs() < 2.0 * u, "factor {v} ± {u}, true 3");
    assert!(u < 1.0);
    assert_explained(&r, 0.2, 0.5);
}
