//! Dense complex products and solves through faer (blocked SIMD kernels): nalgebra's generic
//! complex product and LU are several times slower at the 48–500 sizes of the inter-pontoon
//! interaction, which runs once per frequency and drag iteration.

use crate::C64;
use nalgebra::DMatrix;

fn view(m: &DMatrix<C64>) -> faer::MatRef<'_, C64> {
    faer::MatRef::from_column_major_slice(m.as_slice(), m.nrows(), m.ncols())
}

/// a·b.
pub fn matmul(a: &DMatrix<C64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    let mut c = DMatrix::<C64>::zeros(a.nrows(), b.ncols());
    let (r, k) = (c.nrows(), c.ncols());
    let cm = faer::MatMut::from_column_major_slice_mut(c.as_mut_slice(), r, k);
    faer::linalg::matmul::matmul(cm, faer::Accum::Replace, view(a), view(b), C64::new(1.0, 0.0), faer::Par::Seq);
    c
}

/// a⁻¹b by a partially pivoted LU; `None` if the result is not finite (singular a).
pub fn lu_solve(a: &DMatrix<C64>, b: &DMatrix<C64>) -> Option<DMatrix<C64>> {
    use faer::linalg::solvers::Solve;
    let x = view(a).partial_piv_lu().solve(view(b));
    let out = DMatrix::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)]);
    out.iter().all(|z| z.re.is_finite() && z.im.is_finite()).then_some(out)
}
