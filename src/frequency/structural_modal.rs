//! The constant-ratio modal damping C_ζ = U diag(d) Uᵀ (see
//! [`crate::structure::modal_damping`]) added exactly to a block-LU solve by the Woodbury
//! identity: with S the block-tridiagonal system and X₀ = S⁻¹B,
//! (S + iω U D Uᵀ)⁻¹ B = X₀ − W T⁻¹ Uᵀ X₀, W = S⁻¹U, T = (iωD)⁻¹ + Uᵀ W (N × N, N modes).
//! Plain loops in a fixed order (the result is the same on every CPU, see
//! [`crate::numeric::simd`]).

use crate::C64;
use crate::error::{Error, Result};
use crate::numeric::blocktri::{BlockLu, PlanarRhs};
use crate::structure::modal_damping::ModalDamping;
use nalgebra::DMatrix;

/// Replaces the solutions X₀ = S⁻¹B in `x` (planar, n_dof × k) by (S + iω C_ζ)⁻¹ B, given the
/// factors `lu` of S. Rows of U at constrained DOFs are zero, so those stay zero.
pub fn correct(lu: &BlockLu<C64>, md: &ModalDamping, omega: f64, x: &mut PlanarRhs) -> Result<()> {
    let (n, nm, k) = (lu.n_dof(), md.n_modes(), x.k);
    if nm == 0 || omega == 0.0 {
        return Ok(());
    }
    let mut w = PlanarRhs::zeros(n, nm);
    for d in 0..n {
        for j in 0..nm {
            w.set(d, j, C64::new(md.u[(d, j)], 0.0));
        }
    }
    lu.solve_planar(&mut w, None);
    // T = (iωD)⁻¹ + Uᵀ W and R = Uᵀ X₀.
    let mut t = DMatrix::<C64>::zeros(nm, nm);
    let mut r = DMatrix::<C64>::zeros(nm, k);
    for d in 0..n {
        for a in 0..nm {
            let u = md.u[(d, a)];
            if u == 0.0 {
                continue;
            }
            for b in 0..nm {
                t[(a, b)] += w.get(d, b) * u;
            }
            for j in 0..k {
                r[(a, j)] += x.get(d, j) * u;
            }
        }
    }
    for a in 0..nm {
        t[(a, a)] += C64::new(0.0, -1.0 / (omega * md.d[a]));
    }
    let y = t.lu().solve(&r).ok_or_else(|| Error::Numerical("singular modal-damping correction".into()))?;
    for d in 0..n {
        for j in 0..k {
            let mut v = x.get(d, j);
            for a in 0..nm {
                v -= w.get(d, a) * y[(a, j)];
            }
            x.set(d, j, v);
        }
    }
    Ok(())
}
