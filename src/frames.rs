//! Frames and rigid-body kinematics shared by the structure and the hydrodynamics: rotations
//! about the vertical and the small-rotation rigid offset. Below both stages, so neither imports
//! the other for geometry.

use nalgebra::{Matrix3, Matrix6, Vector3};

/// Rotation by `psi` \[rad\] counter-clockwise about +z: v_global = R v_local.
pub fn rotation_z(psi: f64) -> Matrix3<f64> {
    let (s, c) = psi.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// T(ψ) = blockdiag(R, R): body-axes 6-vector (translations, rotations) to global axes.
pub fn body_rotation(psi: f64) -> Matrix6<f64> {
    block_rotation(&rotation_z(psi))
}

/// Block-diagonal 6×6 rotation diag(R, R) of a 6-vector (translations, rotations).
pub fn block_rotation(r: &Matrix3<f64>) -> Matrix6<f64> {
    let mut t = Matrix6::zeros();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    t.fixed_view_mut::<3, 3>(3, 3).copy_from(r);
    t
}

/// `T_r = [[I, −[r]×], [0, I]]`: motion of a point P rigidly attached to node N, x_P = T_r x_N,
/// with r = P − N (small rotations θ: u_P = u_N + θ × r).
pub fn rigid_offset(r: &Vector3<f64>) -> Matrix6<f64> {
    let mut t = Matrix6::identity();
    t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-r.cross_matrix()));
    t
}
