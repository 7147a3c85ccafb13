//! The committed measured data (validation/measured/) parse and hold the paper's tables:
//! Table 8's std/Hs multiplied back by the measured Hs, uncertainties at least the stated 5 %.

use floatbridge::calibrate::measured::{self, Kind};
use floatbridge::frequency::response::Quantity;
use std::path::Path;

fn read(name: &str) -> Vec<floatbridge::calibrate::Observation> {
    measured::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/measured").join(name))
        .expect("committed file parses")
}

#[test]
fn paper_tables_are_converted_faithfully() {
    let p = read("table5_periods.csv");
    assert_eq!(p.len(), 7);
    let y2 = p.iter().find(|o| o.label == "Y2").unwrap();
    assert_eq!((y2.value, y2.case.as_str()), (9.96, ""));
    assert!((y2.uncertainty / y2.value - 0.01).abs() < 1e-9);
    assert!(
        p.iter().filter(|o| o.label != "Y2").all(|o| o.case == "532" && (o.uncertainty / o.value - 0.03).abs() < 1e-9)
    );
    let labels: Vec<&str> = p.iter().map(|o| o.label.as_str()).collect();
    assert_eq!(labels, ["Y2", "Z1", "Z2", "Z3", "RX1", "Y3", "RX2"]);

    let t6 = read("table6_test532_std.csv");
    assert_eq!(t6.len(), 29);
    assert!(t6.iter().all(|o| o.kind == Kind::Std && o.case == "532" && o.direction_deg == Some(-90.0)));
    let qz3 = t6.iter().find(|o| o.response == Some(Quantity::QZG) && o.position == "Pos3").unwrap();
    assert_eq!(qz3.value, 171.0);
    // Shear: at least the 65 kN instrument floor; everything at least the 5 % overall accuracy.
    assert!(qz3.uncertainty >= 65.0);
    assert!(
        t6.iter().chain(&read("table8_tests530_533_std.csv")).all(|o| o.uncertainty >= 0.05 * o.value * (1.0 - 1e-3))
    );

    let t8 = read("table8_tests530_533_std.csv");
    assert_eq!(t8.len(), 30);
    let y530 = t8.iter().find(|o| o.case == "530" && o.response == Some(Quantity::YG) && o.position == "Pos1").unwrap();
    assert!((y530.value - 3.48e-2 * 1.04).abs() < 1e-6, "{}", y530.value);
    let m533 = t8.iter().find(|o| o.case == "533" && o.response == Some(Quantity::MXG)).unwrap();
    assert!((m533.value - 3.37e3 * 0.96).abs() < 1.0);
    assert_eq!(m533.unit, "kNm");

    let refs = read("paper_model_simo_riflex.csv");
    assert_eq!(refs.len(), 7 + 29 + 30);
}
