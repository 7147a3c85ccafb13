//! Identification of how the current acts on the pontoons' excitation
//! (`current_excitation_frequency`, a switch): data made with the still-water excitation taken at
//! the earth-fixed ω instead of the default intrinsic frequency σ are told apart from a drag or
//! direction change; data from the default model add nothing. Calibrated on test 533 (0.92 m/s
//! following current), predicting test 534 (the same current, a higher sea).

use crate::support::calibrate::*;

const CANDIDATES: [&str; 4] =
    ["current_excitation_frequency", "current_wave_interaction", "drag_scale", "wave_direction_offset"];

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = stds("533", -89.0, &TABLE6);
    t.extend(stds("534", -89.0, &TABLE6));
    t
}

#[test]
fn excitation_at_the_earth_fixed_frequency_is_identified() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &["analysis.current_excitation_at_intrinsic=false"], 23);
    let r = run(&input(s, data, &CANDIDATES, &["case=534"]));
    eprintln!("excitation at ω: {}", summary(&r));
    assert_eq!(names(&r), ["current_excitation_frequency"]);
    let e = &r.effects[0];
    assert_eq!(e.parameters["enabled"].as_bool(), Some(false), "{:?}", e.parameters);
    // The data carry noise at their stated accuracy, so the held-out test is predicted down to
    // that noise (rms ≈ 0.06), not to zero.
    assert_explained(&r, 0.3, 0.7);
}

#[test]
fn nominal_data_add_no_current_effect() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &[], 29);
    let r = run(&input(s, data, &CANDIDATES, &["case=534"]));
    eprintln!("nominal data: {}", summary(&r));
    assert!(names(&r).is_empty(), "added {:?}", names(&r));
    assert_eq!(r.error_before.chi2, r.error_after.chi2);
}
