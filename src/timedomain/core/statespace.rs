//! State-space approximation of the radiation memory, so that the per-step cost does not grow
//! with the memory length.
//!
//! Each non-negligible kernel transfer function K_ij(iω) = B_ij(ω) + iω(A_ij(ω) − A∞_ij) is
//! identified in the frequency domain by vector fitting (module `vecfit`) as a strictly proper
//! rational function with stable poles. The frequency-domain route is chosen over a Hankel/ERA
//! realisation of sampled k(t) because it fits the data that are actually given (no Fourier
//! truncation, no tail assumption), measures the error in the quantity the response depends on,
//! and enforces stability by construction; K(0) = 0 (no radiation damping at zero frequency) is
//! imposed as an extra equation by default. The order is the lowest in [min_order, max_order]
//! whose normalised error ‖K_fit − K‖₂/‖K‖₂ over the data frequencies meets the target (the best
//! order otherwise).
//!
//! Realisation: a real pole p gives one state ż = p z + v, k = c e^{pt}; a pair α ± iβ gives two
//! states with A = [[α, β], [−β, α]], b = (2, 0), c = (c₁, c₂), i.e. k(t) = 2e^{αt}(c₁ cos βt −
//! c₂ sin βt). Time stepping ([`MemoryStepper`]) is exact for a body velocity that is
//! piecewise linear over each step (first-order hold):
//!
//! z_{n+1} = Φ z_n + Γ₀ v_n + Γ₁ v_{n+1},  μ_{n+1} = C z_{n+1},
//!
//! with Φ = e^{Ah}, Γ₁ = h φ₂(Ah) b, Γ₀ = h (φ₁(Ah) − φ₂(Ah)) b, φ₁(x) = (eˣ − 1)/x,
//! φ₂(x) = (eˣ − 1 − x)/x². The term C Γ₁ v_{n+1} is linear in the unknown velocity and is
//! handled implicitly by the integrator as a constant damping-like matrix G = C Γ₁.
//!
//! Coupled multi-body databases use the common-pole matrix model of [`super::matrixfit`]
//! instead ([`RadiationModel::fit_matrix`]); its states live in the same [`MemoryStepper`].

use nalgebra::DMatrix;
use rayon::prelude::*;

use super::data::RadiationData;
use super::matrixfit::{DenseStepper, MatrixFitOptions, MatrixMemory};
use super::vecfit::{self, Pole, Rational, VfSettings};
use crate::C64;
use crate::error::{Error, Result};

/// Options of the kernel identification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Lowest and highest model order (number of states per kernel), 1 ≤ min ≤ max.
    pub min_order: usize,
    /// Highest model order tried (see `min_order`).
    pub max_order: usize,
    /// Accept the lowest order whose normalised error ‖K_fit − K‖₂/‖K‖₂ is at most this.
    pub target_error: f64,
    /// Pole-relocation iterations per order.
    pub iterations: usize,
    /// Kernel (i, j) is skipped when max_ω |K_ij| ≤ tol · √(max_ω |K_ii| · max_ω |K_jj|).
    pub skip_tolerance: f64,
    /// Impose K(0) = 0 (B(0) = 0 and finite a(0)).
    pub zero_dc: bool,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self { min_order: 2, max_order: 10, target_error: 0.01, iterations: 20, skip_tolerance: 1e-3, zero_dc: true }
    }
}

/// The fitted state-space model of one kernel (i, j): the force on body DOF i due to the
/// velocity history of body DOF j.
#[derive(Debug, Clone, PartialEq)]
pub struct KernelFit {
    /// Body DOF receiving the force.
    pub i: usize,
    /// Body DOF whose velocity history causes it.
    pub j: usize,
    /// Number of states.
    pub order: usize,
    /// ‖K_fit − K‖₂ / ‖K‖₂ over the data frequencies.
    pub fit_error: f64,
    rational: Rational,
}

impl KernelFit {
    /// K_fit(iω) [units of B].
    pub fn transfer(&self, omega: f64) -> C64 {
        self.rational.eval(C64::new(0.0, omega))
    }

