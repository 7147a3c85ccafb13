//! Matrix (MIMO) state-space model of the radiation memory with poles common to all kernels,
//! for coupled multi-body databases.
//!
//! Why: in a coupled database the inter-body kernels are dominated by waves radiated by one body
//! and arriving at another 100–800 m away (delays of 10–300 s, dispersive). A low-order rational
//! fit per kernel cannot follow them (thousands of kernels miss by > 5 %), and a per-kernel
//! relative error is meaningless for tiny off-diagonal kernels. Here the whole n_b × n_b transfer
//! matrix K(iω) = B(ω) + iω(A(ω) − A∞) is fitted at once,
//!
//! K(s) ≈ Σ_n R_n / (s − p_n)  (+ conjugates for complex p_n),  s = iω,
//!
//! with one set of stable poles p_n shared by all entries and symmetric residue matrices R_n.
//!
//! Identification: fast relaxed vector fitting (Gustavsen 2006; Deschrijver et al. 2008). The
//! entries are made dimensionless, S K S with S = diag(1/√max_ω|K_ii|), and only the
//! n_b(n_b + 1)/2 entries i ≤ j are fitted (off-diagonal ones weighted √2, so that the least
//! squares minimise the Frobenius norm of the scaled matrix). In each pole-relocation step the
//! per-entry residues are eliminated by projecting on the orthogonal complement of the (common)
//! basis matrix, so the pole least-squares problem is one (N+1)×(N+1) system assembled with two
//! matrix products, whatever the number of entries. Relocated poles are reflected into the left
//! half-plane (stability by construction) and kept at least `min_pole_damping` from the
//! imaginary axis (no resonance narrower than the data can determine); K(0) = 0 is imposed as
//! an extra equation. Residues
//! for the final poles come from one least-squares solve with all entries as right-hand sides.
//!
//! Realisation (Gilbert): each residue matrix is factorised by SVD, R_n = U Σ Vᴴ, and the
//! directions whose peak contribution σ_k/|Re p_n| is below `rank_tolerance` × max_ω‖S K S‖₂ are
//! dropped, so pole n carries r_n ≤ n_b (complex) states z with ż = p z + Vᴴ S⁻¹ v and force
//! S⁻¹ U Σ z (2 Re(·) for a conjugate pair: the conjugate subsystem's output is the conjugate).
//! Each complex state is stepped exactly for a piecewise-linear velocity (first-order hold, as
//! the per-kernel model of [`super::statespace`]), so a step costs O(states × n_b) and does not
//! depend on the memory length.

use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

use super::data::RadiationData;
use super::vecfit::{self, Pole};
use crate::C64;
use crate::error::{Error, Result};

/// Options of the common-pole matrix fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatrixFitOptions {
    /// Number of common conjugate pole pairs (each may turn real during relocation).
    pub pole_pairs: usize,
    /// Pole-relocation iterations.
    pub iterations: usize,
    /// Residue directions with peak contribution below this fraction of max_ω‖S K S‖₂ are
    /// dropped in the realisation.
    pub rank_tolerance: f64,
    /// Accepted matrix-norm fit error over the database band (see [`MatrixFitError`]); the fit
    /// is kept when exceeded, and the caller reports it.
    pub target_error: f64,
    /// Impose K(0) = 0.
    pub zero_dc: bool,
    /// Smallest pole damping −Re p [rad/s]: relocated poles closer to the imaginary axis are
    /// moved to Re p = −this. A pole of damping δ is a resonance of half-width δ in ω and a
    /// memory of ~1/δ s; the data cannot determine narrower features than their frequency step,
    /// and narrower fitted ones swing between the data points (non-passive).
    pub min_pole_damping: f64,
    /// Weight of the data at frequencies listed in `knots` relative to the others (1: none).
    pub knot_weight: f64,
}

impl Default for MatrixFitOptions {
    fn default() -> Self {
        Self {
            pole_pairs: 40,
            iterations: 12,
            rank_tolerance: 2e-4,
            target_error: 0.03,
            zero_dc: true,
            min_pole_damping: 0.02,
            knot_weight: 1.0,
        }
    }
}

/// Matrix-norm errors of a fit, in the scaled (dimensionless) space S K S.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatrixFitError {
    /// max_ω ‖S(K_fit − K)S‖_F / max_ω ‖S K S‖_F over the frequencies considered.
    pub matrix: f64,
    /// Worst body-pair block (p, q): max_ω ‖ΔK_pq‖_F / √(max_ω‖K_pp‖_F · max_ω‖K_qq‖_F).
    pub block: f64,
    /// The body pair (p, q) of `block` (6 DOFs per body).
    pub block_pair: (usize, usize),
}

