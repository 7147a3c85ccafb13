//! Block-tridiagonal matrices with 6×6 blocks: the natural storage of a chain of beam nodes with
//! 6 DOFs each (bodies and point masses enter the diagonal blocks through rigid links), and a
//! block LU factorisation that solves many right-hand sides per factorisation.
//!
//! Block LU without inter-block pivoting is safe for the frequency-domain matrices used here:
//! with damping the matrix −ω²M + iωC + K has a positive-definite imaginary part, which every
//! Schur complement inherits, so no pivot block becomes singular; each 6×6 pivot block is
//! inverted with partial pivoting.

use crate::C64;
use crate::error::{Error, Result};
use nalgebra::{ComplexField, DMatrix, DVector, Matrix6};

/// Square block-tridiagonal matrix of `n` nodes × 6 DOFs.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockTridiag<T: ComplexField + Copy> {
    /// Diagonal blocks (i, i).
    pub diag: Vec<Matrix6<T>>,
    /// Sub-diagonal blocks (i + 1, i).
    pub lower: Vec<Matrix6<T>>,
    /// Super-diagonal blocks (i, i + 1).
    pub upper: Vec<Matrix6<T>>,
}

impl<T: ComplexField + Copy> BlockTridiag<T> {
    /// All-zero matrix of `n_nodes` nodes.
    pub fn zeros(n_nodes: usize) -> Self {
        let n1 = n_nodes.saturating_sub(1);
        BlockTridiag {
            diag: vec![Matrix6::zeros(); n_nodes],
            lower: vec![Matrix6::zeros(); n1],
            upper: vec![Matrix6::zeros(); n1],
        }
    }

    /// Number of nodes, i.e. of 6 × 6 diagonal blocks.
    pub fn n_nodes(&self) -> usize {
        self.diag.len()
    }

    /// Number of unknowns, 6 per node (node-major: DOF 6 i + d is DOF d of node i).
    pub fn n_dof(&self) -> usize {
        6 * self.diag.len()
    }

    /// Adds the 12×12 element matrix coupling consecutive nodes `i`, `i + 1`.
    pub fn add_element(&mut self, i: usize, ke: &nalgebra::SMatrix<T, 12, 12>) {
        self.diag[i] += ke.fixed_view::<6, 6>(0, 0);
        self.upper[i] += ke.fixed_view::<6, 6>(0, 6);
        self.lower[i] += ke.fixed_view::<6, 6>(6, 0);
        self.diag[i + 1] += ke.fixed_view::<6, 6>(6, 6);
    }

    /// Dense copy.
    pub fn to_dense(&self) -> DMatrix<T> {
        let n = self.n_dof();
        let mut d = DMatrix::zeros(n, n);
        for (i, b) in self.diag.iter().enumerate() {
            d.fixed_view_mut::<6, 6>(6 * i, 6 * i).copy_from(b);
        }
        for i in 0..self.upper.len() {
            d.fixed_view_mut::<6, 6>(6 * i, 6 * i + 6).copy_from(&self.upper[i]);
            d.fixed_view_mut::<6, 6>(6 * i + 6, 6 * i).copy_from(&self.lower[i]);
        }
        d
    }

    /// y = A x.
    pub fn mul_vec(&self, x: &DVector<T>) -> DVector<T> {
        let mut y = DVector::zeros(self.n_dof());
        for i in 0..self.n_nodes() {
            let mut yi = self.diag[i] * x.fixed_rows::<6>(6 * i);
            if i > 0 {
                yi += self.lower[i - 1] * x.fixed_rows::<6>(6 * i - 6);
            }
            if i + 1 < self.n_nodes() {
                yi += self.upper[i] * x.fixed_rows::<6>(6 * i + 6);
            }
            y.fixed_rows_mut::<6>(6 * i).copy_from(&yi);
        }
        y
    }