    /// Fitted retardation function k_fit(t) = C e^{At} b for t ≥ 0.
    pub fn impulse(&self, t: f64) -> f64 {
        let mut k = 0.0;
        let mut c = self.rational.coeffs.iter();
        for p in &self.rational.poles {
            match *p {
                Pole::Real(a) => k += c.next().expect("one coefficient") * (a * t).exp(),
                Pole::Pair(z) => {
                    let (c1, c2) = (c.next().expect("two coefficients"), c.next().expect("two coefficients"));
                    let (s, co) = (z.im * t).sin_cos();
                    k += 2.0 * (z.re * t).exp() * (c1 * co - c2 * s);
                }
            }
        }
        k
    }

    /// Poles (each conjugate pair listed once with Im > 0) [rad/s].
    pub fn poles(&self) -> Vec<C64> {
        self.rational
            .poles
            .iter()
            .map(|p| match *p {
                Pole::Real(a) => C64::new(a, 0.0),
                Pole::Pair(z) => z,
            })
            .collect()
    }
}

/// Radiation model of n_b body DOFs: A∞ and the fitted memory, either per kernel
/// ([`RadiationModel::fit`]) or as one matrix model with common poles
/// ([`RadiationModel::fit_matrix`], for coupled databases).
#[derive(Debug, Clone)]
pub struct RadiationModel {
    a_inf: DMatrix<f64>,
    kernels: Vec<KernelFit>,
    skipped: Vec<(usize, usize)>,
    matrix: Option<MatrixMemory>,
}