/// One common pole with its truncated residue factors (physical units).
#[derive(Debug, Clone)]
struct PoleTerm {
    /// Pole [rad/s]; for a pair the one with Im > 0.
    pole: C64,
    /// A real pole (no conjugate partner).
    real: bool,
    /// Force factor S⁻¹ U Σ (n_b × r).
    output: DMatrix<C64>,
    /// Velocity factor Vᴴ S⁻¹ (r × n_b).
    input: DMatrix<C64>,
}

/// The fitted matrix memory K(s) ≈ Σ_n output_n (s − p_n)⁻¹ input_n (+ conjugates).
#[derive(Debug, Clone)]
pub struct MatrixMemory {
    n_dof: usize,
    terms: Vec<PoleTerm>,
    /// Least-squares error ‖f_fit − f‖/‖f‖ over all fitted samples before rank truncation.
    ls_error: f64,
    /// The target of [`MatrixFitOptions::target_error`].
    target: f64,
}

impl MatrixMemory {
    /// Fits K(iω) = B + iω(A − A∞) of `data` (all entries) with common poles; the starting
    /// poles are spread over the data up to `omega_band` [rad/s] (the database band, without a
    /// continuation).
    pub fn fit(
        data: &RadiationData,
        a_inf: &DMatrix<f64>,
        omega_band: f64,
        knots: &[f64],
        opts: &MatrixFitOptions,
    ) -> Result<Self> {
        let n = data.n_dof();
        if a_inf.nrows() != n || a_inf.ncols() != n {
            return Err(Error::input("matrix fit", "a_inf", format!("must be {n}x{n}")));
        }
        if opts.pole_pairs == 0 || opts.iterations == 0 || !(opts.rank_tolerance >= 0.0) {
            return Err(Error::input(
                "matrix fit options",
                "pole_pairs/iterations",
                "need >= 1 and rank_tolerance >= 0",
            ));
        }
        let scale = dof_scale(data, a_inf);
        let entries: Vec<(usize, usize)> = (0..n).flat_map(|j| (0..=j).map(move |i| (i, j))).collect();
        let weight = |i: usize, j: usize| if i == j { 1.0 } else { std::f64::consts::SQRT_2 };
        let omega = data.omega();
        let f = DMatrix::from_fn(omega.len(), entries.len(), |k, m| {
            let (i, j) = entries[m];
            let a = &data.added_mass()[k];
            let z = C64::new(data.damping()[k][(i, j)], omega[k] * (a[(i, j)] - a_inf[(i, j)]));
            let at_knot = knots.iter().any(|w| (w - omega[k]).abs() <= 1e-9 * omega[k]);
            z * (scale[i] * scale[j] * weight(i, j) * if at_knot { opts.knot_weight } else { 1.0 })
        });
        let row_weight: Vec<f64> = omega
            .iter()
            .map(|&x| if knots.iter().any(|w| (w - x).abs() <= 1e-9 * x) { opts.knot_weight } else { 1.0 })
            .collect();
        let (poles, coeffs, ls_error) = fit_common(omega, &row_weight, &f, omega_band, opts)?;
        let peak =
            (0..omega.len()).map(|k| f.row(k).iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt()).fold(0.0, f64::max);
        let mut terms = Vec::with_capacity(poles.len());
        let mut col = 0;
        for p in &poles {
            let width = p.n_basis();
            let residue = DMatrix::from_fn(n, n, |r, c| {
                let (i, j) = (r.min(c), r.max(c));
                let x = coeffs.column(j * (j + 1) / 2 + i);
                let v = if width == 1 { C64::new(x[col], 0.0) } else { C64::new(x[col], x[col + 1]) };
                v / weight(i, j)
            });
            col += width;
            let (pole, real) = match *p {
                Pole::Real(a) => (C64::new(a, 0.0), true),
                Pole::Pair(z) => (z, false),
            };
            if let Some(t) = truncate(pole, real, &residue, &scale, opts.rank_tolerance * peak) {
                terms.push(t);
            }
        }
        Ok(Self { n_dof: n, terms, ls_error, target: opts.target_error })
    }

