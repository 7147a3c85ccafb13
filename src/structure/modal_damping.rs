//! Constant modal damping ratio, the alternative to Rayleigh damping (`damping.structural_ratio`).
//!
//! C_ζ = M Φ diag(2ζω_n) Φᵀ M over the first N structural modes (φ_n mass-normalised, Φᵀ M Φ =
//! I), so that φ_nᵀ C_ζ φ_n = 2ζω_n: each of those modes has exactly the damping ratio ζ, the
//! modes stay uncoupled by it (φ_mᵀ C_ζ φ_n = 0), and the modes above N get no structural
//! damping. The structural modes are those of the structure without hydrodynamics: K = elastic +
//! hydrostatic and dead-load restoring, M = structural mass (free DOFs, dense generalised
//! symmetric eigenproblem by Cholesky of M). The wet modes (with added mass) have a lower
//! structural ratio, roughly ζ times the structure's share of the modal mass (`modes` reports
//! it as `structural_damping_ratio`: 0.010–0.019 for ζ = 0.02 on the default bridge).
//!
//! C_ζ is dense but of rank N, so it is kept as U diag(d) Uᵀ with U = M Φ (n_dof × N, zero at
//! the constrained DOFs) and d = 2ζω_n; the frequency-domain solver adds it exactly with the
//! Woodbury identity on top of the block-tridiagonal LU (N extra right-hand sides per frequency).
//! Section forces from element end forces contain no C_ζ term (it has no element form).

use crate::error::{Error, Result};
use crate::numeric::blocktri::BlockTridiag;
use nalgebra::{DMatrix, DVector};

/// The low-rank modal damping C_ζ = U diag(d) Uᵀ.
#[derive(Debug, Clone)]
pub struct ModalDamping {
    /// The damping ratio ζ.
    pub ratio: f64,
    /// Natural frequencies ω_n of the damped structural modes [rad/s].
    pub omegas: Vec<f64>,
    /// U = M Φ (n_dof × N), zero rows at the constrained DOFs.
    pub u: DMatrix<f64>,
    /// d_n = 2ζω_n [1/s].
    pub d: Vec<f64>,
}

impl ModalDamping {
    /// The structural modes of (K, M) on the free DOFs, the first `n_modes` with ω_n > 0 damped
    /// with ratio `ratio`; None if ζ = 0.
    pub fn build(
        k: &BlockTridiag<f64>,
        m: &BlockTridiag<f64>,
        fixed: &[usize],
        ratio: f64,
        n_modes: usize,
    ) -> Result<Option<ModalDamping>> {
        if ratio == 0.0 {
            return Ok(None);
        }
        let n = m.n_dof();
        let free: Vec<usize> = (0..n).filter(|d| !fixed.contains(d)).collect();
        let (kd, md) = (k.to_dense(), m.to_dense());
        let pick = |a: &DMatrix<f64>| {
            let p = DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
            (&p + p.transpose()) * 0.5
        };
        let (kf, mf) = (pick(&kd), pick(&md));
        let l = nalgebra::Cholesky::new(mf)
            .ok_or_else(|| {
                Error::Numerical(
                    "damping.structural_ratio: the structural mass matrix is not positive definite (a DOF without mass?)"
                        .into(),
                )
            })?
            .l();
        let x = l.solve_lower_triangular(&kf).ok_or_else(|| Error::Numerical("singular mass factor".into()))?;
        let a =
            l.solve_lower_triangular(&x.transpose()).ok_or_else(|| Error::Numerical("singular mass factor".into()))?;
        let eig = nalgebra::SymmetricEigen::new((&a + a.transpose()) * 0.5);
        let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let order: Vec<usize> = order.into_iter().filter(|&i| eig.eigenvalues[i] > 0.0).take(n_modes).collect();
        let lt = l.transpose();
        let mut u = DMatrix::zeros(n, order.len());
        let (mut omegas, mut d) = (Vec::new(), Vec::new());
        for (c, &i) in order.iter().enumerate() {
            let y = eig.eigenvectors.column(i).into_owned();
            let phi_free =
                lt.solve_upper_triangular(&y).ok_or_else(|| Error::Numerical("singular mass factor".into()))?;
            let mut phi = DVector::zeros(n);
            for (r, &dof) in free.iter().enumerate() {
                phi[dof] = phi_free[r];
            }
            let mphi = m.mul_vec(&phi);
            for &dof in &free {
                u[(dof, c)] = mphi[dof];
            }
            let w = eig.eigenvalues[i].sqrt();
            omegas.push(w);
            d.push(2.0 * ratio * w);
        }
        Ok(Some(ModalDamping { ratio, omegas, u, d }))
    }

    /// Number of damped modes N.
    pub fn n_modes(&self) -> usize {
        self.d.len()
    }

    /// C_ζ as a dense n_dof × n_dof matrix.
    pub fn dense(&self) -> DMatrix<f64> {
        let mut ud = self.u.clone();
        for (c, &dc) in self.d.iter().enumerate() {
            ud.column_mut(c).scale_mut(dc);
        }
        ud * self.u.transpose()
    }
}
