//! Two effects that mask each other, found by the pair stage of the selection. A stiffer girder
//! (f_EI 1.2) on pontoons with twice the sway added mass leaves the horizontal periods nearly
//! where they were (Y2 −1 %, Y3 −3 %), while either alone moves them by 5–9 %, and the pair
//! changes the horizontal standard deviations by 10–25 % (less sway, more moment per sway:
//! `validation/horizontal_response.md` §3). With the decay periods known to 0.5 %, greedy
//! forward selection adds neither; the pair explains the data. Data from the nominal model add
//! nothing, with the pair stage as without it.

use crate::support::calibrate::*;

// Six candidates: with fewer, EBIC's search term 2 ln C(p, m) falls once m passes p/2 and a
// third effect would pay almost nothing.
const CANDIDATES: [&str; 6] = [
    "girder_bending_stiffness",
    "pontoon_added_mass.sway",
    "drag_scale",
    "end_spring_stiffness",
    "pontoon_added_mass.yaw",
    "structural_damping",
];
const TRUTH: [&str; 2] = ["girder.f_ei=1.2", "hydrodynamics.added_mass_scale.1=2.22"];

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = periods(&[("Y2", true)]);
    t.extend(stds("532", -90.0, &TABLE6));
    t.extend(stds("530", -90.0, &TABLE6));
    t.extend(stds("531", -90.0, &TABLE6));
    t
}

#[test]
fn two_effects_that_mask_each_other_are_found_as_a_pair() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured_period_sigma(&s, &template(), &TRUTH, 29, 0.002);
    let mut inp = input(s, data, &CANDIDATES, &["case=531"]);
    let r = run(&inp);
    eprintln!("with pairs: {}", summary(&r));
    // Two tests calibrate (532, 530): the test partition can compare seas, so no warning.
    assert!(!r.notes.iter().any(|n| n.starts_with("one sea state")), "{:?}", r.notes);
    let mut found_names = names(&r);
    found_names.sort();
    assert_eq!(found_names, ["girder_bending_stiffness", "pontoon_added_mass.sway"]);
    for (effect, param, truth) in
        [("girder_bending_stiffness", "f_ei", 1.2), ("pontoon_added_mass.sway", "scale", 2.22)]
    {
        let (v, u) = found(&r, effect, param);
        eprintln!("{effect}: {v:.4} ± {u:.4} (true {truth})");
        assert!(u > 0.0 && (v - truth).abs() < 2.0 * u, "{effect} {v} ± {u}, true {truth}");
    }
    assert!(r.effects.iter().all(|e| e.added_with.len() == 1), "added as a pair");
    assert_explained(&r, 0.3, 0.8);

    inp.select.pair_fits = 0;
    let g = run(&inp);
    eprintln!("greedy only: {}", summary(&g));
    assert!(g.effects.len() < 2, "greedy selection alone found {:?}", names(&g));
    assert!(
        g.error_after.chi2 > 2.0 * r.error_after.chi2,
        "χ² greedy {} against pairs {}",
        g.error_after.chi2,
        r.error_after.chi2
    );
}

#[test]
fn nominal_data_add_no_pair() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured_period_sigma(&s, &template(), &[], 31, 0.005);
    let r = run(&input(s, data, &CANDIDATES, &["case=531"]));
    eprintln!("nominal data: {}", summary(&r));
    assert!(names(&r).is_empty(), "added {:?}", names(&r));
    assert_eq!(r.error_before.chi2, r.error_after.chi2);
}