    /// Number of body DOFs n_b.
    pub fn n_dof(&self) -> usize {
        self.n_dof
    }

    /// Number of common poles kept (a pair counts once).
    pub fn n_poles(&self) -> usize {
        self.terms.len()
    }

    /// Number of real states (2 per complex state of a pair, 1 per state of a real pole).
    pub fn n_states(&self) -> usize {
        self.terms.iter().map(|t| t.input.nrows() * if t.real { 1 } else { 2 }).sum()
    }

    /// Poles (pairs listed once with Im > 0) [rad/s] and their ranks.
    pub fn poles(&self) -> Vec<(C64, usize)> {
        self.terms.iter().map(|t| (t.pole, t.input.nrows())).collect()
    }

    /// Least-squares error over all fitted samples before rank truncation (scaled entries).
    pub fn ls_error(&self) -> f64 {
        self.ls_error
    }

    /// Accepted matrix-norm error over the database band (from the fit options).
    pub fn target_error(&self) -> f64 {
        self.target
    }

    /// K_fit(iω) (n_b × n_b) [units of B].
    pub fn transfer(&self, omega: f64) -> DMatrix<C64> {
        let s = C64::new(0.0, omega);
        let mut k = DMatrix::from_element(self.n_dof, self.n_dof, C64::new(0.0, 0.0));
        for t in &self.terms {
            let mut out = t.output.clone();
            for (mut c, scale) in out.column_iter_mut().zip(std::iter::repeat(1.0 / (s - t.pole))) {
                c *= scale;
            }
            k.gemm(C64::new(1.0, 0.0), &out, &t.input, C64::new(1.0, 0.0));
            if !t.real {
                let mut out = t.output.map(|z| z.conj());
                let scale = 1.0 / (s - t.pole.conj());
                out.iter_mut().for_each(|z| *z *= scale);
                k.gemm(C64::new(1.0, 0.0), &out, &t.input.map(|z| z.conj()), C64::new(1.0, 0.0));
            }
        }
        k
    }

    /// Matrix-norm errors against `data` on its frequencies with indices `range`.
    pub fn errors(&self, data: &RadiationData, a_inf: &DMatrix<f64>, range: std::ops::Range<usize>) -> MatrixFitError {
        let n = self.n_dof;
        let scale = dof_scale(data, a_inf);
        let n_body = n.div_ceil(6);
        let mut peak = 0.0f64;
        let mut err = 0.0f64;
        let mut blk_peak = DMatrix::<f64>::zeros(n_body, n_body);
        let mut blk_err = DMatrix::<f64>::zeros(n_body, n_body);
        for k in range {
            let w = data.omega()[k];
            let fit = self.transfer(w);
            let (a, b) = (&data.added_mass()[k], &data.damping()[k]);
            let mut tot = (0.0, 0.0);
            let mut blk = vec![(0.0, 0.0); n_body * n_body];
            for j in 0..n {
                for i in 0..n {
                    let s = scale[i] * scale[j];
                    let z = C64::new(b[(i, j)], w * (a[(i, j)] - a_inf[(i, j)])) * s;
                    let d = (fit[(i, j)] * s - z).norm_sqr();
                    tot = (tot.0 + z.norm_sqr(), tot.1 + d);
                    let e = &mut blk[i / 6 + n_body * (j / 6)];
                    *e = (e.0 + z.norm_sqr(), e.1 + d);
                }
            }
            peak = peak.max(tot.0.sqrt());
            err = err.max(tot.1.sqrt());
            for q in 0..n_body {
                for p in 0..n_body {
                    let e = blk[p + n_body * q];
                    blk_peak[(p, q)] = blk_peak[(p, q)].max(e.0.sqrt());
                    blk_err[(p, q)] = blk_err[(p, q)].max(e.1.sqrt());
                }
            }
        }
        let mut out =
            MatrixFitError { matrix: if peak > 0.0 { err / peak } else { 0.0 }, block: 0.0, block_pair: (0, 0) };
        for q in 0..n_body {
            for p in 0..n_body {
                let den = (blk_peak[(p, p)] * blk_peak[(q, q)]).sqrt();
                let e = if den > 0.0 { blk_err[(p, q)] / den } else { 0.0 };
                if e > out.block {
                    (out.block, out.block_pair) = (e, (p, q));
                }
            }
        }
        out
    }

