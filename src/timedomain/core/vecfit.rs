//! Scalar vector fitting (Gustavsen & Semlyen 1999, relaxed form of Gustavsen 2006) of a
//! strictly proper rational function with real coefficients,
//!
//! f(s) ≈ Σ_n r_n / (s − p_n),   s = iω,
//!
//! to complex samples. Poles are relocated iteratively as the zeros of a weighting function σ(s)
//! and reflected into the left half-plane after each step, so the result is always stable.
//! Conjugate pairs are handled in the real basis φ₁ = 1/(s−p) + 1/(s−p̄), φ₂ = i/(s−p) − i/(s−p̄),
//! whose coefficients (c₁, c₂) are the real and imaginary parts of the residue r of p.

use nalgebra::{DMatrix, DVector};

use crate::C64;
use crate::error::{Error, Result};

/// One pole of a real rational function: a real pole or a conjugate pair (stored with Im > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Pole {
    Real(f64),
    Pair(C64),
}

impl Pole {
    pub(crate) fn n_basis(self) -> usize {
        match self {
            Pole::Real(_) => 1,
            Pole::Pair(_) => 2,
        }
    }
}

/// A fitted rational function: poles and the real coefficients of the basis functions
/// (one per real pole, two per pair).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rational {
    pub poles: Vec<Pole>,
    pub coeffs: Vec<f64>,
}

impl Rational {
    /// Value at s.
    pub fn eval(&self, s: C64) -> C64 {
        let mut phi = Vec::with_capacity(self.coeffs.len());
        basis(&self.poles, s, &mut phi);
        phi.iter().zip(&self.coeffs).map(|(p, c)| p * c).sum()
    }
}

/// Basis functions at s, appended to `out`.
pub(crate) fn basis(poles: &[Pole], s: C64, out: &mut Vec<C64>) {
    let i = C64::new(0.0, 1.0);
    for p in poles {
        match *p {
            Pole::Real(a) => out.push(1.0 / (s - a)),
            Pole::Pair(p) => {
                let (u, v) = (1.0 / (s - p), 1.0 / (s - p.conj()));
                out.push(u + v);
                out.push(i * u - i * v);
            }
        }
    }
}

/// Fit options for one scalar function.
#[derive(Debug, Clone, Copy)]
pub(crate) struct VfSettings {
    pub order: usize,
    pub iterations: usize,
    /// Also require f(0) = 0 (one extra equation with the weight of the whole data set).
    pub zero_dc: bool,
}

/// Fits f(iω_k) ≈ samples[k]; returns the rational function with the lowest normalised error
/// ‖f_fit − f‖₂/‖f‖₂ seen over the relocation iterations, and that error.
pub(crate) fn fit(omega: &[f64], samples: &[C64], set: &VfSettings) -> Result<(Rational, f64)> {
    let scale = samples.iter().map(|z| z.norm()).fold(0.0, f64::max);
    if scale == 0.0 || set.order == 0 {
        return Err(Error::Numerical("vector fitting: empty data or order 0".into()));
    }
    let f: Vec<C64> = samples.iter().map(|z| z / scale).collect();
    let s: Vec<C64> = omega.iter().map(|w| C64::new(0.0, *w)).collect();
    let f_norm = f.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let mut poles = initial_poles(omega, set.order);
    let mut best: Option<(Rational, f64)> = None;
    for _ in 0..set.iterations.max(1) {
        poles = relocate(&s, &f, &poles, set.zero_dc)?;
        let coeffs = residues(&s, &f, &poles, set.zero_dc)?;
        let rat = Rational { poles: poles.clone(), coeffs };
        let err = s.iter().zip(&f).map(|(si, fi)| (rat.eval(*si) - fi).norm_sqr()).sum::<f64>().sqrt() / f_norm;
        if best.as_ref().is_none_or(|(_, e)| err < *e) {
            best = Some((rat, err));
        }
        if err < 1e-12 {
            break;
        }
    }
    let (mut rat, err) = best.expect("at least one iteration");
    rat.coeffs.iter_mut().for_each(|c| *c *= scale);
    Ok((rat, err))
}

/// Starting poles: pairs −β/100 ± iβ with β spread linearly over the data band, plus one real
/// pole at minus the band centre for odd orders.
pub(crate) fn initial_poles(omega: &[f64], order: usize) -> Vec<Pole> {
    let (lo, hi) = (omega[0], *omega.last().expect("non-empty"));
    let n_pair = order / 2;
    let mut poles: Vec<Pole> = (0..n_pair)
        .map(|k| {
            let beta = if n_pair == 1 { 0.5 * (lo + hi) } else { lo + (hi - lo) * k as f64 / (n_pair - 1) as f64 };
            Pole::Pair(C64::new(-beta / 100.0, beta))
        })
        .collect();
    if order % 2 == 1 {
        poles.push(Pole::Real(-0.5 * (lo + hi)));
    }
    poles
}

