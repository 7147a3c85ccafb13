//! Static analysis: Maxwell–Betti reciprocity, equilibrium of reactions, section forces at a cut,
//! and the default layout's mass balance.

use crate::support::common;

use floatbridge::frequency::response::{Quantity, section_force};
use floatbridge::structure::Bridge;
use floatbridge::structure::layout;
use nalgebra::{DVector, Vector3};

#[test]
fn maxwell_betti_reciprocity() {
    let b = common::default_bridge(&[]);
    // Vertical load at Pos2 and torsional moment at Pos4: coupled through the curvature.
    let u_a = common::static_solve(&b, "Pos2", 2, 1000.0);
    let u_b = common::static_solve(&b, "Pos4", 3, 1000.0);
    let n2 = b.named_node("Pos2").unwrap();
    let n4 = b.named_node("Pos4").unwrap();
    let ab = u_a.displacement[6 * n4 + 3];
    let ba = u_b.displacement[6 * n2 + 2];
    assert!(ab.abs() > 1e-9, "the pair must be coupled for the test to mean anything");
    assert!((ab - ba).abs() < 1e-9 * ab.abs().max(ba.abs()) + 1e-15, "{ab} vs {ba}");
    let u_c = common::static_solve(&b, "Pos1", 1, 1000.0);
    let u_d = common::static_solve(&b, "Pos4", 1, 1000.0);
    let n1 = b.named_node("Pos1").unwrap();
    assert!(
        (u_c.displacement[6 * n4 + 1] - u_d.displacement[6 * n1 + 1]).abs() < 1e-9 * u_c.displacement[6 * n4 + 1].abs()
    );
}

/// Global force resultant of node-frame force vectors.
fn resultant(b: &Bridge, f: &DVector<f64>) -> Vector3<f64> {
    (0..b.nodes.len()).map(|i| b.nodes[i].frame * Vector3::new(f[6 * i], f[6 * i + 1], f[6 * i + 2])).sum()
}

#[test]
fn reactions_and_hydrostatic_forces_balance_the_load() {
    let b = common::default_bridge(&[]);
    for (at, comp) in [("Pos1", 2), ("Pos3", 1), ("Pos5", 1)] {
        let sol = common::static_solve(&b, at, comp, -6000.0);
        // Support reactions appear only where the model is constrained or sprung.
        for (d, r) in sol.reaction.iter().enumerate() {
            if !b.fixed.contains(&d) && ![4, 5].contains(&(d % 6)) {
                assert!(r.abs() < 1e-6, "unbalanced force {r} at free DOF {d}");
            }
        }
        // Global force balance: load + end reactions = hydrostatic spring forces (buoyancy change).
        let hydrostatic = resultant(&b, &b.matrices.restoring.mul_vec(&sol.displacement));
        let net = resultant(&b, &sol.load) + resultant(&b, &sol.reaction) - hydrostatic;
        assert!(net.norm() < 1e-6 * 6000.0, "net force {net} for a load at {at}");
        if comp == 2 {
            // A vertical load is carried mostly by the pontoons' buoyancy, not by the ends.
            assert!(hydrostatic.z < -0.5 * 6000.0, "buoyancy change {}", hydrostatic.z);
        }
    }
}

#[test]
fn section_force_at_a_cut_balances_the_part_beyond() {
    let b = common::default_bridge(&[]);
    let sol = common::static_solve(&b, "Pos3", 2, -6396.0);
    let u = sol.displacement.as_slice();
    let hydro = b.matrices.restoring.mul_vec(&sol.displacement);
    // Free body: the girder from End1 up to a cut just inside the element after node j.
    for j in [10usize, 40, 70] {
        // Shear QZ (vertical, global Z = Z_G) at node j, taken on the face between j and j+1
        // as the mean of the two faces: use the cut force of the right face of node j.
        let q = section_force(&b, Quantity::QZG, "cut", j).evaluate_static(u);
        // Vertical forces on nodes 0..=j: support reaction at End1, loads, minus hydrostatic
        // spring forces; half of node j's own forces belong to each face.
        let mut sum = 0.0;
        for i in 0..=j {
            let w = if i == j { 0.5 } else { 1.0 };
            sum += w * (sol.load[6 * i + 2] + sol.reaction[6 * i + 2] - hydro[6 * i + 2]);
        }
        // Equilibrium of the free body: the force of the right part on the left part balances.
        assert!((q + sum).abs() < 1e-6 * 6396.0, "cut at node {j}: QZ {q}, external {sum}");
    }
}

#[test]
fn default_layout_carries_the_mass_balance_loads() {
    let b = common::default_bridge(&[]);
    let loads = layout::support_loads(&b).unwrap();
    for l in &loads {
        assert!(
            (l.carried - l.target).abs() < 10.0,
            "{} carries {:.1} t, mass balance needs {:.1} t",
            l.name,
            l.carried,
            l.target
        );
    }
    // Total mass balance: dry mass equals displacement within the paper's rounding (≈ 10 t).
    assert!((b.dry_mass - b.displacement).abs() < 15.0, "dry {} vs displaced {}", b.dry_mass, b.displacement);
}
