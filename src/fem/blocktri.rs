//! Block-tridiagonal matrices with 6×6 blocks: the natural storage of a chain of beam nodes with
//! 6 DOFs each (bodies and point masses enter the diagonal blocks through rigid links), and a
//! block LU factorisation that solves many right-hand sides per factorisation.
//!
//! Block LU without inter-block pivoting is safe for the frequency-domain matrices used here:
//! with damping the matrix −ω²M + iωC + K has a positive-definite imaginary part, which every
//! Schur complement inherits, so no pivot block becomes singular; each 6×6 pivot block is
//! inverted with partial pivoting.

use crate::error::{Error, Result};
use crate::C64;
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
        BlockTridiag { diag: vec![Matrix6::zeros(); n_nodes], lower: vec![Matrix6::zeros(); n1], upper: vec![Matrix6::zeros(); n1] }
    }

    pub fn n_nodes(&self) -> usize {
        self.diag.len()
    }

    pub fn n_dof(&self) -> usize {
        6 * self.diag.len()
    }

    /// Adds `blk` to block (i, j); |i − j| must be ≤ 1.
    pub fn add_block(&mut self, i: usize, j: usize, blk: &Matrix6<T>) {
        match j as isize - i as isize {
            0 => self.diag[i] += blk,
            1 => self.upper[i] += blk,
            -1 => self.lower[j] += blk,
            _ => panic!("block ({i}, {j}) outside the tridiagonal band"),
        }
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
        let n = terms[0].0.n_nodes();
        let mut out = BlockTridiag::<C64>::zeros(n);
        for (a, c) in terms {
            let add = |dst: &mut Matrix6<C64>, src: &Matrix6<f64>| {
                for (d, s) in dst.iter_mut().zip(src.iter()) {
                    *d += *c * *s;
                }
            };
            for i in 0..n {
                add(&mut out.diag[i], &a.diag[i]);
            }
            for i in 0..n.saturating_sub(1) {
                add(&mut out.lower[i], &a.lower[i]);
                add(&mut out.upper[i], &a.upper[i]);
            }
        }
        out
    }
}

/// Block LU factors: D'_0 = D_0, L'_i = A_{i+1,i} D'_i⁻¹, D'_{i+1} = D_{i+1} − L'_i A_{i,i+1}.
#[derive(Debug, Clone)]
pub struct BlockLu<T: ComplexField + Copy> {
    dinv: Vec<Matrix6<T>>,
    lfac: Vec<Matrix6<T>>,
    upper: Vec<Matrix6<T>>,
}

impl<T: ComplexField + Copy> BlockLu<T> {
    /// Factorises `a`; fails with a numerical error if a pivot block is singular.
    pub fn factor(a: &BlockTridiag<T>) -> Result<Self> {
        let n = a.n_nodes();
        let mut dinv = Vec::with_capacity(n);
        let mut lfac = Vec::with_capacity(n.saturating_sub(1));
        let mut d = a.diag[0];
        for i in 0..n {
            let inv = d
                .try_inverse()
                .ok_or_else(|| Error::Numerical(format!("singular pivot block at node {i}: the system matrix is singular (mechanism or missing support?)")))?;
            dinv.push(inv);
            if i + 1 < n {
                let l = a.lower[i] * inv;
                d = a.diag[i + 1] - l * a.upper[i];
                lfac.push(l);
            }
        }
        Ok(BlockLu { dinv, lfac, upper: a.upper.clone() })
    }

    /// Solves A X = B in place for a block of right-hand sides (n_dof × k), without allocating
    /// per block row.
    pub fn solve_in_place(&self, b: &mut DMatrix<T>) {
        let n = self.dinv.len();
        let k = b.ncols();
        let mut tmp = DMatrix::<T>::zeros(6, k);
        let (one, zero) = (T::one(), T::zero());
        for i in 0..n.saturating_sub(1) {
            tmp.copy_from(&b.fixed_rows::<6>(6 * i));
            b.fixed_rows_mut::<6>(6 * i + 6).gemm(-one, &self.lfac[i], &tmp, one);
        }
        for i in (0..n).rev() {
            tmp.copy_from(&b.fixed_rows::<6>(6 * i));
            if i + 1 < n {
                tmp.gemm(-one, &self.upper[i], &b.fixed_rows::<6>(6 * i + 6), one);
            }
            b.fixed_rows_mut::<6>(6 * i).gemm(one, &self.dinv[i], &tmp, zero);
        }
    }

    /// Solves A x = b for one vector.
    pub fn solve(&self, b: &DVector<T>) -> DVector<T> {
        let mut m = DMatrix::from_column_slice(b.len(), 1, b.as_slice());
        self.solve_in_place(&mut m);
        DVector::from_column_slice(m.as_slice())
    }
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
        assert!((a.mul_vec(&DVector::from_column_slice(x.column(0).as_slice())) - b.column(0)).norm() < 1e-9 * b.norm());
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
    pub k: usize,
    pub re: Vec<f64>,
    pub im: Vec<f64>,
}

