//! The interaction system of an array of identical bodies at one frequency (Kagemoto & Yue 1986):
//! unknown outgoing coefficients b_j of every body, in a common angular basis,
//!
//!   b_j = B_j (a_j^I + Σ_{l≠j} T_jl b_l) + r_j,
//!
//! with B_j the diffraction transfer matrix turned to the global angle, T_jl the translation
//! (Graf's addition theorem) of body l's outgoing waves into regular waves about body j, a_j^I the
//! incident plane wave about body j and r_j body j's own radiated wave. Time factor e^{−iωt},
//! SI units (see [`super`]).
//!
//! Rather than solving for b per right-hand side, the operator V = W S⁻¹ (W: forces on every body
//! from the waves coming in from the others; S = I − B T) is formed once per frequency by one LU
//! of Sᵀ and 6P right-hand sides, so radiation (6P columns) and any number of wave directions are
//! each a small matrix product.

use super::bessel::hankel1_orders;
use super::farfield::FarFieldFrame;
use crate::C64;
use crate::error::{Error, Result};
use crate::numeric::dense::{lu_solve, matmul};
use nalgebra::{DMatrix, DVector};

/// A body of the array: water-plane centre (x, y) \[m\] and heading ψ \[rad\] of its x axis, global.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArrayBody {
    /// Global x of the water-plane centre \[m\].
    pub x: f64,
    /// Global y of the water-plane centre \[m\].
    pub y: f64,
    /// Heading ψ of the body's x axis from the global x axis \[rad\].
    pub heading: f64,
}

/// The solved interaction at one frequency.
#[derive(Debug, Clone)]
pub struct ArraySolution {
    /// Angular frequency ω \[rad/s\] of this solution.
    pub omega: f64,
    /// Deep-water wave number ω²/g [rad/m].
    pub k: f64,
    g: f64,
    frame: FarFieldFrame,
    bodies: Vec<ArrayBody>,
    /// e^{−i n ψ_j} per body (index n + order): local → global angular basis.
    rot: Vec<Vec<C64>>,
    /// Interaction radiation force as (ΔA, ΔB), see [`Self::radiation`].
    radiation: (DMatrix<f64>, DMatrix<f64>),
    /// G = V·diag(B_j) (6P × P·N): interaction forces per incident coefficient.
    g_op: DMatrix<C64>,
}

/// T_ij[(m, n)] = H⁽¹⁾_{n−m}(k L) e^{i(n−m)α}, α = arg(c_i − c_j): regular coefficient a_m about
/// body i of body j's outgoing wave b_n (valid inside the circle |x − c_i| < L).
pub fn translation(k: f64, to: &ArrayBody, from: &ArrayBody, order: usize) -> DMatrix<C64> {
    let (dx, dy) = (to.x - from.x, to.y - from.y);
    let (l, alpha) = (dx.hypot(dy), dy.atan2(dx));
    let h = hankel1_orders(2 * order, k * l);
    let n = 2 * order + 1;
    DMatrix::from_fn(n, n, |m, nn| {
        let q = nn as i64 - m as i64;
        h[(q + 2 * order as i64) as usize] * C64::from_polar(1.0, q as f64 * alpha)
    })
}

impl ArraySolution {
    /// Forms and factorises the system of `bodies` at the frame's frequency (g [m/s²]).
    pub fn new(frame: FarFieldFrame, g: f64, bodies: &[ArrayBody]) -> Result<ArraySolution> {
        let (omega, order) = (frame.omega, frame.order);
        let k = omega * omega / g;
        let (p, n) = (bodies.len(), frame.n_terms());
        let min_gap = bodies
            .iter()
            .enumerate()
            .flat_map(|(i, a)| bodies[i + 1..].iter().map(move |b| (a.x - b.x).hypot(a.y - b.y)));
        if min_gap.fold(f64::INFINITY, f64::min) <= 0.0 {
            return Err(Error::Numerical("interaction: two bodies at the same position".into()));
        }
        let rot: Vec<Vec<C64>> = bodies
            .iter()
            .map(|b| (0..n).map(|i| C64::from_polar(1.0, -((i as f64) - order as f64) * b.heading)).collect())
            .collect();
        // B_j in the global basis: D_j B D_j*.
        let bg: Vec<DMatrix<C64>> =
            rot.iter().map(|d| DMatrix::from_fn(n, n, |r, c| d[r] * frame.dtm[(r, c)] * d[c].conj())).collect();
        let mut s = DMatrix::<C64>::identity(p * n, p * n);
        let mut w = DMatrix::<C64>::zeros(6 * p, p * n);
        for i in 0..p {
            // F D_i*: force on body i per global-basis incoming coefficient.
            let fi = DMatrix::from_fn(6, n, |d, m| frame.force[(d, m)] * rot[i][m].conj());
            for j in (0..p).filter(|&j| j != i) {
                let t = translation(k, &bodies[i], &bodies[j], order);
                s.view_mut((i * n, j * n), (n, n)).copy_from(&(-matmul(&bg[i], &t)));
                w.view_mut((6 * i, j * n), (6, n)).copy_from(&matmul(&fi, &t));
            }
        }
        // V = W S⁻¹  ⇔  Sᵀ Vᵀ = Wᵀ.
        let vt = lu_solve(&s.transpose(), &w.transpose())
            .ok_or_else(|| Error::Numerical(format!("singular interaction system at ω = {omega}")))?;
        let v = vt.transpose();
        let mut g_op = DMatrix::<C64>::zeros(6 * p, p * n);
        for (j, b) in bg.iter().enumerate() {
            g_op.view_mut((0, j * n), (6 * p, n)).copy_from(&matmul(&v.columns(j * n, n).into_owned(), b));
        }
        let radiation = radiation_from(&v, &frame, &rot, omega);
        Ok(ArraySolution { omega, k, g, frame, bodies: bodies.to_vec(), rot, radiation, g_op })
    }