impl RadiationModel {
    /// Fits every non-negligible kernel of `data` with the given A∞ (from the data or from
    /// [`super::retardation::kramers_kronig`]). Kernels are fitted in parallel.
    pub fn fit(data: &RadiationData, a_inf: &DMatrix<f64>, opts: &FitOptions) -> Result<Self> {
        let n = data.n_dof();
        if a_inf.nrows() != n || a_inf.ncols() != n {
            return Err(Error::input("radiation model", "a_inf", format!("must be {n}x{n}")));
        }
        if opts.min_order == 0 || opts.min_order > opts.max_order || opts.iterations == 0 {
            return Err(Error::input("fit options", "order", "need 1 <= min_order <= max_order, iterations >= 1"));
        }
        let samples = |i: usize, j: usize| data.kernel_samples(i, j, a_inf[(i, j)]);
        let peak = |v: &[C64]| v.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let diag: Vec<f64> = (0..n).map(|i| peak(&samples(i, i))).collect();
        let mut todo = Vec::new();
        let mut skipped = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let s = samples(i, j);
                let m = peak(&s);
                if m > 0.0 && m > opts.skip_tolerance * (diag[i] * diag[j]).sqrt() {
                    todo.push((i, j, s));
                } else {
                    skipped.push((i, j));
                }
            }
        }
        let kernels = todo
            .into_par_iter()
            .map(|(i, j, s)| {
                fit_kernel(data.omega(), &s, opts).map(|(order, fit_error, rational)| KernelFit {
                    i,
                    j,
                    order,
                    fit_error,
                    rational,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self { a_inf: a_inf.clone(), kernels, skipped, matrix: None })
    }

    /// Fits the whole kernel matrix of `data` with poles common to all entries (see
    /// [`super::matrixfit`]); no per-kernel fits. `omega_band` [rad/s]: top of the database band.
    /// `knots`: frequencies whose data carry [`MatrixFitOptions::knot_weight`].
    pub fn fit_matrix(
        data: &RadiationData,
        a_inf: &DMatrix<f64>,
        omega_band: f64,
        knots: &[f64],
        opts: &MatrixFitOptions,
    ) -> Result<Self> {
        let matrix = MatrixMemory::fit(data, a_inf, omega_band, knots, opts)?;
        Ok(Self { a_inf: a_inf.clone(), kernels: Vec::new(), skipped: Vec::new(), matrix: Some(matrix) })
    }

    /// The common-pole matrix model, when fitted with [`fit_matrix`](Self::fit_matrix).
    pub fn matrix(&self) -> Option<&MatrixMemory> {
        self.matrix.as_ref()
    }

    /// Number of body DOFs n_b.
    pub fn n_dof(&self) -> usize {
        self.a_inf.nrows()
    }

    /// Infinite-frequency added mass A∞ (n_b × n_b).
    pub fn a_inf(&self) -> &DMatrix<f64> {
        &self.a_inf
    }

    /// Fitted kernels, column-major order of (i, j).
    pub fn kernels(&self) -> &[KernelFit] {
        &self.kernels
    }

    /// Kernels judged negligible (taken as zero).
    pub fn skipped(&self) -> &[(usize, usize)] {
        &self.skipped
    }

    /// Total number of memory states.
    pub fn n_states(&self) -> usize {
        self.kernels.iter().map(|k| k.order).sum::<usize>() + self.matrix.as_ref().map_or(0, |m| m.n_states())
    }

    /// Largest normalised fit error over the kernels (0 without kernels, e.g. for a matrix
    /// model: see [`MatrixMemory::errors`]).
    pub fn max_fit_error(&self) -> f64 {
        self.kernels.iter().map(|k| k.fit_error).fold(0.0, f64::max)
    }

    /// The fitted K_ij(iω) (zero for skipped kernels; a matrix model evaluates the whole matrix,
    /// use [`MatrixMemory::transfer`] for many entries).
    pub fn transfer(&self, i: usize, j: usize, omega: f64) -> C64 {
        if let Some(m) = &self.matrix {
            return m.transfer(omega)[(i, j)];
        }
        self.kernels.iter().find(|k| k.i == i && k.j == j).map_or(C64::new(0.0, 0.0), |k| k.transfer(omega))
    }

    /// The n_b × n_b frequency-domain added mass and damping the fitted model represents at ω:
    /// A∞ + Im K_fit/ω and Re K_fit.
    pub fn hydro_at(&self, omega: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let mut a = self.a_inf.clone();
        let mut b = DMatrix::zeros(self.n_dof(), self.n_dof());
        for k in &self.kernels {
            let z = k.transfer(omega);
            b[(k.i, k.j)] = z.re;
            if omega > 0.0 {
                a[(k.i, k.j)] += z.im / omega;
            }
        }
        if let Some(m) = &self.matrix {
            let k = m.transfer(omega);
            b = k.map(|z| z.re);
            if omega > 0.0 {
                a += k.map(|z| z.im / omega);
            }
        }
        (a, b)
    }

    /// Passivity of the fitted memory on the frequencies `omega`: the radiation damping matrix
    /// Re K_fit(iω) (symmetric part) must be positive semi-definite, otherwise the memory can
    /// feed energy into the motion. The matrix is made dimensionless as S B S with
    /// S = diag(1/√max_ω B_ii), so that translations and rotations weigh alike. Returns
    /// (min_ω λ_min(S B S), ω at that minimum): a negative value flags a non-passive band, e.g.
    /// −0.1 is a negative damping of 10 % of the peak diagonal damping.
    pub fn passivity(&self, omega: &[f64]) -> (f64, f64) {
        let n = self.n_dof();
        let damping_at = |w: f64| {
            let mut b = DMatrix::<f64>::zeros(n, n);
            for k in &self.kernels {
                let re = k.transfer(w).re;
                b[(k.i, k.j)] += 0.5 * re;
                b[(k.j, k.i)] += 0.5 * re;
            }
            if let Some(m) = &self.matrix {
                let re = m.transfer(w).map(|z| z.re);
                b += (&re + re.transpose()) * 0.5;
            }
            b
        };
        let mut peak = vec![0.0f64; n];
        for &w in omega {
            let b = damping_at(w);
            for (i, p) in peak.iter_mut().enumerate() {
                *p = p.max(b[(i, i)].abs());
            }
        }
        let scale: Vec<f64> = peak.iter().map(|p| if *p > 0.0 { 1.0 / p.sqrt() } else { 0.0 }).collect();
        let (mut worst, mut at) = (0.0, omega.first().copied().unwrap_or(0.0));
        for &w in omega {
            let b = damping_at(w);
            let lo = DMatrix::from_fn(n, n, |i, j| scale[i] * b[(i, j)] * scale[j]).symmetric_eigenvalues().min();
            if lo < worst {
                (worst, at) = (lo, w);
            }
        }
        (worst, at)
    }

    /// Discrete-time memory for time step `dt` \[s\] (first-order-hold exact).
    pub fn discretize(&self, dt: f64) -> Result<MemoryStepper> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(Error::input("radiation model", "dt", "must be > 0"));
        }
        let mut m = MemoryStepper { n_dof: self.n_dof(), ..Default::default() };
        for k in &self.kernels {
            let mut c = k.rational.coeffs.iter().copied();
            for p in &k.rational.poles {
                match *p {
                    Pole::Real(a) => {
                        let x = C64::new(a * dt, 0.0);
                        let (e, f1, f2) = (x.exp(), phi1(x), phi2(x));
                        m.reals.push(RealBlock {
                            phi: e.re,
                            g0: dt * (f1 - f2).re,
                            g1: dt * f2.re,
                            c: c.next().expect("coefficient"),
                            input: k.j,
                            output: k.i,
                        });
                    }
                    Pole::Pair(z) => {
                        // g(A) = [[Re g(p), Im g(p)], [−Im g(p), Re g(p)]] for A = [[α, β], [−β, α]],
                        // applied to b = (2, 0).
                        let x = z * dt;
                        let (e, f1, f2) = (x.exp(), phi1(x), phi2(x));
                        let (g0, g1) = (dt * (f1 - f2), dt * f2);
                        m.pairs.push(PairBlock {
                            phi: [e.re, e.im],
                            g0: [2.0 * g0.re, -2.0 * g0.im],
                            g1: [2.0 * g1.re, -2.0 * g1.im],
                            c: [c.next().expect("coefficient"), c.next().expect("coefficient")],
                            input: k.j,
                            output: k.i,
                        });
                    }
                }
            }
        }
        m.z_real = vec![0.0; m.reals.len()];
        m.z_pair = vec![[0.0; 2]; m.pairs.len()];
        m.dense = self.matrix.as_ref().map(|x| x.discretize(dt));
        Ok(m)
    }
}

