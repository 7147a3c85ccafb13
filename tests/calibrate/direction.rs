//! Identification of an undeclared wave-direction offset: data from a model whose waves come
//! from −89.4° while the tests declare −90° (beam sea, where the antisymmetric modes are not
//! excited in the nominal model), calibrated on test 532 and predicting test 530.

use crate::support::calibrate::*;

#[test]
fn direction_offset_is_identified_recovered_and_predicts_another_test() {
    let s = setup(&["analysis.n_omega=80"]);
    let mut template = stds("532", -90.0, &TABLE6);
    template.extend(stds("530", -90.0, &TABLE6));
    let data = measured(&s, &template, &["analysis.direction_offset=0.6"], 7);
    let r = run(&input(s, data, &["wave_direction_offset", "drag_scale", "structural_damping"], &["case=530"]));
    assert_eq!(
        names(&r),
        ["wave_direction_offset"],
        "rejected: {:?}",
        r.rejected.iter().map(|x| (&x.name, x.best_fit_improvement)).collect::<Vec<_>>()
    );
    // Only test 532 calibrates: the report warns that no group can test another sea (530,
    // held out, is that test here).
    let one_sea = "one sea state: every calibration standard deviation comes from test 532";
    assert!(r.notes.iter().any(|n| n.starts_with(one_sea)), "{:?}", r.notes);
    assert!(r.markdown("t").contains(one_sea));
    let (v, u) = found(&r, "wave_direction_offset", "offset_deg");
    eprintln!(
        "offset {v:.3} ± {u:.3} (true 0.6); calibration rms {:.3} -> {:.3}, χ² {:.1} -> {:.1}; held out rms {:.3} -> {:.3}",
        r.error_before.rms_log,
        r.error_after.rms_log,
        r.error_before.chi2,
        r.error_after.chi2,
        r.holdout_before.rms_log,
        r.holdout_after.rms_log
    );
    assert!(u > 0.0 && u < 0.3, "uncertainty {u}");
    assert!((v - 0.6).abs() < 2.0 * u, "offset {v} ± {u}, true 0.6");
    // Error reduced to the noise level: χ² ≈ n after (the rms log error includes the noise of
    // the rotations, whose 0.08° accuracy is ~25 % of their std).
    assert!(
        r.error_after.rms_log < r.error_before.rms_log && r.error_after.chi2 < 0.25 * r.error_before.chi2,
        "{:?} -> {:?}",
        r.error_before,
        r.error_after
    );
    assert_explained(&r, 0.25, 1.0);
    // The symmetric pair Pos1/Pos5 carries the sign of the offset: the wrong sign must not fit.
    assert!(v > 0.0);
}