    /// Discrete-time memory for step `dt` \[s\] (first-order-hold exact).
    pub(crate) fn discretize(&self, dt: f64) -> DenseStepper {
        let n = self.n_dof;
        let n_s: usize = self.terms.iter().map(|t| t.input.nrows()).sum();
        let mut st = DenseStepper {
            n_dof: n,
            input_re: DMatrix::zeros(n_s, n),
            input_im: DMatrix::zeros(n_s, n),
            output_re: DMatrix::zeros(n, n_s),
            output_im: DMatrix::zeros(n, n_s),
            phi: Vec::with_capacity(n_s),
            g0: Vec::with_capacity(n_s),
            g1: Vec::with_capacity(n_s),
            z_re: vec![0.0; n_s],
            z_im: vec![0.0; n_s],
            w_re: vec![0.0; n_s],
            w_im: vec![0.0; n_s],
            v_cached: None,
            n_real_states: self.n_states(),
        };
        let mut row = 0;
        for t in &self.terms {
            let x = t.pole * dt;
            let (f1, f2) = (super::statespace::phi1(x), super::statespace::phi2(x));
            let factor = if t.real { 1.0 } else { 2.0 };
            for k in 0..t.input.nrows() {
                st.phi.push(x.exp());
                st.g0.push((f1 - f2) * dt);
                st.g1.push(f2 * dt);
                for c in 0..n {
                    st.input_re[(row, c)] = t.input[(k, c)].re;
                    st.input_im[(row, c)] = t.input[(k, c)].im;
                    // μ = factor · Re(output z): store factor · (Re, −Im) of the output row.
                    st.output_re[(c, row)] = factor * t.output[(c, k)].re;
                    st.output_im[(c, row)] = -factor * t.output[(c, k)].im;
                }
                row += 1;
            }
        }
        st
    }
}

/// S_i = 1/√max_ω|K_ii| (1 where K_ii vanishes).
fn dof_scale(data: &RadiationData, a_inf: &DMatrix<f64>) -> Vec<f64> {
    (0..data.n_dof())
        .map(|i| {
            let peak = data.kernel_samples(i, i, a_inf[(i, i)]).iter().map(|z| z.norm()).fold(0.0, f64::max);
            if peak > 0.0 { 1.0 / peak.sqrt() } else { 1.0 }
        })
        .collect()
}

/// SVD truncation of a (scaled) residue matrix to the directions with peak contribution
/// σ/|Re p| above `threshold`; None when nothing is left.
fn truncate(pole: C64, real: bool, residue: &DMatrix<C64>, scale: &[f64], threshold: f64) -> Option<PoleTerm> {
    let svd = residue.clone().svd(true, true);
    let (u, v_t) = (svd.u.as_ref()?, svd.v_t.as_ref()?);
    let keep: Vec<usize> =
        (0..svd.singular_values.len()).filter(|&k| svd.singular_values[k] / pole.re.abs() > threshold).collect();
    if keep.is_empty() {
        return None;
    }
    let n = residue.nrows();
    let output = DMatrix::from_fn(n, keep.len(), |i, c| u[(i, keep[c])] * (svd.singular_values[keep[c]] / scale[i]));
    let input = DMatrix::from_fn(keep.len(), n, |c, j| v_t[(keep[c], j)] / scale[j]);
    Some(PoleTerm { pole, real, output, input })
}

/// Common-pole vector fit of the columns of `f` (K frequencies × M entries). Returns the poles,
/// the basis coefficients (N × M, the basis of [`vecfit`]) and the relative LS error.
fn fit_common(
    omega: &[f64],
    weight: &[f64],
    f: &DMatrix<C64>,
    band: f64,
    opts: &MatrixFitOptions,
) -> Result<(Vec<Pole>, DMatrix<f64>, f64)> {
    let s: Vec<C64> = omega.iter().map(|w| C64::new(0.0, *w)).collect();
    let mut poles =
        vecfit::initial_poles(&[omega[0], band.min(*omega.last().expect("non-empty"))], 2 * opts.pole_pairs);
    let f_norm = f.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    if f_norm == 0.0 {
        return Err(Error::Numerical("matrix fit: all kernels vanish".into()));
    }
    let mut best: Option<(Vec<Pole>, DMatrix<f64>, f64)> = None;
    for it in 0..opts.iterations {
        match relocate(&s, weight, f, &poles, opts.zero_dc) {
            Ok(p) => poles = p.into_iter().map(|p| damp(p, opts.min_pole_damping)).collect(),
            Err(e) if it == 0 => return Err(e),
            Err(_) => break,
        }
        let coeffs = residues(&s, weight, f, &poles, opts.zero_dc)?;
        let fit = basis_matrix(&poles, &s, weight) * coeffs.map(|c| C64::new(c, 0.0));
        let err = (fit - f).iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt() / f_norm;
        if best.as_ref().is_none_or(|b| err < b.2) {
            best = Some((poles.clone(), coeffs, err));
        }
    }
    best.ok_or_else(|| Error::Numerical("matrix fit: no iteration".into()))
}