    fn p(&self) -> usize {
        self.bodies.len()
    }

    fn n(&self) -> usize {
        self.frame.n_terms()
    }

    /// The interaction part of the radiation force (6P × 6P, local modes of each body: force on
    /// body i in mode d' per unit displacement of body l in mode d) as (ΔA [kg...], ΔB [N·s/m...]):
    /// F = ω² ΔA + iω ΔB. On the diagonal blocks it is the change from the isolated body.
    pub fn radiation(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        self.radiation.clone()
    }

    /// Incident plane wave of direction θ \[rad\] ("towards", unit amplitude, phase at the global
    /// origin) as regular coefficients about every body (global basis, P·N).
    pub fn incident(&self, theta: f64) -> DVector<C64> {
        let (p, n, order) = (self.p(), self.n(), self.frame.order as i64);
        let amp = C64::new(0.0, -self.g / self.omega);
        DVector::from_fn(p * n, |r, _| {
            let (j, m) = (r / n, r % n);
            let b = &self.bodies[j];
            let mm = m as i64 - order;
            let phase =
                self.k * (b.x * theta.cos() + b.y * theta.sin()) + mm as f64 * (std::f64::consts::FRAC_PI_2 - theta);
            amp * C64::from_polar(1.0, phase)
        })
    }

    /// Excitation of every body (6P, local modes, N and N·m per metre of amplitude, phase at the
    /// global origin) for direction θ: (isolated part, interaction part).
    pub fn excitation(&self, theta: f64) -> (DVector<C64>, DVector<C64>) {
        let (p, n) = (self.p(), self.n());
        let a = self.incident(theta);
        let interaction = &self.g_op * &a;
        let mut isolated = DVector::zeros(6 * p);
        for i in 0..p {
            for d in 0..6 {
                isolated[6 * i + d] =
                    (0..n).map(|m| self.frame.force[(d, m)] * self.rot[i][m].conj() * a[i * n + m]).sum();
            }
        }
        (isolated, interaction)
    }

    /// The interaction part of the excitation for many directions at once (6P × n_dir).
    pub fn excitation_interaction(&self, thetas: &[f64]) -> DMatrix<C64> {
        let (p, n) = (self.p(), self.n());
        let mut a = DMatrix::zeros(p * n, thetas.len());
        for (c, &t) in thetas.iter().enumerate() {
            a.set_column(c, &self.incident(t));
        }
        matmul(&self.g_op, &a)
    }

    /// The isolated body's data on the far-field mesh (for comparisons on the same mesh).
    pub fn frame(&self) -> &FarFieldFrame {
        &self.frame
    }
}

/// V · (radiated waves of every body and mode): the interaction radiation force, F = ω²ΔA + iωΔB.
fn radiation_from(
    v: &DMatrix<C64>,
    frame: &FarFieldFrame,
    rot: &[Vec<C64>],
    omega: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let (p, n) = (rot.len(), frame.n_terms());
    let mut rhs = DMatrix::<C64>::zeros(p * n, 6 * p);
    for (l, d_l) in rot.iter().enumerate() {
        for d in 0..6 {
            for m in 0..n {
                rhs[(l * n + m, 6 * l + d)] = d_l[m] * frame.radiated[(d, m)];
            }
        }
    }
    let f = matmul(v, &rhs);
    let w2 = omega * omega;
    (f.map(|z| z.re / w2), f.map(|z| z.im / omega))
}
