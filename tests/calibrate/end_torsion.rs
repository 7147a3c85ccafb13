//! Identification of a torsionally compliant end support (`end_torsion_stiffness`): a spring of
//! 1e4 kN·m/deg at both ends (compliance 0.1 deg/(MN·m)) instead of the paper's fixed torsion.
//! It lengthens the antisymmetric torsion mode RX2 more than RX1 and lowers the end torsional
//! moment MXG End, which a softer girder torsion (`torsional_stiffness`) or a heavier roll added
//! mass do differently. Calibrated on the decay-test periods and test 532, predicting test 530;
//! data from the nominal model add nothing.

use crate::support::calibrate::*;

const CANDIDATES: [&str; 3] = ["end_torsion_stiffness", "torsional_stiffness", "pontoon_added_mass.roll"];

fn template() -> Vec<floatbridge::calibrate::Observation> {
    let mut t = periods(&[("RX1", true), ("Y3", true), ("RX2", true)]);
    let mut list = TABLE6.to_vec();
    list.extend([("RXG", "Pos3"), ("MXG", "End1"), ("MXG", "End2")]);
    t.extend(stds("532", -89.0, &list));
    t.extend(stds("530", -89.0, &list));
    t
}

#[test]
fn a_compliant_end_torsion_support_is_identified() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &["ends.spring_x=1e4"], 17);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    let (v, u) = found(&r, "end_torsion_stiffness", "compliance");
    eprintln!("end torsion compliance {v:.4} ± {u:.4} (true 0.1); {}", summary(&r));
    assert_eq!(names(&r), ["end_torsion_stiffness"]);
    assert!(u > 0.0 && (v - 0.1).abs() < 2.0 * u, "compliance {v} ± {u}, true 0.1");
    assert!(u < 0.05, "σ {u}");
    assert_explained(&r, 0.5, 1.0);
}

#[test]
fn nominal_data_add_no_end_torsion_compliance() {
    let s = setup(&["analysis.n_omega=80"]);
    let data = measured(&s, &template(), &[], 19);
    let r = run(&input(s, data, &CANDIDATES, &["case=530"]));
    eprintln!("nominal data: {}", summary(&r));
    assert!(names(&r).is_empty(), "added {:?}", names(&r));
    assert_eq!(r.error_before.chi2, r.error_after.chi2);
}