/// The pole with Re p ≤ −δ.
fn damp(p: Pole, delta: f64) -> Pole {
    match p {
        Pole::Real(a) => Pole::Real(a.min(-delta)),
        Pole::Pair(z) => Pole::Pair(C64::new(z.re.min(-delta), z.im)),
    }
}

/// Basis functions φ_n(s_k) (K × N).
fn basis_matrix(poles: &[Pole], s: &[C64], weight: &[f64]) -> DMatrix<C64> {
    let n: usize = poles.iter().map(|p| p.n_basis()).sum();
    let mut out = DMatrix::from_element(s.len(), n, C64::new(0.0, 0.0));
    let mut row = Vec::with_capacity(n);
    for (k, sk) in s.iter().enumerate() {
        row.clear();
        vecfit::basis(poles, *sk, &mut row);
        for (c, v) in row.iter().enumerate() {
            out[(k, c)] = *v * weight[k];
        }
    }
    out
}

/// Real least-squares rows of the residue problem: Re and Im of each frequency, interleaved,
/// plus the weighted K(0) = 0 row.
fn real_rows(phi: &DMatrix<C64>, poles: &[Pole], zero_dc: bool) -> DMatrix<f64> {
    let (k, n) = phi.shape();
    let rows = 2 * k + usize::from(zero_dc);
    let mut a = DMatrix::zeros(rows, n);
    for r in 0..k {
        for c in 0..n {
            a[(2 * r, c)] = phi[(r, c)].re;
            a[(2 * r + 1, c)] = phi[(r, c)].im;
        }
    }
    if zero_dc {
        let mut dc = Vec::with_capacity(n);
        vecfit::basis(poles, C64::new(0.0, 0.0), &mut dc);
        let w = (k as f64).sqrt();
        for c in 0..n {
            a[(2 * k, c)] = w * dc[c].re;
        }
    }
    a
}

/// Orthonormal basis of the column space of `a` (column-scaled SVD, rank by 1e-12 σ_max).
fn column_space(a: &DMatrix<f64>) -> DMatrix<f64> {
    let mut a = a.clone();
    for mut c in a.column_iter_mut() {
        let n = c.norm();
        if n > 0.0 {
            c.unscale_mut(n);
        }
    }
    let svd = a.svd(true, false);
    let u = svd.u.expect("requested");
    let top = svd.singular_values.max();
    let keep: Vec<usize> = (0..svd.singular_values.len()).filter(|&i| svd.singular_values[i] > 1e-12 * top).collect();
    DMatrix::from_fn(u.nrows(), keep.len(), |r, c| u[(r, keep[c])])
}

