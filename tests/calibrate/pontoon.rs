//! One pontoon 10 % heavier (P3: 1230 → 1353 t) breaks the bridge's symmetry, so in beam sea the
//! antisymmetric modes respond and Pos1 and Pos5 differ — the signature of a direction offset,
//! which competes. At the stated accuracy the effect is too small to be identified (and must not
//! be claimed); with ten times more precise data the right pontoon and its mass are found.

use crate::support::calibrate::*;

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t =
        periods(&[("Y2", true), ("Z1", true), ("Z2", true), ("Z3", true), ("RX1", true), ("Y3", true), ("RX2", true)]);
    t.extend(stds("532", -90.0, &TABLE6));
    t.extend(stds("530", -90.0, &TABLE6));
    t
}

const CANDIDATES: [&str; 2] = ["pontoon_mass", "wave_direction_offset"];

#[test]
fn at_the_stated_accuracy_a_heavier_pontoon_is_not_claimed() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &["pontoons.2.mass=1353"], 17);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    eprintln!("stated accuracy: effects {:?}; χ² {:.1} for n = {}", names(&r), r.error_before.chi2, r.error_before.n);
    assert!(names(&r).is_empty(), "{:?}", names(&r));
    assert!(!r.residual_remains);
}

#[test]
fn with_precise_data_the_heavier_pontoon_is_found() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured_scaled(&s, &template(), &["pontoons.2.mass=1353"], 17, 0.1);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    let (v, u) = found(&r, "pontoon_mass.P3", "mass_t");
    eprintln!(
        "precise data: P3 mass {v:.1} ± {u:.1} t (true 1353); effects {:?}; χ² {:.1} -> {:.1}; held out rms {:.4} -> {:.4}",
        names(&r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.holdout_before.rms_log,
        r.holdout_after.rms_log
    );
    assert_eq!(names(&r), ["pontoon_mass.P3"]);
    assert!(u > 0.0 && (v - 1353.0).abs() < 2.0 * u, "{v} ± {u}");
    assert!(r.holdout_after.rms_log < r.holdout_before.rms_log);
    assert!(!r.residual_remains, "{}", r.verdict);
}
