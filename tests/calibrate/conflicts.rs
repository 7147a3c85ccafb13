//! Say when the data disagree (issue 11 §4): the periods come from a model with 1.5 times the
//! heave added mass, the standard deviations from the nominal model. Fitted on both, the
//! per-group estimates must name the conflict (periods want ≈ 1.5, stds ≈ 1), and the
//! cross-validated acceptance must refuse the effect that one group wants and the other refuses.
//! With both groups from the same model there is no conflict.

use crate::support::calibrate::*;
use floatbridge::calibrate::Observation;

const VARIANT: &str = "hydrodynamics.added_mass_scale.2=1.5";

fn template_periods() -> Vec<Observation> {
    periods(&[("Z1", false), ("Z2", false), ("Z3", false)])
}

fn heave_groups(r: &floatbridge::calibrate::Report) -> &floatbridge::calibrate::groups::ParameterGroups {
    r.group_fits.iter().find(|g| g.effect == "pontoon_added_mass.heave").expect("per-group estimates of heave")
}

#[test]
fn periods_and_stds_pulling_apart_are_reported_and_refused() {
    let s = setup(&["analysis.n_omega=80"]);
    let mut data = measured(&s, &template_periods(), &[VARIANT], 3);
    data.extend(measured(&s, &stds("532", -90.0, &TABLE6), &[], 4));
    // Without cross-validation the joint fit takes the effect; the groups disagree.
    let mut i = input(s.clone(), data.clone(), &["pontoon_added_mass.heave"], &["case=none"]);
    i.select.cross_validate = false;
    let r = run(&i);
    let g = heave_groups(&r);
    eprintln!("joint {:?}; estimates {:?}; conflicts {:?}", names(&r), g.estimates, g.conflicts);
    let period = g.estimates.iter().find(|e| e.group == "kind=period").expect("period estimate");
    let std = g.estimates.iter().find(|e| e.group == "kind=std").expect("std estimate");
    assert!((period.value - 1.5).abs() < 3.0 * period.sigma.max(0.02), "periods want {period:?}");
    assert!((std.value - 1.0).abs() < 3.0 * std.sigma.max(0.02), "stds want {std:?}");
    let c = g.conflicts.iter().find(|c| c.partition == "kind").expect("a conflict between the kinds");
    assert!(c.z > 2.0 && (c.group == "kind=period" || c.group == "kind=std"), "{c:?}");
    assert!(r.markdown("t").contains("The data disagree"));
    // With cross-validation the effect is refused: each group predicts the other worse.
    let r_cv = run(&input(s, data, &["pontoon_added_mass.heave"], &["case=none"]));
    eprintln!("cross-validated: {:?}; {:?}", names(&r_cv), r_cv.rejected.first().map(|x| &x.reason));
    assert!(names(&r_cv).is_empty(), "added {:?}", names(&r_cv));
    assert!(r_cv.rejected[0].reason.contains("cross-validation"), "{}", r_cv.rejected[0].reason);
}

#[test]
fn groups_from_one_model_do_not_conflict() {
    let s = setup(&["analysis.n_omega=80"]);
    let mut data = measured(&s, &template_periods(), &[VARIANT], 5);
    data.extend(measured(&s, &stds("532", -90.0, &TABLE6), &[VARIANT], 6));
    let r = run(&input(s, data, &["pontoon_added_mass.heave"], &["case=none"]));
    assert_eq!(names(&r), ["pontoon_added_mass.heave"]);
    let (v, u) = found(&r, "pontoon_added_mass.heave", "scale");
    assert!((v - 1.5).abs() < 3.0 * u.max(0.02), "heave {v} ± {u}");
    let g = heave_groups(&r);
    eprintln!("estimates {:?}", g.estimates);
    assert!(g.conflicts.is_empty(), "{:?}", g.conflicts);
    assert!(g.estimates.len() >= 2);
}
