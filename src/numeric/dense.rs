//! Dense complex products and solves of the inter-pontoon interaction (48–500 unknowns per
//! frequency): products by [`crate::numeric::cgemm`] (SIMD, fixed summation order, so the results
//! are bit-identical on every CPU), solves by nalgebra's partially pivoted LU (generic code, the
//! same order everywhere).

use crate::C64;
use nalgebra::DMatrix;

/// a·b.
pub fn matmul(a: &DMatrix<C64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    let mut c = DMatrix::<C64>::zeros(a.nrows(), b.ncols());
    crate::numeric::cgemm::matmul(&mut c, a, b);
    c
}

/// a⁻¹b by a partially pivoted LU; `None` if a is singular or the result is not finite.
pub fn lu_solve(a: &DMatrix<C64>, b: &DMatrix<C64>) -> Option<DMatrix<C64>> {
    let out = a.clone().lu().solve(b)?;
    out.iter().all(|z| z.re.is_finite() && z.im.is_finite()).then_some(out)
}
