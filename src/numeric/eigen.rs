//! Dense eigenproblems of the modal analysis and of the reduced time-domain model, on nalgebra:
//! the generalised symmetric problem K φ = λ M φ of the whole girder, and the eigenpairs of a
//! general real matrix (the first-order state matrix of the damped poles).
//!
//! Both are textbook reductions onto nalgebra's decompositions (Cholesky, triangular solves,
//! `SymmetricEigen`, real Schur); nothing here is a new algorithm. Conventions fixed here so that
//! no result depends on a library's internal choice:
//! - eigenvalues are returned in ascending order (symmetric problem);
//! - every eigenvector is scaled so that its entry of largest magnitude (the first such entry on
//!   a tie) is positive: mode shapes and modal coordinates have a defined sign;
//! - the general problem returns only eigenvalues with a positive imaginary part (one of each
//!   conjugate pair, the oscillatory poles), ordered as nalgebra's Schur form yields them;
//!   eigenvectors, where needed, come from one step of inverse iteration at the computed
//!   eigenvalue ([`null_vector`]), so only the few that are looked at are computed.

use crate::C64;
use crate::error::{Error, Result};
use nalgebra::{Cholesky, DMatrix, DVector, Schur, SymmetricEigen};

/// Largest number of QR sweeps of the symmetric and Schur iterations (never reached in
/// practice: they converge in a few sweeps per eigenvalue; the cap only turns a pathological
/// input into an error instead of an endless loop).
const MAX_SWEEPS: usize = 100_000;

/// Generalised symmetric eigenproblem K φ = λ M φ (K, M symmetrised first, M positive
/// definite): returns (λ ascending, mass-normalised φ as columns, φᵀ M φ = I).
///
/// Method: M = L Lᵀ (Cholesky), C = L⁻¹ K L⁻ᵀ, C y = λ y (symmetric QR), φ = L⁻ᵀ y.
pub fn generalized_symmetric(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Result<(Vec<f64>, DMatrix<f64>)> {
    let n = k.nrows();
    let ms = (m + m.transpose()) * 0.5;
    let l = Cholesky::new(ms).ok_or_else(|| Error::Numerical("mass matrix is not positive definite".into()))?.unpack();
    let singular = || Error::Numerical("mass matrix is singular".into());
    let ks = (k + k.transpose()) * 0.5;
    let x = l.solve_lower_triangular(&ks).ok_or_else(singular)?;
    let c = l.solve_lower_triangular(&x.transpose()).ok_or_else(singular)?;
    let c = (&c + c.transpose()) * 0.5;
    let evd = SymmetricEigen::try_new(c, f64::EPSILON, MAX_SWEEPS)
        .ok_or_else(|| Error::Numerical("eigensolver did not converge".into()))?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| evd.eigenvalues[a].total_cmp(&evd.eigenvalues[b]));
    let lam = order.iter().map(|&i| evd.eigenvalues[i]).collect();
    let y = DMatrix::from_fn(n, n, |i, j| evd.eigenvectors[(i, order[j])]);
    let mut phi = l.transpose().solve_upper_triangular(&y).ok_or_else(singular)?;
    for mut col in phi.column_iter_mut() {
        if sign_of_largest(col.iter().copied()) < 0.0 {
            col.neg_mut();
        }
    }
    Ok((lam, phi))
}

/// The oscillatory eigenvalues (Im λ > 0, one of each conjugate pair) of a general real square
/// matrix `s`, from its real Schur form, in the order the Schur form yields them.
pub fn oscillatory_eigenvalues(s: &DMatrix<f64>) -> Result<Vec<C64>> {
    let schur = Schur::try_new(s.clone(), f64::EPSILON, MAX_SWEEPS)
        .ok_or_else(|| Error::Numerical("pole eigensolver failed".into()))?;
    Ok(schur.complex_eigenvalues().iter().copied().filter(|l| l.im > 0.0).collect())
}

/// A unit-norm approximate null vector of a square complex matrix `a` that is singular up to
/// round-off (e.g. λ²M + λC + K at a computed eigenvalue λ): one step of inverse iteration from a
/// fixed start vector, with the diagonal moved by 1e-10 × `scale` so that the LU never meets an
/// exact zero pivot. `scale` is the size of the terms that cancel in `a` (for the quadratic
/// pencil |λ|²‖M‖ + |λ|‖C‖ + ‖K‖); the vector is accurate to about 1e-10 relative for a simple
/// eigenvalue.
pub fn null_vector(a: &DMatrix<C64>, scale: f64) -> Result<DVector<C64>> {
    let failed = || Error::Numerical("eigenvector by inverse iteration failed".into());
    let n = a.nrows();
    let eps = 1e-10 * scale.abs().max(f64::MIN_POSITIVE);
    let shifted = a + DMatrix::<C64>::identity(n, n) * C64::new(eps, eps);
    let start = DVector::from_fn(n, |i, _| C64::new(1.0 + (i as f64).sqrt().fract(), 0.5));
    let v = shifted.lu().solve(&start).ok_or_else(failed)?;
    let norm = v.norm();
    (norm.is_finite() && norm > 0.0).then(|| v / C64::new(norm, 0.0)).ok_or_else(failed)
}