/// One relaxed pole-relocation step with the residues eliminated (module documentation):
/// minimise Σ_m ‖P⊥ X_m x‖² subject to Re Σ_k σ(s_k) = K, x = (c̃, d̃).
fn relocate(s: &[C64], weight: &[f64], f: &DMatrix<C64>, poles: &[Pole], zero_dc: bool) -> Result<Vec<Pole>> {
    let (nk, nm) = f.shape();
    // Row k carries weight w_k: w_k Σ c φ − (w_k f) σ, with f already weighted.
    let phi = basis_matrix(poles, s, &vec![1.0; s.len()]);
    let n = phi.ncols();
    let q = column_space(&real_rows(&basis_matrix(poles, s, weight), poles, zero_dc));
    let nq = q.ncols();
    let tilde = |k: usize, j: usize| if j < n { phi[(k, j)] } else { C64::new(1.0, 0.0) };
    // Σ_m X_mᵀX_m = Σ_k (Σ_m |f_mk|²) Re(conj φ̃_j φ̃_l).
    let wk: Vec<f64> = (0..nk).map(|k| f.row(k).iter().map(|z| z.norm_sqr()).sum()).collect();
    let mut g = DMatrix::from_fn(n + 1, n + 1, |j, l| {
        (0..nk).map(|k| wk[k] * (tilde(k, j).conj() * tilde(k, l)).re).sum::<f64>()
    });
    // Y = T F: Y[(i, j), m] = (U_iᵀ X_m)_j up to sign, F = [Re f; Im f].
    let t = DMatrix::from_fn(nq * (n + 1), 2 * nk, |row, c| {
        let (i, j) = (row / (n + 1), row % (n + 1));
        let k = c % nk;
        let (ur, ui, p) = (q[(2 * k, i)], q[(2 * k + 1, i)], tilde(k, j));
        if c < nk { ur * p.re + ui * p.im } else { -ur * p.im + ui * p.re }
    });
    let ff = DMatrix::from_fn(2 * nk, nm, |r, m| if r < nk { f[(r, m)].re } else { f[(r - nk, m)].im });
    // Σ_m Y_mᵀY_m, in column chunks of F (bounded memory, parallel).
    let chunks: Vec<usize> = (0..nm).step_by(64).collect();
    let g2 = chunks
        .into_par_iter()
        .map(|c0| {
            let y = &t * ff.columns(c0, 64.min(nm - c0));
            let mut acc = DMatrix::<f64>::zeros(n + 1, n + 1);
            for i in 0..nq {
                let yi = y.rows(i * (n + 1), n + 1);
                acc += yi * yi.transpose();
            }
            acc
        })
        .reduce(|| DMatrix::zeros(n + 1, n + 1), |a, b| a + b);
    g -= g2;
    let g = (&g + g.transpose()) * 0.5;
    let rho = DVector::from_fn(n + 1, |j, _| (0..nk).map(|k| tilde(k, j).re).sum::<f64>());
    let x = constrained_minimum(&g, &rho, nk as f64)?;
    let mut d = x[n];
    if d.abs() < 1e-8 {
        d = 1e-8f64.copysign(d);
    }
    let c_tilde: Vec<f64> = (0..n).map(|m| x[m] / d).collect();
    // Schur with an iteration limit (the plain eigenvalue routine may not return).
    let a = vecfit::sigma_zero_matrix(poles, &c_tilde);
    let schur = nalgebra::Schur::try_new(a, 1e-14, 10_000)
        .ok_or_else(|| Error::Numerical("matrix fit: pole relocation eigenvalues did not converge".into()))?;
    Ok(vecfit::poles_from_eigenvalues(schur.complex_eigenvalues().as_slice(), n))
}

/// argmin xᵀ G x subject to ρᵀx = c (G symmetric positive semi-definite): x = c G⁺ρ / (ρᵀG⁺ρ),
/// with G diagonally scaled and its eigenvalues floored at 1e-14 λ_max.
fn constrained_minimum(g: &DMatrix<f64>, rho: &DVector<f64>, c: f64) -> Result<DVector<f64>> {
    let d: Vec<f64> = (0..g.nrows()).map(|i| if g[(i, i)] > 0.0 { 1.0 / g[(i, i)].sqrt() } else { 1.0 }).collect();
    let gs = DMatrix::from_fn(g.nrows(), g.ncols(), |i, j| d[i] * g[(i, j)] * d[j]);
    let rs = DVector::from_fn(rho.len(), |i, _| d[i] * rho[i]);
    let eig = nalgebra::SymmetricEigen::new(gs);
    let top = eig.eigenvalues.iter().copied().fold(0.0, f64::max);
    let floor = 1e-14 * top.max(1e-300);
    let proj = eig.eigenvectors.transpose() * &rs;
    let scaled = DVector::from_fn(proj.len(), |k, _| proj[k] / eig.eigenvalues[k].max(floor));
    let y = &eig.eigenvectors * scaled;
    let den = rs.dot(&y);
    if !(den.is_finite() && den != 0.0) {
        return Err(Error::Numerical("matrix fit: degenerate pole relocation".into()));
    }
    let x = DVector::from_fn(y.len(), |i, _| d[i] * y[i] * c / den);
    Ok(x)
}