    /// Replaces the rows and columns of the `fixed` DOFs by those of the identity, so that a
    /// solve returns zero there for a zero right-hand side.
    pub fn constrain(&mut self, fixed: &[usize]) {
        for &d in fixed {
            let (i, k) = (d / 6, d % 6);
            for c in 0..6 {
                self.diag[i][(k, c)] = T::zero();
                self.diag[i][(c, k)] = T::zero();
            }
            self.diag[i][(k, k)] = T::one();
            if i > 0 {
                for c in 0..6 {
                    self.lower[i - 1][(k, c)] = T::zero();
                    self.upper[i - 1][(c, k)] = T::zero();
                }
            }
            if i + 1 < self.n_nodes() {
                for c in 0..6 {
                    self.upper[i][(k, c)] = T::zero();
                    self.lower[i][(c, k)] = T::zero();
                }
            }
        }
    }

    /// Σ c_k A_k over matrices of the same shape, with complex coefficients.
    pub fn combine(terms: &[(&BlockTridiag<f64>, C64)]) -> BlockTridiag<C64>
    where
        T: Into<C64>,
    {
        crate::numeric::simd::vectorize(
            crate::numeric::simd::Level::Avx2,
            #[inline(always)]
            || combine_kernel(terms),
        )
    }
}

#[inline(always)]
fn combine_kernel(terms: &[(&BlockTridiag<f64>, C64)]) -> BlockTridiag<C64> {
    /// dst += Σ c b over the (block, coefficient) pairs.
    #[inline(always)]
    fn mix<'a>(dst: &mut Matrix6<C64>, blocks: impl Iterator<Item = (&'a Matrix6<f64>, C64)>) {
        let d = dst.as_mut_slice();
        for (b, c) in blocks {
            for (de, s) in d.iter_mut().zip(b.as_slice()) {
                de.re += c.re * s;
                de.im += c.im * s;
            }
        }
    }
    let n = terms[0].0.n_nodes();
    let mut out = BlockTridiag::<C64>::zeros(n);
    for i in 0..n {
        mix(&mut out.diag[i], terms.iter().map(|(a, c)| (&a.diag[i], *c)));
    }
    for i in 0..n.saturating_sub(1) {
        mix(&mut out.lower[i], terms.iter().map(|(a, c)| (&a.lower[i], *c)));
        mix(&mut out.upper[i], terms.iter().map(|(a, c)| (&a.upper[i], *c)));
    }
    out
}

/// Block LU factors, D'_0 = D_0, Φ_i = D'_i⁻¹ A_{i,i+1}, D'_{i+1} = D_{i+1} − A_{i+1,i} Φ_i.
/// A solve is a forward sweep z_i = D'_i⁻¹ (b_i − A_{i,i−1} z_{i−1}) and a backward sweep
/// x_i = z_i − Φ_i x_{i+1}.
#[derive(Debug, Clone)]
pub struct BlockLu<T: ComplexField + Copy> {
    /// D'_i⁻¹.
    dinv: Vec<Matrix6<T>>,
    /// A_{i+1,i}.
    lower: Vec<Matrix6<T>>,
    /// Φ_i.
    phi: Vec<Matrix6<T>>,
    /// Largest scaled condition number of a pivot block (see [`MAX_PIVOT_CONDITION`]).
    condition: f64,
}

impl<T: ComplexField + Copy> BlockLu<T> {
    /// Factorises `a`; fails with a numerical error if a pivot block is singular.
    pub fn factor(a: &BlockTridiag<T>) -> Result<Self> {
        Self::factor_owned(a.clone())
    }

    /// Factorises `a` in its own storage (no allocation).
    pub fn factor_owned(a: BlockTridiag<T>) -> Result<Self> {
        crate::numeric::simd::vectorize(
            crate::numeric::simd::Level::Avx2,
            #[inline(always)]
            || Self::factor_kernel(a),
        )
    }