/// The eigenpair of the quadratic eigenproblem (λ²M + λC + K) q = 0 (M, C, K real symmetric)
/// nearest a start (`lambda`, `start`): Rayleigh-quotient iteration. Each step solves
/// T(λ) y = T′(λ) q with T(λ) = λ²M + λC + K and T′(λ) = 2λM + C, takes q = y/‖y‖, and moves λ by
/// the Newton step −(qᵀT(λ)q)/(qᵀT′(λ)q) (the bilinear form: for complex-symmetric T the left
/// eigenvector is the right one, so the step is that of the two-sided Rayleigh quotient and the
/// convergence is cubic). It stops when the step is below 1e-14 |λ| (at most 30 steps, else an
/// error). Returns (λ, q) with ‖q‖ = 1.
pub fn nearest_quadratic(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    lambda: C64,
    start: &DVector<C64>,
) -> Result<(C64, DVector<C64>)> {
    let failed = || Error::Numerical("pole iteration on the quadratic eigenproblem did not converge".into());
    let complex = |a: &DMatrix<f64>| a.map(|x| C64::new(x, 0.0));
    let (mc, cc, kc) = (complex(m), complex(c), complex(k));
    let mut l = lambda;
    let mut q = start.clone();
    for _ in 0..30 {
        let t = &mc * (l * l) + &cc * l + &kc;
        let dt = &mc * (l * 2.0) + &cc;
        let Some(y) = t.clone().lu().solve(&(&dt * &q)) else {
            // T(λ) exactly singular: λ is an eigenvalue to working precision.
            return Ok((l, q));
        };
        let norm = y.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(failed());
        }
        q = y / C64::new(norm, 0.0);
        let step = q.dot(&(&t * &q)) / q.dot(&(&dt * &q));
        if !(step.re.is_finite() && step.im.is_finite()) {
            return Err(failed());
        }
        l -= step;
        if step.norm() <= 1e-14 * l.norm() {
            return Ok((l, q));
        }
    }
    Err(failed())
}

/// +1 if the entry of largest magnitude (the first on a tie) is non-negative, else −1.
fn sign_of_largest(v: impl Iterator<Item = f64>) -> f64 {
    let mut best = 0.0_f64;
    for x in v {
        if x.abs() > best.abs() {
            best = x;
        }
    }
    if best < 0.0 { -1.0 } else { 1.0 }
}

