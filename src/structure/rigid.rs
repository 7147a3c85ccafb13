//! Rigid links: bodies and offset masses attached to a girder node.
//!
//! A body's 6 DOFs at its reference point P, in its own axes B, follow the node's DOFs (in the
//! node's girder frame N) by small-rotation rigid kinematics u_P = u_N + θ × r with r = P − N.
//! With x_body = G q_node, every body matrix enters the node as Gᵀ X G and every body force as
//! Gᵀ f (the constraint transformation; no stiff springs).

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::frames::{block_rotation, rigid_offset};

/// G mapping node DOFs (node frame `node_frame`, columns = axes in global) to body DOFs at the
/// point `r_global` = P − N (global axes) in body axes `body_frame`.
pub fn link(node_frame: &Matrix3<f64>, body_frame: &Matrix3<f64>, r_global: &Vector3<f64>) -> Matrix6<f64> {
    block_rotation(&body_frame.transpose()) * rigid_offset(r_global) * block_rotation(node_frame)
}

/// Congruence Gᵀ X G of a body matrix onto the node.
pub fn to_node(g: &Matrix6<f64>, x: &Matrix6<f64>) -> Matrix6<f64> {
    g.transpose() * x * g
}

/// Load stiffness of a dead vertical force `fz` \[kN\] (weight < 0, buoyancy > 0) applied at
/// offset `r` from the node (global axes): the moment change under small rotations θ is
/// (θ × r) × F = −K θ with K = (r·F) I − r Fᵀ. Returns the 6×6 node matrix in global axes
/// (only the rotation block is non-zero). For weight this is the familiar −m g z_G term, for
/// buoyancy ρ g ∇ z_B, both relative to the node.
pub fn dead_load_stiffness(fz: f64, r: &Vector3<f64>) -> Matrix6<f64> {
    let f = Vector3::new(0.0, 0.0, fz);
    let k3 = Matrix3::identity() * r.dot(&f) - r * f.transpose();
    let mut k = Matrix6::zeros();
    k.fixed_view_mut::<3, 3>(3, 3).copy_from(&k3);
    k
}

/// Rigid-body mass matrix about its centre of gravity: diag(m, m, m, I1, I2, I3) [t, t·m²].
pub fn body_mass(m: f64, inertia: [f64; 3]) -> Matrix6<f64> {
    Matrix6::from_diagonal(&nalgebra::Vector6::new(m, m, m, inertia[0], inertia[1], inertia[2]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::rotation_z;

    #[test]
    fn point_mass_offset_gives_parallel_axis_inertia() {
        let m = 10.0;
        let r = Vector3::new(0.0, 0.0, 9.2);
        let g = link(&Matrix3::identity(), &Matrix3::identity(), &r);
        let mn = to_node(&g, &body_mass(m, [0.0; 3]));
        assert!((mn[(3, 3)] - m * 9.2 * 9.2).abs() < 1e-9);
        assert!((mn[(4, 4)] - m * 9.2 * 9.2).abs() < 1e-9);
        assert!(mn[(5, 5)].abs() < 1e-12);
        // Sway–roll coupling m z: a roll θx moves the mass by −z θx in y.
        assert!((mn[(1, 3)] + m * 9.2).abs() < 1e-9);
        assert!((mn - mn.transpose()).norm() < 1e-12);
    }

    #[test]
    fn link_composes_rotation_and_offset() {
        let nf = rotation_z(0.3);
        let bf = rotation_z(-0.2);
        let r = Vector3::new(1.0, 2.0, -3.0);
        let g = link(&nf, &bf, &r);
        // A pure node translation along node-x moves the body by the same global vector.
        let mut q = nalgebra::Vector6::zeros();
        q[0] = 1.0;
        let xb = g * q;
        let global = bf * Vector3::new(xb[0], xb[1], xb[2]);
        assert!((global - nf.column(0)).norm() < 1e-14);
    }

    #[test]
    fn free_floating_body_restoring_is_independent_of_reference_height() {
        // Weight and buoyancy equal: the classic ρg∇(z_B − z_G) results about any node height.
        let (w, zb, zg) = (1000.0, -1.29, 0.72);
        let k_at = |zn: f64| {
            dead_load_stiffness(-w, &Vector3::new(0.0, 0.0, zg - zn))
                + dead_load_stiffness(w, &Vector3::new(0.0, 0.0, zb - zn))
        };
        let a = k_at(8.8);
        let b = k_at(0.0);
        assert!((a - b).norm() < 1e-9);
        assert!((a[(3, 3)] - w * (zb - zg)).abs() < 1e-9);
    }
}