/// Least squares with unit-norm column scaling, truncating singular values below 1e-13 σ_max.
fn lstsq(mut a: DMatrix<f64>, b: DVector<f64>) -> Result<DVector<f64>> {
    let norms: Vec<f64> = a.column_iter().map(|c| c.norm()).collect();
    for (j, n) in norms.iter().enumerate() {
        if *n > 0.0 {
            a.column_mut(j).unscale_mut(*n);
        }
    }
    let svd = a.svd(true, true);
    let eps = 1e-13 * svd.singular_values.max();
    let mut x = svd.solve(&b, eps).map_err(|e| Error::Numerical(format!("vector fitting: {e}")))?;
    for (j, n) in norms.iter().enumerate() {
        if *n > 0.0 {
            x[j] /= n;
        }
    }
    Ok(x)
}

/// Appends the real and imaginary parts of one complex equation as two rows.
fn push_rows(rows: &mut Vec<Vec<f64>>, rhs: &mut Vec<f64>, eq: &[C64], b: C64) {
    rows.push(eq.iter().map(|z| z.re).collect());
    rhs.push(b.re);
    rows.push(eq.iter().map(|z| z.im).collect());
    rhs.push(b.im);
}

fn to_matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows[0].len(), |r, c| rows[r][c])
}

/// One relaxed pole-relocation step: solve σ f ≈ p, σ = Σ c̃ φ + d̃, with Re Σ_k σ(s_k) = N_s,
/// and return the zeros of σ (reflected to Re < 0).
fn relocate(s: &[C64], f: &[C64], poles: &[Pole], zero_dc: bool) -> Result<Vec<Pole>> {
    let n: usize = poles.iter().map(|p| p.n_basis()).sum();
    let ns = s.len() as f64;
    let mut rows = Vec::with_capacity(2 * s.len() + 2);
    let mut rhs = Vec::with_capacity(2 * s.len() + 2);
    let mut phi = Vec::with_capacity(n);
    let mut sum_phi = vec![C64::new(0.0, 0.0); n];
    let mut eq = vec![C64::new(0.0, 0.0); 2 * n + 1];
    for (sk, fk) in s.iter().zip(f) {
        phi.clear();
        basis(poles, *sk, &mut phi);
        for m in 0..n {
            eq[m] = phi[m];
            eq[n + m] = -fk * phi[m];
            sum_phi[m] += phi[m];
        }
        eq[2 * n] = -fk;
        push_rows(&mut rows, &mut rhs, &eq, C64::new(0.0, 0.0));
    }
    if zero_dc {
        phi.clear();
        basis(poles, C64::new(0.0, 0.0), &mut phi);
        let w = ns.sqrt();
        let mut row = vec![0.0; 2 * n + 1];
        for m in 0..n {
            row[m] = w * phi[m].re;
        }
        rows.push(row);
        rhs.push(0.0);
    }
    let scale = f.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt() / ns;
    let mut row = vec![0.0; 2 * n + 1];
    for m in 0..n {
        row[n + m] = scale * sum_phi[m].re;
    }
    row[2 * n] = scale * ns;
    rows.push(row);
    rhs.push(scale * ns);
    let x = lstsq(to_matrix(&rows), DVector::from_vec(rhs))?;
    let mut d = x[2 * n];
    if d.abs() < 1e-8 {
        d = 1e-8f64.copysign(d);
    }
    let c_tilde: Vec<f64> = (0..n).map(|m| x[n + m] / d).collect();
    Ok(zeros_of_sigma(poles, &c_tilde))
}

/// Eigenvalues of A − b c̃ᵀ (A, b the real block realisation of the basis), stabilised.
pub(crate) fn zeros_of_sigma(poles: &[Pole], c_tilde: &[f64]) -> Vec<Pole> {
    let eig = sigma_zero_matrix(poles, c_tilde).complex_eigenvalues();
    poles_from_eigenvalues(eig.as_slice(), c_tilde.len())
}

