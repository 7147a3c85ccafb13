//! Identification of extra structural damping (10 × the Rayleigh coefficients) from tests run
//! slightly off beam sea (declared −89°), where the first horizontal mode Y2 — with little
//! radiation damping — is excited; calibrated on test 532, predicting test 530.

use crate::support::calibrate::*;

#[test]
fn extra_structural_damping_is_identified_and_recovered() {
    let s = setup(&["analysis.n_omega=80"]);
    let mut template = stds("532", -89.0, &TABLE6);
    template.extend(stds("530", -89.0, &TABLE6));
    let data = measured(&s, &template, &["damping.mass_coefficient=0.031", "damping.stiffness_coefficient=0.024"], 13);
    let r = run(&input(s, data, &["structural_damping", "drag_scale", "wave_direction_offset"], &["case=530"]));
    let (v, u) = found(&r, "structural_damping", "factor");
    eprintln!(
        "damping factor {v:.2} ± {u:.2} (true 10); effects {:?}; χ² {:.1} -> {:.1}; held out rms {:.3} -> {:.3}",
        names(&r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.holdout_before.rms_log,
        r.holdout_after.rms_log
    );
    assert_eq!(names(&r), ["structural_damping"]);
    assert!(u > 0.0 && (v - 10.0).abs() < 2.0 * u, "factor {v} ± {u}, true 10");
    assert!(u < 5.0);
    assert_explained(&r, 0.5, 1.0);
}