    #[inline(always)]
    fn factor_kernel(a: BlockTridiag<T>) -> Result<Self> {
        let BlockTridiag { diag: mut dinv, lower, upper: mut phi } = a;
        let n = dinv.len();
        let mut worst = 0.0f64;
        // Scaling and scaled norm of the next diagonal block before its Schur update.
        let mut original = dinv.first().map(block_scale);
        for i in 0..n {
            let (scale, norm) = original.take().unwrap_or(([1.0; 6], 1.0));
            if i + 1 < n {
                original = Some(block_scale(&dinv[i + 1]));
            }
            let inv = inverse6(&dinv[i]).ok_or_else(|| {
                Error::Numerical(format!(
                    "singular pivot block at node {i}: the system matrix is singular (mechanism or missing support?)"
                ))
            })?;
            let cond = norm * scaled_inverse_norm(&inv, &scale);
            if cond.is_nan() || cond > MAX_PIVOT_CONDITION {
                return Err(Error::Numerical(format!(
                    "ill-conditioned pivot block at node {i} (1-norm condition relative to the original block {cond:.2e} > {MAX_PIVOT_CONDITION:.0e}): \
                     the system matrix is nearly singular (a mechanism, a missing support, or an undamped resonance)"
                )));
            }
            worst = worst.max(cond);
            dinv[i] = inv;
            if i + 1 < n {
                phi[i] = mul6(&inv, &phi[i]);
                dinv[i + 1] -= mul6(&lower[i], &phi[i]);
            }
        }
        Ok(BlockLu { dinv, lower, phi, condition: worst })
    }

    /// Largest condition number (relative to the original diagonal block, see
    /// [`MAX_PIVOT_CONDITION`]) of the pivot blocks met in the factorisation
    /// (always ≤ [`MAX_PIVOT_CONDITION`], otherwise the factorisation fails).
    pub fn pivot_condition(&self) -> f64 {
        self.condition
    }

    /// Number of unknowns of the factored matrix, 6 per node.
    pub fn n_dof(&self) -> usize {
        6 * self.dinv.len()
    }

    /// Solves A X = B in place for a block of right-hand sides (n_dof × k), without allocating
    /// per block row.
    pub fn solve_in_place(&self, b: &mut DMatrix<T>) {
        let n = self.dinv.len();
        let k = b.ncols();
        let mut tmp = DMatrix::<T>::zeros(6, k);
        let (one, zero) = (T::one(), T::zero());
        for i in 0..n {
            tmp.copy_from(&b.fixed_rows::<6>(6 * i));
            b.fixed_rows_mut::<6>(6 * i).gemm(one, &self.dinv[i], &tmp, zero);
            if i + 1 < n {
                tmp.copy_from(&b.fixed_rows::<6>(6 * i));
                b.fixed_rows_mut::<6>(6 * i + 6).gemm(-one, &self.lower[i], &tmp, one);
            }
        }
        for i in (0..n.saturating_sub(1)).rev() {
            tmp.copy_from(&b.fixed_rows::<6>(6 * i + 6));
            b.fixed_rows_mut::<6>(6 * i).gemm(-one, &self.phi[i], &tmp, one);
        }
    }

    /// Solves A x = b for one vector.
    pub fn solve(&self, b: &DVector<T>) -> DVector<T> {
        let mut m = DMatrix::from_column_slice(b.len(), 1, b.as_slice());
        self.solve_in_place(&mut m);
        DVector::from_column_slice(m.as_slice())
    }
}

/// Largest accepted condition number of a (diagonally scaled) pivot block: beyond it fewer than
/// four of the sixteen significant digits of a double survive the inversion, and the result is
/// numerical noise rather than a response (e.g. an undamped resonance exactly on the frequency
/// grid, or a free-free structure at ω → 0).
pub const MAX_PIVOT_CONDITION: f64 = 1e12;

