//! Guards against over-fitting: data from the nominal model itself add no effect, and data
//! carrying an effect outside the candidate list (pontoons with heavier roll and pitch inertia) are
//! not "explained": the report says the residual remains.

use crate::support::calibrate::*;

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = periods(&[
        ("Y2", true),
        ("Z1", false),
        ("Z2", false),
        ("Z3", false),
        ("RX1", false),
        ("Y3", false),
        ("RX2", false),
    ]);
    t.extend(stds("532", -90.0, &TABLE6));
    t
}

const CANDIDATES: [&str; 4] = ["wave_direction_offset", "drag_scale", "girder_bending_stiffness", "structural_damping"];

#[test]
fn data_from_the_nominal_model_add_no_effect() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &[], 1);
    let r = run(&input(s, data, &CANDIDATES, &["kind=period"]));
    eprintln!(
        "nominal data: χ² {:.1} for n = {}; best rejected {:?}",
        r.error_before.chi2,
        r.error_before.n,
        r.rejected.first().map(|x| (&x.name, x.best_fit_improvement))
    );
    assert!(names(&r).is_empty(), "added {:?}", names(&r));
    assert!(!r.residual_remains, "{}", r.verdict);
    assert_eq!(r.rejected.len(), CANDIDATES.len());
    // Nothing changed, so before and after agree exactly.
    assert_eq!(r.error_before.chi2, r.error_after.chi2);
}

#[test]
fn an_effect_outside_the_library_leaves_the_residual() {
    let s = setup(&["analysis.n_omega=80"]);
    // Pontoon roll inertia 1.84 times the default (2.00e5 → 3.675e5 t·m²) and pitch 2.9 times
    // Table 2's (4.42e4 → 1.3e5, so that the body still satisfies the rigid-body triangle
    // inequalities, roll ≤ pitch + yaw): not a candidate. Calibrated on the periods and test 532
    // together, test 530 held out.
    let mut t = template();
    t.extend(stds("530", -90.0, &TABLE6));
    let data = measured(&s, &t, &["pontoon_type.inertia=[3.675e5, 1.3e5, 2.4e5]"], 5);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    eprintln!(
        "heavier pontoon roll inertia: effects {:?}, χ² {:.1} -> {:.1} (n = {}), p = {:.2e}, Birge {:.2}",
        names(&r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.error_after.n,
        r.chi2_p_value,
        r.birge_factor
    );
    assert!(r.residual_remains, "{}", r.verdict);
    assert!(r.verdict.contains("residual remains"));
    assert!(r.chi2_p_value < 0.01);
    // Whatever was fitted carries the inflated uncertainty of an unexplained residual.
    if !r.effects.is_empty() {
        assert!(r.birge_factor > 1.0);
    }
}