/// The eigenpair of K φ = λ M φ (K, M symmetric, M positive definite) nearest the shift `sigma`,
/// started from `start` (an approximation of φ, e.g. a Ritz vector): inverse iteration with the
/// fixed shift, (K − σM) x_{k+1} = M x_k, M-normalised, until the vector changes by less than
/// 1e-13 of its largest entry (at most 100 steps). Returns (λ = Rayleigh quotient, φ) with
/// φᵀ M φ = 1 and the sign convention of the module doc.
///
/// One LU of the shifted matrix per call, so a mode confirmed this way costs a fraction of a full
/// eigen solve. With σ from a converged Ritz value the iteration contracts by
/// |λ − σ| / |λ_next − σ| per step, so it settles in a few steps and finds the mode the Ritz pair
/// approximates; for two modes closer to each other than to σ it returns a vector in their span,
/// with the eigenvalue they share to within their split.
pub fn nearest_generalized_symmetric(
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
    sigma: f64,
    start: &DVector<f64>,
) -> Result<(f64, DVector<f64>)> {
    let failed = || Error::Numerical("inverse iteration on the full-size system failed".into());
    let lu = match (k - m * sigma).lu() {
        lu if lu.is_invertible() => lu,
        // σ on an eigenvalue exactly (an exactly singular LU): move it by a relative 1e-12.
        _ => (k - m * (sigma * (1.0 + 1e-12) + 1e-300)).lu(),
    };
    let mut x = start.clone();
    for _ in 0..100 {
        let mut y = lu.solve(&(m * &x)).ok_or_else(failed)?;
        let norm = y.dot(&(m * &y)).sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(failed());
        }
        y /= norm;
        // A shift above λ flips the sign every step; keep the start's orientation.
        if y.dot(&(m * &x)) < 0.0 {
            y.neg_mut();
        }
        let change = (&y - &x).amax();
        x = y;
        if change <= 1e-13 * x.amax() {
            break;
        }
    }
    let lam = x.dot(&(k * &x)) / x.dot(&(m * &x));
    if sign_of_largest(x.iter().copied()) < 0.0 {
        x.neg_mut();
    }
    lam.is_finite().then_some((lam, x)).ok_or_else(failed)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3-DOF spring chain with unequal masses (fixed at one end) and a full, non-diagonal mass.
    fn chain() -> (DMatrix<f64>, DMatrix<f64>) {
        let k = DMatrix::from_row_slice(3, 3, &[300.0, -100.0, 0.0, -100.0, 200.0, -100.0, 0.0, -100.0, 100.0]);
        let m = DMatrix::from_row_slice(3, 3, &[2.0, 0.3, 0.0, 0.3, 1.5, 0.2, 0.0, 0.2, 1.0]);
        (k, m)
    }

    #[test]
    fn generalized_modes_are_ascending_mass_normalised_and_signed() {
        let (k, m) = chain();
        let (lam, phi) = generalized_symmetric(&k, &m).unwrap();
        assert!(lam.windows(2).all(|w| w[0] <= w[1]));
        let id = phi.transpose() * &m * &phi;
        assert!((id - DMatrix::identity(3, 3)).abs().max() < 1e-12);
        for (j, l) in lam.iter().enumerate() {
            let r = &k * phi.column(j) - (&m * phi.column(j)) * *l;
            assert!(r.norm() < 1e-10 * l.abs().max(1.0));
            let big = phi.column(j).iter().copied().fold(0.0_f64, |a, x| if x.abs() > a.abs() { x } else { a });
            assert!(big > 0.0, "largest entry positive");
        }
        // det(K − λM) = 0 at each eigenvalue.
        for l in &lam {
            assert!((&k - &m * *l).determinant().abs() < 1e-8 * k.determinant().abs());
        }
    }

    #[test]
    fn inverse_iteration_finds_the_full_solve_eigenpair_nearest_the_shift() {
        let (k, m) = chain();
        let (lam, phi) = generalized_symmetric(&k, &m).unwrap();
        for j in 0..3 {
            // A perturbed start and a shift 1 % off, as a Ritz pair would be.
            let start = phi.column(j) + DVector::from_element(3, 0.05);
            let (l, v) = nearest_generalized_symmetric(&k, &m, lam[j] * 1.01, &start).unwrap();
            assert!((l - lam[j]).abs() < 1e-12 * lam[j], "{l} vs {}", lam[j]);
            assert!((v - phi.column(j)).abs().max() < 1e-9);
        }
    }

    #[test]
    fn state_matrix_poles_of_a_damped_oscillator() {
        // ẍ + 2ζω ẋ + ω² x = 0: λ = −ζω ± iω√(1 − ζ²).
        let (w, z) = (2.0_f64, 0.1_f64);
        let s = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let poles = oscillatory_eigenvalues(&s).unwrap();
        assert_eq!(poles.len(), 1);
        assert!((poles[0] - C64::new(-z * w, w * (1.0 - z * z).sqrt())).norm() < 1e-13);
        // The displacement part of its eigenvector spans the null space of λ² + 2ζωλ + ω².
        let l = poles[0];
        let q = DMatrix::from_element(1, 1, l * l + l * (2.0 * z * w) + C64::new(w * w, 0.0));
        let v = null_vector(&q, w * w).unwrap();
        assert!((v[0].norm() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn quadratic_pole_of_a_damped_oscillator_pair() {
        // Two uncoupled oscillators: λ = −ζω ± iω√(1 − ζ²) each; start near the second.
        let m = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0]));
        let (w, z) = ([1.0_f64, 3.0], [0.05_f64, 0.25]);
        let c = DMatrix::from_diagonal(&DVector::from_fn(2, |i, _| 2.0 * z[i] * w[i] * m[(i, i)]));
        let k = DMatrix::from_diagonal(&DVector::from_fn(2, |i, _| w[i] * w[i] * m[(i, i)]));
        let start = DVector::from_vec(vec![C64::new(0.2, 0.0), C64::new(1.0, 0.0)]);
        let (l, q) = nearest_quadratic(&m, &c, &k, C64::new(0.0, 3.0), &start).unwrap();
        let exact = C64::new(-z[1] * w[1], w[1] * (1.0 - z[1] * z[1]).sqrt());
        assert!((l - exact).norm() < 1e-13 * exact.norm(), "{l} vs {exact}");
        assert!(q[0].norm() < 1e-12 && (q[1].norm() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn null_vector_of_a_singular_complex_matrix() {
        // Rank 2 by construction: third column = first + i·second.
        let i = C64::new(0.0, 1.0);
        let c = |re: f64, im: f64| C64::new(re, im);
        let cols = [[c(1.0, 0.0), c(2.0, -1.0), c(0.5, 0.5)], [c(-1.0, 2.0), c(0.0, 1.0), c(3.0, 0.0)]];
        let a = DMatrix::from_fn(3, 3, |r, col| match col {
            0 | 1 => cols[col][r],
            _ => cols[0][r] + i * cols[1][r],
        });
        let v = null_vector(&a, a.norm()).unwrap();
        assert!((&a * &v).norm() < 1e-8 * a.norm());
        assert!((v.norm() - 1.0).abs() < 1e-12);
    }
}