/// Symmetric diagonal scaling S = diag(|d_ii|^{-1/2}) of an (original, not yet updated) diagonal
/// block D and the 1-norm of S D S. The scaling makes the measure independent of the units of
/// the DOFs (a translational and a rotational DOF differ by ~10⁴ in stiffness without any
/// ill-conditioning); a zero or non-finite diagonal entry is left unscaled.
#[inline(always)]
fn block_scale<T: ComplexField + Copy>(d: &Matrix6<T>) -> ([f64; 6], f64) {
    let s: [f64; 6] = std::array::from_fn(|i| {
        let a = real(d[(i, i)].norm1());
        if a > 0.0 && a.is_finite() { 1.0 / a.sqrt() } else { 1.0 }
    });
    let mut norm = 0.0f64;
    for c in 0..6 {
        let col: f64 = (0..6).map(|r| real(d[(r, c)].norm1()) * s[r] * s[c]).sum();
        norm = if col.is_nan() { f64::INFINITY } else { norm.max(col) };
    }
    (s, norm)
}

/// ‖S⁻¹ D'⁻¹ S⁻¹‖₁ = ‖(S D' S)⁻¹‖₁ for the pivot D' (the Schur complement of the original block
/// D scaled by `s`): with ‖S D S‖₁ it is the condition of the pivot relative to the original
/// block, large both when D' is ill-conditioned itself and when the elimination cancelled most
/// of D (a nearly singular system: a mechanism, a free-free structure at ω → 0, an undamped
/// resonance). Non-finite entries give infinity.
#[inline(always)]
fn scaled_inverse_norm<T: ComplexField + Copy>(inv: &Matrix6<T>, s: &[f64; 6]) -> f64 {
    let mut norm = 0.0f64;
    for c in 0..6 {
        let col: f64 = (0..6).map(|r| real(inv[(r, c)].norm1()) / (s[r] * s[c])).sum();
        norm = if col.is_nan() { f64::INFINITY } else { norm.max(col) };
    }
    norm
}

/// A real scalar of the block type as f64 (NaN if it has no f64 value).
#[inline(always)]
fn real<R: nalgebra::RealField>(x: R) -> f64 {
    nalgebra::try_convert::<R, f64>(x).unwrap_or(f64::NAN)
}

/// a·b for 6×6 blocks, as plain loops over the column-major storage (vectorised when inlined
/// into the AVX2 build of the factorisation).
#[inline(always)]
fn mul6<T: ComplexField + Copy>(a: &Matrix6<T>, b: &Matrix6<T>) -> Matrix6<T> {
    let (a, bs) = (a.as_slice(), b.as_slice());
    let mut c = Matrix6::<T>::zeros();
    let cs = c.as_mut_slice();
    for j in 0..6 {
        for k in 0..6 {
            let s = bs[6 * j + k];
            for i in 0..6 {
                cs[6 * j + i] += a[6 * k + i] * s;
            }
        }
    }
    c
}