impl PlanarRhs {
    pub fn zeros(n_dof: usize, k: usize) -> Self {
        PlanarRhs { k, re: vec![0.0; n_dof * k], im: vec![0.0; n_dof * k] }
    }

    /// Entry (DOF d, column j).
    #[inline]
    pub fn get(&self, d: usize, j: usize) -> C64 {
        C64::new(self.re[d * self.k + j], self.im[d * self.k + j])
    }

    pub fn set(&mut self, d: usize, j: usize, v: C64) {
        self.re[d * self.k + j] = v.re;
        self.im[d * self.k + j] = v.im;
    }
}

/// y(6×k rows at `yo`) += α·A x(6×k rows at `xo`) on planar storage; `tmp` holds a copy of x
/// when x and y overlap.
/// Only the first `active` of the k columns are processed (the others are known to be zero).
#[inline]
fn planar_gemm(a: &Matrix6<C64>, alpha: f64, xr: &[f64], xi: &[f64], yr: &mut [f64], yi: &mut [f64], k: usize, active: usize) {
    for r in 0..6 {
        let (yr_row, yi_row) = (&mut yr[r * k..r * k + active], &mut yi[r * k..r * k + active]);
        for c in 0..6 {
            let l = a[(r, c)] * alpha;
            if l.re == 0.0 && l.im == 0.0 {
                continue;
            }
            let (xr_row, xi_row) = (&xr[c * k..c * k + active], &xi[c * k..c * k + active]);
            for j in 0..active {
                yr_row[j] += l.re * xr_row[j] - l.im * xi_row[j];
                yi_row[j] += l.re * xi_row[j] + l.im * xr_row[j];
            }
        }
    }
}

impl BlockLu<C64> {
    /// Solves A X = B in place for planar right-hand sides (see [`PlanarRhs`]). If
    /// `leading_zero` is given, column j of B is known to vanish on the nodes before
    /// `leading_zero[j]` and the columns are ordered by it; the forward sweep then skips the
    /// columns that are still zero.
    pub fn solve_planar(&self, b: &mut PlanarRhs, leading_zero: Option<&[usize]>) {
        let n = self.dinv.len();
        let k = b.k;
        let blk = 6 * k;
        let mut tr = vec![0.0; blk];
        let mut ti = vec![0.0; blk];
        let active = |i: usize| leading_zero.map_or(k, |z| z.partition_point(|&first| first <= i));
        for i in 0..n.saturating_sub(1) {
            let act = active(i);
            if act == 0 {
                continue;
            }
            let (lo_r, hi_r) = b.re.split_at_mut((i + 1) * blk);
            let (lo_i, hi_i) = b.im.split_at_mut((i + 1) * blk);
            planar_gemm(&self.lfac[i], -1.0, &lo_r[i * blk..], &lo_i[i * blk..], &mut hi_r[..blk], &mut hi_i[..blk], k, act);
        }
        for i in (0..n).rev() {
            tr.copy_from_slice(&b.re[i * blk..(i + 1) * blk]);
            ti.copy_from_slice(&b.im[i * blk..(i + 1) * blk]);
            if i + 1 < n {
                let (xr, xi) = (&b.re[(i + 1) * blk..(i + 2) * blk], &b.im[(i + 1) * blk..(i + 2) * blk]);
                planar_gemm(&self.upper[i], -1.0, xr, xi, &mut tr, &mut ti, k, k);
            }
            let (yr, yi) = (&mut b.re[i * blk..(i + 1) * blk], &mut b.im[i * blk..(i + 1) * blk]);
            yr.fill(0.0);
            yi.fill(0.0);
            planar_gemm(&self.dinv[i], 1.0, &tr, &ti, yr, yi, k, k);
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
            a.diag[i] = Matrix6::from_fn(|r, c| C64::new(if r == c { 9.0 } else { ((r * 6 + c + i) as f64).sin() }, 0.2));
            if i + 1 < n {
                a.upper[i] = Matrix6::from_fn(|r, c| C64::new(0.3 * ((r + c) as f64).cos(), 0.1));
                a.lower[i] = Matrix6::from_fn(|r, c| C64::new(-0.2 * ((r * c) as f64).sin(), 0.05));
            }
        }
        let lu = BlockLu::factor(&a).unwrap();
        let k = 3;
        let b = DMatrix::<C64>::from_fn(6 * n, k, |r, c| C64::new((r * 7 + c) as f64 % 5.0, (r + 2 * c) as f64 * 0.1));
        let mut x = b.clone();
        lu.solve_in_place(&mut x);
        let mut p = PlanarRhs::zeros(6 * n, k);
        for d in 0..6 * n {
            for j in 0..k {
                p.set(d, j, b[(d, j)]);
            }
        }
        lu.solve_planar(&mut p, None);
        for d in 0..6 * n {
            for j in 0..k {
                assert!((p.get(d, j) - x[(d, j)]).norm() < 1e-12 * x.norm());
            }
        }
    }
}