/// Basis coefficients for fixed poles, all entries at once (column-scaled SVD least squares).
fn residues(s: &[C64], weight: &[f64], f: &DMatrix<C64>, poles: &[Pole], zero_dc: bool) -> Result<DMatrix<f64>> {
    let (nk, nm) = f.shape();
    let mut a = real_rows(&basis_matrix(poles, s, weight), poles, zero_dc);
    let rhs = DMatrix::from_fn(a.nrows(), nm, |r, m| match (r / 2, r % 2) {
        (k, 0) if k < nk => f[(k, m)].re,
        (k, 1) if k < nk => f[(k, m)].im,
        _ => 0.0,
    });
    let norms: Vec<f64> = a.column_iter().map(|c| c.norm()).collect();
    for (mut c, n) in a.column_iter_mut().zip(&norms) {
        if *n > 0.0 {
            c.unscale_mut(*n);
        }
    }
    let svd = a.svd(true, true);
    let eps = 1e-13 * svd.singular_values.max();
    let mut x = svd.solve(&rhs, eps).map_err(|e| Error::Numerical(format!("matrix fit: {e}")))?;
    for (mut r, n) in x.row_iter_mut().zip(&norms) {
        if *n > 0.0 {
            r.unscale_mut(*n);
        }
    }
    Ok(x)
}

/// All states of a [`MatrixMemory`] discretised for one time step; complex states stored as
/// separate real and imaginary parts, input and output factors as S × n_b real matrices.
#[derive(Debug, Clone)]
pub(crate) struct DenseStepper {
    n_dof: usize,
    input_re: DMatrix<f64>,
    input_im: DMatrix<f64>,
    /// n_b × S: factor · Re and −factor · Im of the output factors (column = state).
    output_re: DMatrix<f64>,
    output_im: DMatrix<f64>,
    phi: Vec<C64>,
    g0: Vec<C64>,
    g1: Vec<C64>,
    z_re: Vec<f64>,
    z_im: Vec<f64>,
    /// w = input · v for the velocity `v_cached`.
    w_re: Vec<f64>,
    w_im: Vec<f64>,
    v_cached: Option<Vec<f64>>,
    n_real_states: usize,
}

impl DenseStepper {
    /// Number of real states.
    pub fn n_states(&self) -> usize {
        self.n_real_states
    }

    /// w = input · v (cached for the last velocity).
    fn project(&mut self, v: &[f64]) {
        if self.v_cached.as_deref() == Some(v) {
            return;
        }
        self.w_re.fill(0.0);
        self.w_im.fill(0.0);
        for (c, &vc) in v.iter().enumerate().take(self.n_dof) {
            if vc == 0.0 {
                continue;
            }
            let (cr, ci) = (self.input_re.column(c), self.input_im.column(c));
            for ((w, x), (wi, xi)) in self.w_re.iter_mut().zip(cr.iter()).zip(self.w_im.iter_mut().zip(ci.iter())) {
                *w += x * vc;
                *wi += xi * vc;
            }
        }
        match &mut self.v_cached {
            Some(c) => c.copy_from_slice(v),
            None => self.v_cached = Some(v.to_vec()),
        }
    }

    /// Adds μ = Re(output z) to `out`.
    fn add_force(&self, out: &mut [f64]) {
        let out = &mut out[..self.n_dof];
        for k in 0..self.z_re.len() {
            let (zr, zi) = (self.z_re[k], self.z_im[k]);
            let (a, b) = (self.output_re.column(k), self.output_im.column(k));
            for ((o, x), y) in out.iter_mut().zip(a.iter()).zip(b.iter()) {
                *o += x * zr + y * zi;
            }
        }
    }

    /// z ← Φ z + Γ₀ w(v_n); adds μ̂ = Re(output z) to `mu_hat`.
    pub fn predict(&mut self, v_body: &[f64], mu_hat: &mut [f64]) {
        self.project(v_body);
        for k in 0..self.phi.len() {
            let z = C64::new(self.z_re[k], self.z_im[k]);
            let w = C64::new(self.w_re[k], self.w_im[k]);
            let z = self.phi[k] * z + self.g0[k] * w;
            (self.z_re[k], self.z_im[k]) = (z.re, z.im);
        }
        self.add_force(mu_hat);
    }

    /// z ← z + Γ₁ w(v_{n+1}).
    pub fn correct(&mut self, v_body_new: &[f64]) {
        self.project(v_body_new);
        for k in 0..self.phi.len() {
            let d = self.g1[k] * C64::new(self.w_re[k], self.w_im[k]);
            self.z_re[k] += d.re;
            self.z_im[k] += d.im;
        }
    }

    /// Adds the current memory force to `out`.
    pub fn force(&self, out: &mut [f64]) {
        self.add_force(out);
    }

