//! From body axes at the water-plane centre to the bridge: rotation by the body heading, shift
//! of the reference point to a structural node, relative wave heading and the incident-wave
//! phase at the body position. Conventions are those of the [module doc](super).
//!
//! All functions accept 6N-mode quantities (N bodies, body b in rows/columns 6b..6b+6); the
//! per-body heading or offset is given as a slice of length N.

use nalgebra::{DMatrix, DVector, Matrix6, Vector3};

use super::database::HydroDatabase;
use super::interp::wrap_angle;
use crate::C64;
use crate::error::{Error, Result};
use crate::frames::{body_rotation, rigid_offset};
use crate::waves::{Depth, wave_number};

/// Checks that an `n`-mode quantity has 6 modes for each of `per_body` bodies.
fn check_bodies(n: usize, per_body: usize, what: &str) -> Result<()> {
    if n != 6 * per_body {
        return Err(Error::Numerical(format!("{what}: {n} modes but {per_body} bodies given (need 6 modes per body)")));
    }
    Ok(())
}

/// M' = T M Uᵀ with block-diagonal T = blockdiag(t_b), U = blockdiag(u_b).
fn sandwich(m: &DMatrix<f64>, t: &[Matrix6<f64>], u: &[Matrix6<f64>]) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(m.nrows(), m.ncols());
    for (a, ta) in t.iter().enumerate() {
        for (b, ub) in u.iter().enumerate() {
            let block: Matrix6<f64> = m.fixed_view::<6, 6>(6 * a, 6 * b).into_owned();
            out.fixed_view_mut::<6, 6>(6 * a, 6 * b).copy_from(&(ta * block * ub.transpose()));
        }
    }
    out
}

/// y = blockdiag(t_b) x for a complex 6N-vector.
fn apply(x: &DVector<C64>, t: &[Matrix6<f64>]) -> DVector<C64> {
    let mut out = DVector::zeros(x.len());
    for (b, tb) in t.iter().enumerate() {
        let tb = tb.map(|v| C64::new(v, 0.0));
        let xb = x.fixed_rows::<6>(6 * b).into_owned();
        out.fixed_rows_mut::<6>(6 * b).copy_from(&(tb * xb));
    }
    out
}

/// Body axes → global axes for a matrix (A, B, C): T M Tᵀ with T = blockdiag(T(ψ_b)).
pub fn rotate_matrix(m: &DMatrix<f64>, psi: &[f64]) -> Result<DMatrix<f64>> {
    check_bodies(m.nrows(), psi.len(), "rotate_matrix")?;
    let t: Vec<Matrix6<f64>> = psi.iter().map(|&p| body_rotation(p)).collect();
    Ok(sandwich(m, &t, &t))
}

/// Body axes → global axes for a force vector (X): T x.
pub fn rotate_vector(x: &DVector<C64>, psi: &[f64]) -> Result<DVector<C64>> {
    check_bodies(x.len(), psi.len(), "rotate_vector")?;
    let t: Vec<Matrix6<f64>> = psi.iter().map(|&p| body_rotation(p)).collect();
    Ok(apply(x, &t))
}

/// Matrix about points P_b → matrix about nodes N_b: T_rᵀ M T_r, offsets r_b = P_b − N_b in the
/// axes of `m`. Symmetric matrices stay symmetric.
pub fn shift_matrix(m: &DMatrix<f64>, r: &[Vector3<f64>]) -> Result<DMatrix<f64>> {
    check_bodies(m.nrows(), r.len(), "shift_matrix")?;
    let tt: Vec<Matrix6<f64>> = r.iter().map(|r| rigid_offset(r).transpose()).collect();
    Ok(sandwich(m, &tt, &tt))
}

/// Forces at points P_b → forces and moments at nodes N_b: T_rᵀ F (moment M_N = M_P + r × F).
pub fn shift_vector(x: &DVector<C64>, r: &[Vector3<f64>]) -> Result<DVector<C64>> {
    check_bodies(x.len(), r.len(), "shift_vector")?;
    let tt: Vec<Matrix6<f64>> = r.iter().map(|r| rigid_offset(r).transpose()).collect();
    Ok(apply(x, &tt))
}

/// Wave heading relative to a body, β = θ − ψ, wrapped into [0, 2π) \[rad\].
pub fn relative_heading(theta: f64, psi: f64) -> f64 {
    wrap_angle(theta - psi)
}

/// Phase factor exp(−i k (x cos θ + y sin θ)) of the incident wave at (x, y) relative to the
/// global origin, k from the dispersion relation at `depth`.
pub fn wave_phase(omega: f64, theta: f64, x: f64, y: f64, depth: Depth, g: f64) -> Result<C64> {
    let k = wave_number(omega, depth, g)?;
    Ok(C64::from_polar(1.0, -k * (x * theta.cos() + y * theta.sin())))
}

/// Position and heading of a body (or of the frame of a multi-body database) in global axes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BodyPose {
    /// Global x of the body-axes origin \[m\].
    pub x: f64,
    /// Global y of the body-axes origin \[m\].
    pub y: f64,
    /// Heading ψ of the body x axis, counter-clockwise from global +X \[rad\].
    pub heading: f64,
}

/// Excitation per metre of wave amplitude of the body at `pose` in a wave travelling towards
/// `theta` \[rad\], in global axes at the body's reference point, with the phase relative to the
/// wave crest at the global origin: T(ψ) X(ω, θ − ψ) · exp(−i k (x cos θ + y sin θ)). For a
/// multi-body database every body's block is rotated by the same ψ (the database frame).
pub fn global_excitation(
    db: &HydroDatabase,
    omega: f64,
    theta: f64,
    pose: &BodyPose,
    depth: Depth,
    g: f64,
) -> Result<DVector<C64>> {
    let local = db.excitation(omega, relative_heading(theta, pose.heading))?;
    let psi = vec![pose.heading; db.n_modes() / 6];
    let phase = wave_phase(omega, theta, pose.x, pose.y, depth, g)?;
    Ok(rotate_vector(&local, &psi)? * phase)
}