/// Inverse of a 6×6 block by Gauss–Jordan elimination with partial pivoting (pivot chosen by
/// the 1-norm |re| + |im|); None if a pivot vanishes.
#[inline(always)]
fn inverse6<T: ComplexField + Copy>(m: &Matrix6<T>) -> Option<Matrix6<T>> {
    // Row-major augmented rows [A | I].
    let mut w = [[T::zero(); 12]; 6];
    for (r, row) in w.iter_mut().enumerate() {
        for c in 0..6 {
            row[c] = m[(r, c)];
        }
        row[6 + r] = T::one();
    }
    for col in 0..6 {
        let p = (col..6)
            .max_by(|&x, &y| w[x][col].norm1().partial_cmp(&w[y][col].norm1()).unwrap_or(std::cmp::Ordering::Equal))?;
        if w[p][col] == T::zero() || !w[p][col].is_finite() {
            return None;
        }
        w.swap(col, p);
        let inv = T::one() / w[col][col];
        for v in w[col].iter_mut() {
            *v *= inv;
        }
        let pivot_row = w[col];
        for (r, row) in w.iter_mut().enumerate() {
            if r != col {
                let f = row[col];
                for (v, pv) in row.iter_mut().zip(pivot_row.iter()) {
                    *v -= f * *pv;
                }
            }
        }
    }
    Some(Matrix6::from_fn(|r, c| w[r][6 + c]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize) -> BlockTridiag<C64> {
        let mut a = BlockTridiag::<C64>::zeros(n);
        for i in 0..n {
            for r in 0..6 {
                for c in 0..6 {
                    let v = ((i * 36 + r * 6 + c) as f64 * 0.37).sin();
                    a.diag[i][(r, c)] = C64::new(v, 0.1 * v.cos());
                    if i + 1 < n {
                        a.upper[i][(r, c)] = C64::new(0.3 * v.cos(), 0.05);
                        a.lower[i][(r, c)] = C64::new(-0.2 * v, 0.02 * v);
                    }
                }
                a.diag[i][(r, r)] += C64::new(8.0, 1.0);
            }
        }
        a
    }

    #[test]
    fn block_lu_matches_dense_solve() {
        let a = sample(7);
        let lu = BlockLu::factor(&a).unwrap();
        let b = DMatrix::<C64>::from_fn(42, 3, |r, c| C64::new((r + c) as f64, (r * c) as f64 * 0.1));
        let mut x = b.clone();
        lu.solve_in_place(&mut x);
        let res = a.to_dense() * &x - &b;
        assert!(res.norm() < 1e-10 * b.norm());
        let xv = lu.solve(&DVector::from_column_slice(b.column(1).as_slice()));
        assert!((xv - x.column(1)).norm() < 1e-12 * x.norm());
        assert!(
            (a.mul_vec(&DVector::from_column_slice(x.column(0).as_slice())) - b.column(0)).norm() < 1e-9 * b.norm()
        );
    }

    #[test]
    fn constrained_dofs_solve_to_zero() {
        let mut a = sample(4);
        a.constrain(&[0, 1, 13, 23]);
        let lu = BlockLu::factor(&a).unwrap();
        let mut b = DVector::<C64>::from_element(24, C64::new(1.0, 0.0));
        for d in [0, 1, 13, 23] {
            b[d] = C64::new(0.0, 0.0);
        }
        let x = lu.solve(&b);
        for d in [0, 1, 13, 23] {
            assert!(x[d].norm() < 1e-14);
        }
        assert!((a.mul_vec(&x) - b).norm() < 1e-10);
    }
}

/// Right-hand sides for [`BlockLu::<C64>::solve_planar`]: real and imaginary parts in separate
/// planes, each node's 6 × k block row-major, so that every block product runs over k contiguous
/// values (vectorised).
#[derive(Debug, Clone)]
pub struct PlanarRhs {
    /// Number of right-hand sides (columns).
    pub k: usize,
    /// Real parts, n_dof × k row-major: entry (DOF d, column j) at `d * k + j`.
    pub re: Vec<f64>,
    /// Imaginary parts, same layout and length as `re`.
    pub im: Vec<f64>,
}

impl PlanarRhs {
    /// All-zero right-hand sides: `n_dof` rows, `k` columns.
    pub fn zeros(n_dof: usize, k: usize) -> Self {
        PlanarRhs { k, re: vec![0.0; n_dof * k], im: vec![0.0; n_dof * k] }
    }

    /// Resizes to n_dof × k and sets every entry to zero, keeping the allocation.
    pub fn reset(&mut self, n_dof: usize, k: usize) {
        self.k = k;
        for v in [&mut self.re, &mut self.im] {
            v.clear();
            v.resize(n_dof * k, 0.0);
        }
    }

    /// Entry (DOF d, column j).
    #[inline]
    pub fn get(&self, d: usize, j: usize) -> C64 {
        C64::new(self.re[d * self.k + j], self.im[d * self.k + j])
    }

    /// Sets entry (DOF d, column j) to `v`.
    pub fn set(&mut self, d: usize, j: usize, v: C64) {
        self.re[d * self.k + j] = v.re;
        self.im[d * self.k + j] = v.im;
    }
}

/// y(6×k rows) += α·A x(6×k rows) on planar storage. Only the first `active` of the k columns
/// are processed (the others are known to be zero). Register-blocked: per block of [`LANES`]
/// columns the six rows of x are loaded once and each row of y is accumulated over all six
/// columns of A before it is stored.
#[inline(always)]
#[allow(clippy::too_many_arguments)] // the planes and the shape of one register-blocked kernel
fn planar_gemm<const LANES: usize>(
    a: &Matrix6<C64>,
    alpha: f64,
    xr: &[f64],
    xi: &[f64],
    yr: &mut [f64],
    yi: &mut [f64],
    k: usize,
    active: usize,
) {
    let lr: [[f64; 6]; 6] = std::array::from_fn(|r| std::array::from_fn(|c| alpha * a[(r, c)].re));
    let li: [[f64; 6]; 6] = std::array::from_fn(|r| std::array::from_fn(|c| alpha * a[(r, c)].im));
    let (xr, xi) = (&xr[..6 * k], &xi[..6 * k]);
    let (yr, yi) = (&mut yr[..6 * k], &mut yi[..6 * k]);
    let mut j = 0;
    while j + LANES <= active {
        let mut x_r = [[0.0; LANES]; 6];
        let mut x_i = [[0.0; LANES]; 6];
        for c in 0..6 {
            x_r[c].copy_from_slice(&xr[c * k + j..c * k + j + LANES]);
            x_i[c].copy_from_slice(&xi[c * k + j..c * k + j + LANES]);
        }
        for r in 0..6 {
            let (yr_r, yi_r) = (&mut yr[r * k + j..r * k + j + LANES], &mut yi[r * k + j..r * k + j + LANES]);
            let mut ar = [0.0; LANES];
            let mut ai = [0.0; LANES];
            ar.copy_from_slice(yr_r);
            ai.copy_from_slice(yi_r);
            for c in 0..6 {
                let (p, q) = (lr[r][c], li[r][c]);
                for l in 0..LANES {
                    ar[l] = p.mul_add(x_r[c][l], ar[l]) - q * x_i[c][l];
                    ai[l] = p.mul_add(x_i[c][l], ai[l]) + q * x_r[c][l];
                }
            }
            yr_r.copy_from_slice(&ar);
            yi_r.copy_from_slice(&ai);
        }
        j += LANES;
    }
    // The remainder with exactly the operations of the blocks above, so that a column gives the
    // same bits whichever loop (block width) handles it (see numeric::simd).
    for jj in j..active {
        for r in 0..6 {
            let (mut ar, mut ai) = (yr[r * k + jj], yi[r * k + jj]);
            for c in 0..6 {
                let (p, q) = (lr[r][c], li[r][c]);
                ar = p.mul_add(xr[c * k + jj], ar) - q * xi[c * k + jj];
                ai = p.mul_add(xi[c * k + jj], ai) + q * xr[c * k + jj];
            }
            yr[r * k + jj] = ar;
            yi[r * k + jj] = ai;
        }
    }
}

impl BlockLu<C64> {
    /// Solves A X = B in place for planar right-hand sides (see [`PlanarRhs`]). If
    /// `leading_zero` is given, column j of B is known to vanish on the nodes before
    /// `leading_zero[j]` and the columns are ordered by it; the forward sweep then skips the
    /// columns that are still zero.
    pub fn solve_planar(&self, b: &mut PlanarRhs, leading_zero: Option<&[usize]>) {
        use crate::numeric::simd;
        match simd::lanes() {
            8 => simd::vectorize(
                simd::Level::Avx512,
                #[inline(always)]
                || self.solve_planar_kernel::<8>(b, leading_zero),
            ),
            _ => simd::vectorize(
                simd::Level::Avx512,
                #[inline(always)]
                || self.solve_planar_kernel::<4>(b, leading_zero),
            ),
        }
    }

    #[inline(always)]
    fn solve_planar_kernel<const LANES: usize>(&self, b: &mut PlanarRhs, leading_zero: Option<&[usize]>) {
        let n = self.dinv.len();
        let k = b.k;
        let blk = 6 * k;
        let mut tr = vec![0.0; blk];
        let mut ti = vec![0.0; blk];
        let active = |i: usize| leading_zero.map_or(k, |z| z.partition_point(|&first| first <= i));
        // Forward: z_i = D'_i⁻¹ y_i, y_{i+1} −= A_{i+1,i} z_i, on the columns not yet zero.
        for i in 0..n {
            let act = active(i);
            if act == 0 {
                continue;
            }
            let (yr, yi) = (&mut b.re[i * blk..(i + 1) * blk], &mut b.im[i * blk..(i + 1) * blk]);
            for r in 0..6 {
                let row = r * k..r * k + act;
                tr[row.clone()].copy_from_slice(&yr[row.clone()]);
                ti[row.clone()].copy_from_slice(&yi[row.clone()]);
                yr[row.clone()].fill(0.0);
                yi[row].fill(0.0);
            }
            planar_gemm::<LANES>(&self.dinv[i], 1.0, &tr, &ti, yr, yi, k, act);
            if i + 1 < n {
                let (lo_r, hi_r) = b.re.split_at_mut((i + 1) * blk);
                let (lo_i, hi_i) = b.im.split_at_mut((i + 1) * blk);
                planar_gemm::<LANES>(
                    &self.lower[i],
                    -1.0,
                    &lo_r[i * blk..],
                    &lo_i[i * blk..],
                    &mut hi_r[..blk],
                    &mut hi_i[..blk],
                    k,
                    act,
                );
            }
        }
        // Backward: x_i = z_i − Φ_i x_{i+1}, in place.
        for i in (0..n.saturating_sub(1)).rev() {
            let (lo_r, hi_r) = b.re.split_at_mut((i + 1) * blk);
            let (lo_i, hi_i) = b.im.split_at_mut((i + 1) * blk);
            planar_gemm::<LANES>(
                &self.phi[i],
                -1.0,
                &hi_r[..blk],
                &hi_i[..blk],
                &mut lo_r[i * blk..],
                &mut lo_i[i * blk..],
                k,
                k,
            );
        }
    }
}

#[cfg(test)]
mod planar_tests {
    use super::*;

    #[test]
    fn planar_solve_matches_column_major() {
        let n = 5;
        let mut a = BlockTridiag::<C64>::zeros(n);
        for i in 0..n {
            a.diag[i] =
                Matrix6::from_fn(|r, c| C64::new(if r == c { 9.0 } else { ((r * 6 + c + i) as f64).sin() }, 0.2));
            if i + 1 < n {
                a.upper[i] = Matrix6::from_fn(|r, c| C64::new(0.3 * ((r + c) as f64).cos(), 0.1));
                a.lower[i] = Matrix6::from_fn(|r, c| C64::new(-0.2 * ((r * c) as f64).sin(), 0.05));
            }
        }
        let lu = BlockLu::factor(&a).unwrap();
        // k = 3 runs the remainder loop only, k = 21 the register blocks of 4 and 8 as well;
        // the leading-zero variant skips each column until its first non-zero node.
        for k in [3, 21] {
            let first: Vec<usize> = (0..k).map(|j| j * n / k).collect();
            for skip in [false, true] {
                let b = DMatrix::<C64>::from_fn(6 * n, k, |r, c| {
                    if skip && r / 6 < first[c] {
                        C64::new(0.0, 0.0)
                    } else {
                        C64::new((r * 7 + c) as f64 % 5.0, (r + 2 * c) as f64 * 0.1)
                    }
                });
                let x = a.to_dense().lu().solve(&b).unwrap();
                let mut p = PlanarRhs::zeros(6 * n, k);
                for d in 0..6 * n {
                    for j in 0..k {
                        p.set(d, j, b[(d, j)]);
                    }
                }
                lu.solve_planar(&mut p, skip.then_some(&first[..]));
                let mut y = b.clone();
                lu.solve_in_place(&mut y);
                for d in 0..6 * n {
                    for j in 0..k {
                        assert!((p.get(d, j) - x[(d, j)]).norm() < 1e-12 * x.norm(), "k {k} skip {skip} ({d}, {j})");
                        assert!((y[(d, j)] - x[(d, j)]).norm() < 1e-12 * x.norm());
                    }
                }
            }
        }
    }
}