    /// Feed-through Re(output Γ₁ input) added to `g` (n_b × n_b).
    pub fn add_feedthrough(&self, g: &mut DMatrix<f64>) {
        for k in 0..self.phi.len() {
            let g1 = self.g1[k];
            for j in 0..self.n_dof {
                let w = g1 * C64::new(self.input_re[(k, j)], self.input_im[(k, j)]);
                for i in 0..self.n_dof {
                    // Re(out · w) with out = (output_re − i output_im)/factor·factor.
                    g[(i, j)] += self.output_re[(i, k)] * w.re + self.output_im[(i, k)] * w.im;
                }
            }
        }
    }

    /// Zeroes the states.
    pub fn reset(&mut self) {
        self.z_re.fill(0.0);
        self.z_im.fill(0.0);
        self.v_cached = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 3 × 3 symmetric K(s) = Σ R_n/(s − p_n) + c.c. with two pairs and one real pole.
    fn exact(s: C64) -> DMatrix<C64> {
        let poles = [C64::new(-0.1, 0.8), C64::new(-0.3, 1.7)];
        let r1 =
            DMatrix::from_row_slice(3, 3, &[2.0, 0.5, 0.1, 0.5, 1.0, 0.2, 0.1, 0.2, 0.6]).map(|x| C64::new(x, 0.3 * x));
        let r2 = DMatrix::from_row_slice(3, 3, &[1.0, -0.4, 0.0, -0.4, 1.5, 0.3, 0.0, 0.3, 0.8])
            .map(|x| C64::new(0.5 * x, -x));
        let r3 =
            DMatrix::from_row_slice(3, 3, &[0.5, 0.1, 0.1, 0.1, 0.4, 0.0, 0.1, 0.0, 0.3]).map(|x| C64::new(x, 0.0));
        let mut k = r3 / (s + 0.6);
        for (p, r) in poles.iter().zip([r1, r2]) {
            k += &r / (s - p) + r.map(|z| z.conj()) / (s - p.conj());
        }
        k
    }

    /// The exact rational function sampled as radiation data (A∞ = 10 everywhere) on 0.02–3 rad/s
    /// and fitted with its own number of poles.
    fn fitted_exact() -> MatrixMemory {
        let omega: Vec<f64> = (1..=150).map(|k| 0.02 * k as f64).collect();
        let n = 3;
        let a_inf = DMatrix::from_element(n, n, 10.0);
        let (added, damping): (Vec<_>, Vec<_>) = omega
            .iter()
            .map(|w| {
                let k = exact(C64::new(0.0, *w));
                (DMatrix::from_fn(n, n, |i, j| a_inf[(i, j)] + k[(i, j)].im / w), k.map(|z| z.re))
            })
            .unzip();
        let data = RadiationData::new(omega, added, damping, Some(a_inf.clone())).unwrap();
        let opts = MatrixFitOptions {
            pole_pairs: 3,
            iterations: 20,
            rank_tolerance: 0.0,
            zero_dc: false,
            ..Default::default()
        };
        MatrixMemory::fit(&data, &a_inf, 3.0, &[], &opts).unwrap()
    }

    #[test]
    fn recovers_exact_matrix_rational_function() {
        let m = fitted_exact();
        assert!(m.ls_error() < 1e-8, "LS error {}", m.ls_error());
        for w in [0.0, 0.37, 1.1, 5.0, 30.0] {
            let d = (m.transfer(w) - exact(C64::new(0.0, w))).norm();
            assert!(d < 1e-6 * (1.0 + exact(C64::new(0.0, w)).norm()), "ω = {w}: {d}");
        }
    }

    /// Discrete stepping: a constant velocity v drives the memory force to K(0) v, and the
    /// feed-through is the part of the step response that responds within the step.
    #[test]
    fn stepper_reaches_static_response() {
        let m = fitted_exact();
        let n = 3;
        let mut st = m.discretize(0.05);
        let v = [1.0, -0.5, 2.0];
        let mut mu = vec![0.0; n];
        for _ in 0..4000 {
            mu.fill(0.0);
            st.predict(&v, &mut mu);
            st.correct(&v);
        }
        mu.fill(0.0);
        st.force(&mut mu);
        let k0 = m.transfer(0.0);
        for i in 0..n {
            let expect: f64 = (0..n).map(|j| k0[(i, j)].re * v[j]).sum();
            assert!((mu[i] - expect).abs() < 1e-6 * (1.0 + expect.abs()), "{i}: {} against {expect}", mu[i]);
        }
    }
}
