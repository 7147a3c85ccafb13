//! Torsional end springs (`ends.spring_x`): absent or `inf` is the paper's fixed torsion, a very
//! stiff spring reproduces it, a finite spring gives the closed-form twist and end torque of a
//! shaft on torsional springs, and bad values are named errors.

use crate::support::common;

use floatbridge::frequency::response::{Quantity, section_force};
use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;

#[test]
fn absent_or_infinite_torsion_spring_is_the_fixed_end() {
    let nominal = common::default_bridge(&[]);
    let fixed = common::default_bridge(&["ends.spring_x=inf"]);
    assert_eq!(nominal.fixed, fixed.fixed);
    assert_eq!(nominal.matrices.elastic.to_dense(), fixed.matrices.elastic.to_dense());
    let sprung = common::default_bridge(&["ends.spring_x=1e4"]);
    let last = nominal.nodes.len() - 1;
    let mut freed: Vec<usize> = nominal.fixed.iter().copied().filter(|d| !sprung.fixed.contains(d)).collect();
    freed.sort();
    assert_eq!(freed, vec![3, 6 * last + 3]);
    // The spring adds 1e4 kN·m/deg = 1e4 · 180/π kN·m/rad on the freed DOF and nothing else.
    let k = 1e4 * 180.0 / std::f64::consts::PI;
    let added = sprung.matrices.elastic.to_dense() - nominal.matrices.elastic.to_dense();
    for node in [0, last] {
        let d = 6 * node + 3;
        assert!((added[(d, d)] - k).abs() < 1e-9 * k, "end node {node}: added {}", added[(d, d)]);
    }
    assert!((added.abs().sum() - 2.0 * k).abs() < 1e-9 * k);
}

#[test]
fn very_stiff_torsion_spring_reproduces_the_fixed_end() {
    let fixed = common::default_bridge(&[]);
    let stiff = common::default_bridge(&["ends.spring_x=1e12"]);
    let a = common::static_solve(&fixed, "Pos1", 3, 5.0e3);
    let b = common::static_solve(&stiff, "Pos1", 3, 5.0e3);
    let scale = a.displacement.amax();
    assert!((&a.displacement - &b.displacement).amax() < 1e-6 * scale);
    let ta = section_force(&fixed, Quantity::MXG, "End1", 0).evaluate_static(a.displacement.as_slice());
    let tb = section_force(&stiff, Quantity::MXG, "End1", 0).evaluate_static(b.displacement.as_slice());
    assert!(ta.abs() > 1.0 && (ta - tb).abs() < 1e-5 * ta.abs(), "MXG End1 {ta} vs {tb}");
}

/// A straight shaft of length L (torsional stiffness GJ) on torsional springs k at both ends,
/// twisted by a torque T at midspan: each half carries T/2, so each end turns T/(2k), the
/// middle turns T/(2k) + T L/(4 GJ), and each end torque is T/2.
#[test]
fn shaft_on_torsion_springs_matches_closed_form() {
    let (l, gj, t) = (100.0, 5.0e5, 1000.0);
    for k_deg in [1e2, 1e4] {
        let k = k_deg * 180.0 / std::f64::consts::PI;
        let path = common::temp_file("twist.toml", &common::beam_model(l, 2.5, 0.0, ""));
        let file = ModelFile::load(&path, &[format!("ends.spring_x={k_deg}")]).unwrap();
        let b = Bridge::build(&file).unwrap();
        let sol = common::static_solve(&b, "Mid", 3, t);
        let (mid, last) = (b.named_node("Mid").unwrap(), b.nodes.len() - 1);
        let expected = t / (2.0 * k) + t * l / (4.0 * gj);
        let rx = sol.displacement[6 * mid + 3];
        assert!((rx - expected).abs() < 1e-6 * expected, "k = {k_deg}: midspan {rx}, closed form {expected}");
        let u = sol.displacement.as_slice();
        for (name, node) in [("End1", 0), ("End2", last)] {
            assert!((sol.displacement[6 * node + 3] - t / (2.0 * k)).abs() < 1e-6 * t / k, "k = {k_deg}: {name}");
            let m = section_force(&b, Quantity::MXG, name, node).evaluate_static(u);
            assert!((m.abs() - 0.5 * t).abs() < 1e-6 * t, "k = {k_deg}: {name} torque {m}, expected ±{}", 0.5 * t);
        }
    }
}

#[test]
fn bad_torsion_spring_is_a_named_error() {
    let path = common::temp_file("beam.toml", &common::beam_model(100.0, 10.0, 0.0, ""));
    for bad in ["0.0", "-1.0", "nan", "2e12", "-inf"] {
        let err = ModelFile::load(&path, &[format!("ends.spring_x={bad}")]).unwrap_err().to_string();
        assert!(err.contains("ends.spring_x"), "{bad}: {err}");
        assert!(err.contains("beam.toml"), "{bad}: {err}");
    }
    assert!(ModelFile::load(&path, &["ends.spring_x=1e12".to_string()]).is_ok());
}
