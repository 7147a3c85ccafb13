//! Translational end-support springs (`ends.support_stiffness`): absent or `inf` is today's
//! rigid end, a very stiff spring reproduces it, a finite spring gives the closed-form
//! deflection and reaction of a sprung simply supported beam, and bad values are named errors.

use crate::support::common;

use floatbridge::frequency::response::{Quantity, section_force};
use floatbridge::model::ModelFile;
use floatbridge::structure::Bridge;

#[test]
fn absent_or_infinite_support_stiffness_is_the_fixed_end() {
    let nominal = common::default_bridge(&[]);
    let rigid = common::default_bridge(&["ends.support_stiffness=[inf, inf, inf]"]);
    assert_eq!(nominal.fixed, rigid.fixed);
    assert_eq!(nominal.matrices.elastic.to_dense(), rigid.matrices.elastic.to_dense());
    let last = nominal.nodes.len() - 1;
    for node in [0, last] {
        for k in 0..4 {
            assert!(nominal.fixed.contains(&(6 * node + k)), "DOF {k} of end node {node} must be fixed");
        }
    }
    // A finite vertical spring frees exactly the two ends' vertical DOFs.
    let sprung = common::default_bridge(&["ends.support_stiffness=[inf, inf, 1e6]"]);
    let mut freed: Vec<usize> = nominal.fixed.iter().copied().filter(|d| !sprung.fixed.contains(d)).collect();
    freed.sort();
    assert_eq!(freed, vec![2, 6 * last + 2]);
}

#[test]
fn very_stiff_support_reproduces_the_fixed_end() {
    let fixed = common::default_bridge(&[]);
    let stiff = common::default_bridge(&["ends.support_stiffness=[1e12, 1e12, 1e12]"]);
    for (at, comp) in [("Pos1", 2), ("Pos3", 1)] {
        let a = common::static_solve(&fixed, at, comp, -6396.0);
        let b = common::static_solve(&stiff, at, comp, -6396.0);
        let scale = a.displacement.amax();
        let diff = (&a.displacement - &b.displacement).amax();
        assert!(diff < 1e-6 * scale, "load at {at}: max displacement difference {diff} of {scale}");
        for q in [Quantity::QZG, Quantity::QYG, Quantity::FXG] {
            let fa = section_force(&fixed, q, "End1", 0).evaluate_static(a.displacement.as_slice());
            let fb = section_force(&stiff, q, "End1", 0).evaluate_static(b.displacement.as_slice());
            assert!((fa - fb).abs() < 1e-5 * fa.abs().max(1.0), "{} End1 {fa} vs {fb}", q.name());
        }
    }
}

/// A simply supported beam (pinned ends: no rotational springs) on vertical end springs k under
/// a central load P: each support carries P/2 and sinks P/(2k), so the midspan deflection is
/// P L³/(48 EI) + P/(2k) and the end shear is the spring force k w_end = P/2.
#[test]
fn sprung_simply_supported_beam_matches_closed_form() {
    let (l, ei, p) = (100.0, 4.0e6, 1000.0);
    for k in [1e3, 1e5] {
        let text = common::beam_model(l, 2.5, 0.0, "");
        let path = common::temp_file("sprung.toml", &text);
        let file = ModelFile::load(&path, &[format!("ends.support_stiffness=[inf, inf, {k}]")]).unwrap();
        let b = Bridge::build(&file).unwrap();
        let sol = common::static_solve(&b, "Mid", 2, -p);
        let mid = b.named_node("Mid").unwrap();
        let last = b.nodes.len() - 1;
        let expected = -(p * l.powi(3) / (48.0 * ei) + p / (2.0 * k));
        let w = sol.displacement[6 * mid + 2];
        assert!((w - expected).abs() < 1e-6 * expected.abs(), "k = {k}: midspan {w}, closed form {expected}");
        for node in [0, last] {
            let w_end = sol.displacement[6 * node + 2];
            assert!((w_end + p / (2.0 * k)).abs() < 1e-9 * p / k, "k = {k}: end {node} sinks {w_end}");
        }
        let u = sol.displacement.as_slice();
        for (name, node) in [("End1", 0), ("End2", last)] {
            let q = section_force(&b, Quantity::QZG, name, node).evaluate_static(u);
            assert!((q.abs() - 0.5 * p).abs() < 1e-6 * p, "k = {k}: {name} shear {q}, expected ±{}", 0.5 * p);
        }
    }
}

#[test]
fn bad_support_stiffness_is_a_named_error() {
    let path = common::temp_file("beam.toml", &common::beam_model(100.0, 10.0, 0.0, ""));
    for bad in ["[inf, inf, 0.0]", "[inf, -1.0, inf]", "[nan, inf, inf]", "[inf, inf, 2e12]", "[inf, inf, -inf]"] {
        let err = ModelFile::load(&path, &[format!("ends.support_stiffness={bad}")]).unwrap_err().to_string();
        assert!(err.contains("ends.support_stiffness."), "{bad}: {err}");
        assert!(err.contains("beam.toml"), "{bad}: {err}");
    }
    let err = ModelFile::load(&path, &["ends.support_stiffness=[1e6, 1e6]".to_string()]).unwrap_err().to_string();
    assert!(err.contains("beam.toml"), "{err}");
    assert!(ModelFile::load(&path, &["ends.support_stiffness=[1e12, 1.0, inf]".to_string()]).is_ok());
}

/// The mass balance is taken on level rigid supports whatever the model's end springs.
#[test]
fn mass_balance_ignores_the_support_springs() {
    let nominal = floatbridge::structure::layout::support_loads(&common::default_bridge(&[])).unwrap();
    let sprung = floatbridge::structure::layout::support_loads(&common::default_bridge(&[
        "ends.support_stiffness=[1e5, 1e5, 5e3]",
    ]))
    .unwrap();
    assert_eq!(nominal.len(), sprung.len());
    for (a, b) in nominal.iter().zip(&sprung) {
        assert!(
            (a.carried - b.carried).abs() < 1e-6 * a.carried.abs().max(1.0),
            "{}: {} vs {}",
            a.name,
            a.carried,
            b.carried
        );
    }
}
