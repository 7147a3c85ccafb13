//! Complex matrix product C = A B (column-major `DMatrix<C64>`) with a fixed operation order, so
//! that the result is bit-identical on every CPU and for every SIMD build (see
//! [`crate::numeric::simd`]).
//!
//! Written by hand because the general-purpose GEMMs (matrixmultiply under nalgebra, faer) choose their
//! micro-kernels and their k-blocking by CPU features and cache sizes, which changes the order of
//! the sums and so the last bits of the result from one machine to the next.
//!
//! Every element is c_ij = Σ_k a_ik b_kj summed in ascending k, each term by four exactly rounded
//! fused multiply-adds: re ← fma(a.re, b.re, re); re ← fma(−a.im, b.im, re);
//! im ← fma(a.re, b.im, im); im ← fma(a.im, b.re, im). A is copied to planar (real and imaginary
//! planes, rows padded to the tile height) so that a tile of rows is one vector load; a tile of
//! `COLS` = 4 columns of C stays in registers over the whole k loop.

use crate::C64;
use crate::numeric::simd;
use nalgebra::DMatrix;

/// Columns of C per register tile.
const COLS: usize = 4;

/// C = A B, resizing `c` to the product's shape if needed.
pub fn matmul(c: &mut DMatrix<C64>, a: &DMatrix<C64>, b: &DMatrix<C64>) {
    assert_eq!(a.ncols(), b.nrows(), "inner dimensions of the product");
    if c.shape() != (a.nrows(), b.ncols()) {
        *c = DMatrix::zeros(a.nrows(), b.ncols());
    }
    match simd::lanes() {
        8 => simd::vectorize(
            simd::Level::Avx512,
            #[inline(always)]
            || matmul_kernel::<8>(c, a, b),
        ),
        _ => simd::vectorize(
            simd::Level::Avx512,
            #[inline(always)]
            || matmul_kernel::<4>(c, a, b),
        ),
    }
}

#[inline(always)]
fn matmul_kernel<const ROWS: usize>(c: &mut DMatrix<C64>, a: &DMatrix<C64>, b: &DMatrix<C64>) {
    let (m, kk, n) = (a.nrows(), a.ncols(), b.ncols());
    let mp = m.div_ceil(ROWS) * ROWS;
    let (mut ar, mut ai) = (vec![0.0; mp * kk], vec![0.0; mp * kk]);
    for k in 0..kk {
        for (i, v) in a.column(k).iter().enumerate() {
            ar[k * mp + i] = v.re;
            ai[k * mp + i] = v.im;
        }
    }
    let bs = b.as_slice();
    let mut j = 0;
    while j < n {
        let w = COLS.min(n - j);
        for i0 in (0..mp).step_by(ROWS) {
            let mut acc_r = [[0.0f64; ROWS]; COLS];
            let mut acc_i = [[0.0f64; ROWS]; COLS];
            // Columns past the end read column j (valid) and are not stored.
            let cols: [&[C64]; COLS] = std::array::from_fn(|cc| &bs[(j + cc.min(w - 1)) * kk..][..kk]);
            for k in 0..kk {
                let xr: &[f64; ROWS] = ar[k * mp + i0..][..ROWS].try_into().expect("tile inside the padded rows");
                let xi: &[f64; ROWS] = ai[k * mp + i0..][..ROWS].try_into().expect("tile inside the padded rows");
                for cc in 0..COLS {
                    let y = cols[cc][k];
                    let (br, bi) = (y.re, y.im);
                    for r in 0..ROWS {
                        let re = xr[r].mul_add(br, acc_r[cc][r]);
                        acc_r[cc][r] = (-xi[r]).mul_add(bi, re);
                        let im = xr[r].mul_add(bi, acc_i[cc][r]);
                        acc_i[cc][r] = xi[r].mul_add(br, im);
                    }
                }
            }
            for cc in 0..w {
                for r in 0..ROWS.min(m.saturating_sub(i0)) {
                    c[(i0 + r, j + cc)] = C64::new(acc_r[cc][r], acc_i[cc][r]);
                }
            }
        }
        j += w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::simd::Level;

    #[test]
    #[ignore = "timing, run by hand"]
    fn speed_against_nalgebra() {
        let (a, b) = (sample(45, 48, 0.5), sample(48, 181, 1.5));
        let mut c = DMatrix::zeros(45, 181);
        let t = std::time::Instant::now();
        for _ in 0..300 {
            matmul(&mut c, &a, &b);
        }
        let ours = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        for _ in 0..300 {
            c = std::hint::black_box(&a * &b);
        }
        println!(
            "300 products 45x48x181: ours {ours:.4} s, nalgebra {:.4} s ({})",
            t.elapsed().as_secs_f64(),
            c[(0, 0)]
        );
    }

    fn sample(m: usize, n: usize, seed: f64) -> DMatrix<C64> {
        DMatrix::from_fn(m, n, |i, j| {
            let t = seed + (i * 31 + j * 7) as f64;
            C64::new((0.37 * t).sin() * 10f64.powi((i % 5) as i32 - 2), (0.11 * t).cos())
        })
    }

    #[test]
    fn matches_the_naive_product_and_is_identical_for_every_build() {
        for (m, k, n) in [(45, 48, 181), (1, 1, 1), (7, 3, 5), (9, 48, 4)] {
            let (a, b) = (sample(m, k, 0.5), sample(k, n, 1.5));
            let reference = &a * &b;
            let mut outs = Vec::new();
            for level in [Level::Scalar, Level::Avx2, Level::Avx512] {
                simd::force(Some(level));
                let mut c = DMatrix::zeros(0, 0);
                matmul(&mut c, &a, &b);
                outs.push(c);
            }
            simd::force(None);
            let scale = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
            assert!((&outs[0] - &reference).iter().all(|v| v.norm() <= 1e-12 * scale * k as f64), "{m}x{k}x{n}");
            for o in &outs[1..] {
                assert!(
                    o.iter()
                        .zip(outs[0].iter())
                        .all(|(x, y)| x.re.to_bits() == y.re.to_bits() && x.im.to_bits() == y.im.to_bits())
                );
            }
        }
    }
}