/// A − b c̃ᵀ, whose eigenvalues are the zeros of σ(s) = 1 + Σ c̃ φ(s).
pub(crate) fn sigma_zero_matrix(poles: &[Pole], c_tilde: &[f64]) -> DMatrix<f64> {
    let n = c_tilde.len();
    let mut a = DMatrix::zeros(n, n);
    let mut b = vec![0.0; n];
    let mut k = 0;
    for p in poles {
        match *p {
            Pole::Real(r) => {
                a[(k, k)] = r;
                b[k] = 1.0;
                k += 1;
            }
            Pole::Pair(p) => {
                a[(k, k)] = p.re;
                a[(k, k + 1)] = p.im;
                a[(k + 1, k)] = -p.im;
                a[(k + 1, k + 1)] = p.re;
                b[k] = 2.0;
                k += 2;
            }
        }
    }
    for r in 0..n {
        for c in 0..n {
            a[(r, c)] -= b[r] * c_tilde[c];
        }
    }
    a
}

/// Stable poles (n basis functions in all) from the eigenvalues of a real matrix.
pub(crate) fn poles_from_eigenvalues(eig: &[C64], n: usize) -> Vec<Pole> {
    let mut out = Vec::with_capacity(n);
    let mut reals = Vec::new();
    for z in eig.iter() {
        let tol = 1e-9 * z.norm().max(1e-300);
        if z.im > tol {
            out.push(Pole::Pair(stabilise(*z)));
        } else if z.im.abs() <= tol {
            reals.push(stabilise(C64::new(z.re, 0.0)).re);
        }
    }
    // A conjugate pair split into (near-)equal reals or lost its partner: keep the count exact.
    let mut count: usize = out.iter().map(|p| p.n_basis()).sum::<usize>() + reals.len();
    while count > n {
        reals.pop();
        count -= 1;
    }
    out.extend(reals.into_iter().map(Pole::Real));
    while count < n {
        out.push(Pole::Real(-1.0));
        count += 1;
    }
    out
}

/// Reflects a pole into the open left half-plane (keeps a small damping if Re p = 0).
fn stabilise(p: C64) -> C64 {
    let re = if p.re < 0.0 { p.re } else { -p.re.abs().max(1e-6 * p.norm()).max(1e-12) };
    C64::new(re, p.im)
}

/// Coefficients for fixed poles by linear least squares.
fn residues(s: &[C64], f: &[C64], poles: &[Pole], zero_dc: bool) -> Result<Vec<f64>> {
    let n: usize = poles.iter().map(|p| p.n_basis()).sum();
    let mut rows = Vec::with_capacity(2 * s.len() + 1);
    let mut rhs = Vec::with_capacity(2 * s.len() + 1);
    let mut phi = Vec::with_capacity(n);
    for (sk, fk) in s.iter().zip(f) {
        phi.clear();
        basis(poles, *sk, &mut phi);
        push_rows(&mut rows, &mut rhs, &phi, *fk);
    }
    if zero_dc {
        phi.clear();
        basis(poles, C64::new(0.0, 0.0), &mut phi);
        let w = (s.len() as f64).sqrt();
        rows.push(phi.iter().map(|z| w * z.re).collect());
        rhs.push(0.0);
    }
    Ok(lstsq(to_matrix(&rows), DVector::from_vec(rhs))?.iter().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_exact_rational_function() {
        // f(s) = 3 s / (s² + 0.8 s + 1) + 1.5 / (s + 0.4)  (one pair, one real pole).
        let exact = |s: C64| 3.0 * s / (s * s + 0.8 * s + 1.0) + 1.5 / (s + 0.4);
        let omega: Vec<f64> = (1..=120).map(|k| 0.03 * k as f64).collect();
        let samples: Vec<C64> = omega.iter().map(|w| exact(C64::new(0.0, *w))).collect();
        let set = VfSettings { order: 3, iterations: 30, zero_dc: false };
        let (rat, err) = fit(&omega, &samples, &set).unwrap();
        assert!(err < 1e-9, "fit error {err}");
        let mut poles: Vec<C64> = rat
            .poles
            .iter()
            .map(|p| match p {
                Pole::Real(r) => C64::new(*r, 0.0),
                Pole::Pair(z) => *z,
            })
            .collect();
        poles.sort_by(|a, b| a.im.partial_cmp(&b.im).unwrap());
        assert!((poles[0] - C64::new(-0.4, 0.0)).norm() < 1e-7);
        assert!((poles[1] - C64::new(-0.4, (1.0f64 - 0.16).sqrt())).norm() < 1e-7);
        // Off-grid evaluation, including outside the band.
        for w in [0.0, 0.011, 7.0, 40.0] {
            let s = C64::new(0.0, w);
            assert!((rat.eval(s) - exact(s)).norm() < 1e-7 * (1.0 + exact(s).norm()));
        }
    }
}