/// Order search for one kernel: the lowest order meeting the target, else the best.
fn fit_kernel(omega: &[f64], samples: &[C64], opts: &FitOptions) -> Result<(usize, f64, Rational)> {
    let mut best: Option<(usize, f64, Rational)> = None;
    for order in opts.min_order..=opts.max_order {
        let set = VfSettings { order, iterations: opts.iterations, zero_dc: opts.zero_dc };
        let (rat, err) = vecfit::fit(omega, samples, &set)?;
        if best.as_ref().is_none_or(|b| err < b.1) {
            best = Some((order, err, rat));
        }
        if err <= opts.target_error {
            break;
        }
    }
    Ok(best.expect("at least one order"))
}

/// φ₁(x) = (eˣ − 1)/x, by series for small |x|.
pub(super) fn phi1(x: C64) -> C64 {
    if x.norm() < 0.25 { series(x, 1) } else { (x.exp() - 1.0) / x }
}

/// φ₂(x) = (eˣ − 1 − x)/x², by series for small |x|.
pub(super) fn phi2(x: C64) -> C64 {
    if x.norm() < 0.25 { series(x, 2) } else { (x.exp() - 1.0 - x) / (x * x) }
}

/// Σ_{k≥0} x^k/(k+m)! to 18 terms (error < 0.25¹⁸/18! relative).
fn series(x: C64, m: u32) -> C64 {
    let mut term = C64::new(1.0 / (1..=m).map(f64::from).product::<f64>(), 0.0);
    let mut sum = term;
    for k in 1..18u32 {
        term = term * x / f64::from(k + m);
        sum += term;
    }
    sum
}

/// One real-pole state.
#[derive(Debug, Clone, Copy, Default)]
struct RealBlock {
    phi: f64,
    g0: f64,
    g1: f64,
    c: f64,
    input: usize,
    output: usize,
}

/// One conjugate-pair state block; Φ = [[φ₀, φ₁], [−φ₁, φ₀]].
#[derive(Debug, Clone, Copy, Default)]
struct PairBlock {
    phi: [f64; 2],
    g0: [f64; 2],
    g1: [f64; 2],
    c: [f64; 2],
    input: usize,
    output: usize,
}

/// All memory states of all kernels in one blocked structure, advanced in O(states) per step:
/// [`predict`](Self::predict) at the start of a step, [`correct`](Self::correct) once the new body
/// velocity is known.
#[derive(Debug, Clone, Default)]
pub struct MemoryStepper {
    n_dof: usize,
    reals: Vec<RealBlock>,
    pairs: Vec<PairBlock>,
    z_real: Vec<f64>,
    z_pair: Vec<[f64; 2]>,
    /// States of a common-pole matrix model.
    dense: Option<DenseStepper>,
}

impl MemoryStepper {
    /// Number of body DOFs n_b.
    pub fn n_dof(&self) -> usize {
        self.n_dof
    }

    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.reals.len() + 2 * self.pairs.len() + self.dense.as_ref().map_or(0, |d| d.n_states())
    }

    /// Feed-through G = C Γ₁ (n_b × n_b): μ_{n+1} = μ̂_{n+1} + G v_{n+1}.
    pub fn feedthrough(&self) -> DMatrix<f64> {
        let mut g = DMatrix::zeros(self.n_dof, self.n_dof);
        for b in &self.reals {
            g[(b.output, b.input)] += b.c * b.g1;
        }
        for b in &self.pairs {
            g[(b.output, b.input)] += b.c[0] * b.g1[0] + b.c[1] * b.g1[1];
        }
        if let Some(d) = &self.dense {
            d.add_feedthrough(&mut g);
        }
        g
    }

    /// Start of step n → n+1: z ← Φ z_n + Γ₀ v_n and μ̂ = C z (overwrites `mu_hat`), where
    /// `v_body` = v_n are the body velocities at the start of the step.
    #[inline]
    pub fn predict(&mut self, v_body: &[f64], mu_hat: &mut [f64]) {
        mu_hat.fill(0.0);
        for (b, z) in self.reals.iter().zip(self.z_real.iter_mut()) {
            let w = b.phi * *z + b.g0 * v_body[b.input];
            *z = w;
            mu_hat[b.output] += b.c * w;
        }
        for (b, z) in self.pairs.iter().zip(self.z_pair.iter_mut()) {
            let v = v_body[b.input];
            let w0 = b.phi[0] * z[0] + b.phi[1] * z[1] + b.g0[0] * v;
            let w1 = -b.phi[1] * z[0] + b.phi[0] * z[1] + b.g0[1] * v;
            *z = [w0, w1];
            mu_hat[b.output] += b.c[0] * w0 + b.c[1] * w1;
        }
        if let Some(d) = self.dense.as_mut() {
            d.predict(v_body, mu_hat);
        }
    }

    /// End of step: z_{n+1} = z + Γ₁ v_{n+1}.
    #[inline]
    pub fn correct(&mut self, v_body_new: &[f64]) {
        for (b, z) in self.reals.iter().zip(self.z_real.iter_mut()) {
            *z += b.g1 * v_body_new[b.input];
        }
        for (b, z) in self.pairs.iter().zip(self.z_pair.iter_mut()) {
            let v = v_body_new[b.input];
            z[0] += b.g1[0] * v;
            z[1] += b.g1[1] * v;
        }
        if let Some(d) = self.dense.as_mut() {
            d.correct(v_body_new);
        }
    }

    /// Current memory force μ = C z on the body DOFs (overwrites `out`).
    pub fn force(&self, out: &mut [f64]) {
        out.fill(0.0);
        for (b, z) in self.reals.iter().zip(&self.z_real) {
            out[b.output] += b.c * z;
        }
        for (b, z) in self.pairs.iter().zip(&self.z_pair) {
            out[b.output] += b.c[0] * z[0] + b.c[1] * z[1];
        }
        if let Some(d) = &self.dense {
            d.force(out);
        }
    }

    /// Zeroes all states (body at rest for all past time).
    pub fn reset(&mut self) {
        self.z_real.fill(0.0);
        self.z_pair.fill([0.0; 2]);
        if let Some(d) = self.dense.as_mut() {
            d.reset();
        }
    }
}
