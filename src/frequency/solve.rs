//! Frequency-domain solution: for every ω,
//! S(ω) = −ω²(M + A(ω)) + iω(C + B(ω) + B_lin) + K,  S(ω) x = F(ω, θ).
//!
//! The structure is a chain of girder nodes, so M, C, K are block tridiagonal (6×6 blocks) and
//! each pontoon's own hydrodynamic terms fall in the diagonal blocks. Per frequency the block LU
//! is computed once and solved for unit loads at the 6P pontoon DOFs, G = S⁻¹P. Inter-pontoon
//! terms (coupled database, coupled drag) are added exactly by the Woodbury identity on those 6P
//! DOFs. What is kept per frequency is the response per unit pontoon force, Z(ω) = R(ω) G E
//! (n_resp × 6P), so that any number of wave directions costs one small matrix product:
//! H(ω, θ) = Z(ω) F(ω, θ). Frequencies are solved in parallel (rayon).

use crate::C64;
use crate::error::{Error, Result};
use crate::frequency::response::Response;
use crate::hydro::pontoons::{DirectionPlan, PontoonHydro, Radiation};
use crate::numeric::blocktri::{BlockLu, BlockTridiag, PlanarRhs};
use crate::numeric::dense;
use crate::structure::Bridge;
use nalgebra::{DMatrix, DVector, Matrix6};
use rayon::prelude::*;
use std::borrow::Cow;

/// Everything a frequency-domain solve needs.
pub struct System<'a> {
    /// Structural model: M, C, K and the constrained DOFs.
    pub bridge: &'a Bridge,
    /// Pontoon hydrodynamics: A(ω), B(ω), restoring and excitation per pontoon, and any
    /// inter-pontoon coupling.
    pub hydro: &'a PontoonHydro,
    /// Responses to recover; the rows of [`FrequencySolution::z`] follow this order.
    pub responses: &'a [Response],
    /// Additional linear damping on the pontoon DOFs (6P × 6P, node DOFs), e.g. linearised drag.
    pub extra_damping: Option<&'a DMatrix<f64>>,
}

/// Scratch storage of [`System::solve_frequency_in`], one per thread: the unit-load solutions
/// (n_dof × 6P), reused from one frequency to the next.
#[derive(Debug)]
pub struct Workspace {
    g: PlanarRhs,
}

impl Default for Workspace {
    fn default() -> Self {
        Workspace { g: PlanarRhs::zeros(0, 0) }
    }
}

/// The solution at one frequency.
#[derive(Debug, Clone)]
pub struct FrequencySolution {
    /// Wave frequency ω \[rad/s\].
    pub omega: f64,
    /// Response per unit force at each pontoon DOF (n_resp × 6P).
    pub z: DMatrix<C64>,
    /// Pontoon node DOF motion per unit force at each pontoon DOF (6P × 6P).
    pub pontoon: DMatrix<C64>,
}

/// Transfer functions per unit pontoon force over the frequency grid.
#[derive(Debug, Clone)]
pub struct TransferFunctions {
    /// The responses, in the order of the rows of every [`FrequencySolution::z`].
    pub responses: Vec<Response>,
    /// One solution per ω, in the order of the frequency grid solved.
    pub frequencies: Vec<FrequencySolution>,
}

/// Response transfer functions for a set of wave directions: per ω, n_resp × n_dir complex
/// amplitudes per metre of wave amplitude.
#[derive(Debug, Clone, Default)]
pub struct DirectionalTransfer {
    /// Frequency grid \[rad/s\].
    pub omegas: Vec<f64>,
    /// Wave directions θ ("towards", counter-clockwise from global +X) \[rad\].
    pub directions: Vec<f64>,
    /// Per ω (same index as [`DirectionalTransfer::omegas`]), the n_resp × n_dir matrix H(ω, θ)
    /// of complex response amplitudes per metre of wave amplitude, e^{+iωt}, phase relative to
    /// the crest at the global origin; units of each row those of its response per metre.
    pub values: Vec<DMatrix<C64>>,
}

impl System<'_> {
    /// S(ω) with the pontoons' own (diagonal-block) hydrodynamic terms, constraints applied, and
    /// the inter-pontoon part H_off (6P × 6P) if any.
    fn assemble(&self, omega: f64, rad: &Radiation) -> (BlockTridiag<C64>, Option<DMatrix<C64>>) {
        let m = &self.bridge.matrices;
        let one = C64::new(1.0, 0.0);
        let mut s = BlockTridiag::<C64>::combine(&[
            (&m.elastic, one),
            (&m.restoring, one),
            (&m.damping, C64::new(0.0, omega)),
            (&m.mass, C64::new(-omega * omega, 0.0)),
        ]);
        let np = self.hydro.n_pontoons();
        let h = DMatrix::from_fn(6 * np, 6 * np, |r, c| {
            let b = rad.damping[(r, c)] + self.extra_damping.map_or(0.0, |d| d[(r, c)]);
            C64::new(-omega * omega * rad.added_mass[(r, c)], omega * b)
        });
        let mut off = h.clone();
        let mut any_off = false;
        for i in 0..np {
            for j in 0..np {
                let blk = Matrix6::from_fn(|r, c| h[(6 * i + r, 6 * j + c)]);
                if i == j {
                    s.diag[self.hydro.nodes[i]] += blk;
                    off.view_mut((6 * i, 6 * i), (6, 6)).fill(C64::new(0.0, 0.0));
                } else if blk.iter().any(|v| v.norm() > 0.0) {
                    any_off = true;
                }
            }
        }
        s.constrain(&self.bridge.fixed);
        (s, any_off.then_some(off))
    }

    fn pontoon_dofs(&self) -> Vec<usize> {
        self.hydro.nodes.iter().flat_map(|&n| (0..6).map(move |r| 6 * n + r)).collect()
    }

    /// G = S⁻¹P (n × 6P), zero at constrained DOFs.
    fn unit_load_solution(&self, s: &BlockTridiag<C64>, omega: f64) -> Result<DMatrix<C64>> {
        let g = self.unit_load_planar(s, omega)?;
        Ok(DMatrix::from_fn(s.n_dof(), g.k, |d, j| g.get(d, j)))
    }

    /// G = S⁻¹P in planar storage (see [`PlanarRhs`]), written into `g`.
    fn unit_load_planar_into(&self, s: BlockTridiag<C64>, omega: f64, g: &mut PlanarRhs) -> Result<()> {
        let lu = BlockLu::factor_owned(s)?;
        let dofs = self.pontoon_dofs();
        g.reset(lu.n_dof(), dofs.len());
        for (j, &d) in dofs.iter().enumerate() {
            if !self.bridge.fixed.contains(&d) {
                g.set(d, j, C64::new(1.0, 0.0));
            }
        }
        // Unit loads are zero before their node: the forward sweep skips them (columns in
        // pontoon order, so sorted by node when the pontoons are listed along the arc).
        let first: Vec<usize> = dofs.iter().map(|d| d / 6).collect();
        let sorted = first.windows(2).all(|w| w[0] <= w[1]);
        lu.solve_planar(g, sorted.then_some(&first[..]));
        if let Some(md) = &self.bridge.matrices.modal_damping {
            crate::frequency::structural_modal::correct(&lu, md, omega, g)?;
        }
        Ok(())
    }

    /// G = S⁻¹P in planar storage (see [`PlanarRhs`]).
    fn unit_load_planar(&self, s: &BlockTridiag<C64>, omega: f64) -> Result<PlanarRhs> {
        let mut g = PlanarRhs::zeros(0, 0);
        self.unit_load_planar_into(s.clone(), omega, &mut g)?;
        Ok(g)
    }

    /// Solves one frequency ω [rad/s] using the scratch storage `ws` (reused across frequencies;
    /// `&mut Workspace::default()` for a single frequency).
    pub fn solve_frequency_in(&self, ws: &mut Workspace, omega: f64) -> Result<FrequencySolution> {
        let rad = self.hydro.radiation(omega)?;
        let (s, off) = self.assemble(omega, &rad);
        self.unit_load_planar_into(s, omega, &mut ws.g).map_err(|e| at_frequency(e, omega))?;
        let g = &ws.g;
        let dofs = self.pontoon_dofs();
        let np6 = dofs.len();
        let at = |d: usize, j: usize| g.get(d, j);
        let gp = DMatrix::from_fn(np6, np6, |r, c| at(dofs[r], c));
        // Woodbury: u_p = W f with W = (I + G_p H_off)⁻¹ G_p; u = G (I − H_off W) f.
        let (e, w) = match off {
            Some(h) => {
                let lhs = DMatrix::<C64>::identity(np6, np6) + dense::matmul(&gp, &h);
                let w = dense::lu_solve(&lhs, &gp)
                    .ok_or_else(|| Error::Numerical(format!("singular interaction system at ω = {omega}")))?;
                (Some(DMatrix::<C64>::identity(np6, np6) - dense::matmul(&h, &w)), w)
            }
            None => (None, gp),
        };
        let rg = response_rows(self.responses, g, omega);
        let z = match e {
            Some(e) => dense::matmul(&rg, &e),
            None => rg,
        };
        if z.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
            return Err(Error::Numerical(format!("non-finite transfer function at ω = {omega}")));
        }
        Ok(FrequencySolution { omega, z, pontoon: w })
    }

    /// Solves every frequency, in parallel when `parallel`.
    pub fn solve(&self, omegas: &[f64], parallel: bool) -> Result<TransferFunctions> {
        let frequencies: Result<Vec<FrequencySolution>> = if parallel {
            omegas.par_iter().map_init(Workspace::default, |ws, &w| self.solve_frequency_in(ws, w)).collect()
        } else {
            let mut ws = Workspace::default();
            omegas.iter().map(|&w| self.solve_frequency_in(&mut ws, w)).collect()
        };
        Ok(TransferFunctions { responses: self.responses.to_vec(), frequencies: frequencies? })
    }

    /// Full DOF solution u = S(ω)⁻¹ f for an arbitrary force vector over all DOFs (node frames).
    pub fn solve_vector(&self, omega: f64, f: &DVector<C64>) -> Result<DVector<C64>> {
        let rad = self.hydro.radiation(omega)?;
        let (s, off) = self.assemble(omega, &rad);
        let mut rhs = f.clone();
        for &d in &self.bridge.fixed {
            rhs[d] = C64::new(0.0, 0.0);
        }
        let lu = BlockLu::factor(&s).map_err(|e| at_frequency(e, omega))?;
        let mut u0 = lu.solve(&rhs);
        if let Some(md) = &self.bridge.matrices.modal_damping {
            let mut p = PlanarRhs::zeros(u0.len(), 1);
            for (d, v) in u0.iter().enumerate() {
                p.set(d, 0, *v);
            }
            crate::frequency::structural_modal::correct(&lu, md, omega, &mut p).map_err(|e| at_frequency(e, omega))?;
            u0 = DVector::from_iterator(u0.len(), (0..u0.len()).map(|d| p.get(d, 0)));
        }
        let Some(h) = off else { return Ok(u0) };
        // Woodbury: u = u0 − G y with (I + H G_p) y = H u0_p.
        let g = self.unit_load_solution(&s, omega)?;
        let dofs = self.pontoon_dofs();
        let gp = DMatrix::from_fn(dofs.len(), dofs.len(), |r, c| g[(dofs[r], c)]);
        let u0p = DVector::from_iterator(dofs.len(), dofs.iter().map(|&d| u0[d]));
        let lhs = DMatrix::<C64>::identity(dofs.len(), dofs.len()) + &h * &gp;
        let y = lhs
            .lu()
            .solve(&(&h * u0p))
            .ok_or_else(|| Error::Numerical(format!("singular interaction system at ω = {omega}")))?;
        Ok(u0 - g * y)
    }

    /// Full DOF solution for a given pontoon force vector (6P), by one dense solve of the whole
    /// system: the reference against which the fast path is tested.
    pub fn solve_dense(&self, omega: f64, f_pontoon: &DVector<C64>) -> Result<DVector<C64>> {
        let rad = self.hydro.radiation(omega)?;
        let (s, off) = self.assemble(omega, &rad);
        let mut a = s.to_dense();
        if let Some(md) = &self.bridge.matrices.modal_damping {
            let c = md.dense();
            for r in 0..a.nrows() {
                for col in 0..a.ncols() {
                    if !self.bridge.fixed.contains(&r) && !self.bridge.fixed.contains(&col) {
                        a[(r, col)] += C64::new(0.0, omega * c[(r, col)]);
                    }
                }
            }
        }
        let dofs = self.pontoon_dofs();
        if let Some(h) = off {
            for (r, &dr) in dofs.iter().enumerate() {
                for (c, &dc) in dofs.iter().enumerate() {
                    if !self.bridge.fixed.contains(&dr) && !self.bridge.fixed.contains(&dc) {
                        a[(dr, dc)] += h[(r, c)];
                    }
                }
            }
        }
        let mut f = DVector::zeros(a.nrows());
        for (j, &d) in dofs.iter().enumerate() {
            if !self.bridge.fixed.contains(&d) {
                f[d] += f_pontoon[j];
            }
        }
        a.lu().solve(&f).ok_or_else(|| Error::Numerical(format!("singular system at ω = {omega}")))
    }
}

impl TransferFunctions {
    /// The frequency grid ω \[rad/s\] of [`TransferFunctions::frequencies`].
    pub fn omegas(&self) -> Vec<f64> {
        self.frequencies.iter().map(|f| f.omega).collect()
    }

    /// Combines the unit-force solutions with the excitation of each wave direction: per ω one
    /// matrix product H = Z F (n_resp × 6P times 6P × n_dir), frequencies in parallel.
    pub fn for_directions<E: DirectionalExcitation>(&self, excitation: &E) -> Result<DirectionalTransfer> {
        let mut out = DirectionalTransfer::default();
        self.for_directions_into(excitation, &mut out)?;
        Ok(out)
    }

    /// [`Self::for_directions`] into an existing result, reusing its storage when the shape is
    /// unchanged: repeated direction sweeps (interactive exploration) then write into memory
    /// that is already mapped instead of allocating n_ω × n_resp × n_dir values anew.
    pub fn for_directions_into<E: DirectionalExcitation>(
        &self,
        excitation: &E,
        out: &mut DirectionalTransfer,
    ) -> Result<()> {
        let directions = excitation.directions();
        let nd = directions.len();
        let values = self.frequencies.len().saturating_mul(self.responses.len()).saturating_mul(nd);
        crate::model::limits::count(
            values,
            crate::model::limits::MAX_TRANSFER_VALUES,
            "frequencies × responses × directions",
        )
        .map_err(Error::Usage)?;
        out.values.resize_with(self.frequencies.len(), || DMatrix::zeros(0, 0));
        out.values.par_iter_mut().zip(self.frequencies.par_iter()).try_for_each_init(
            || DMatrix::<C64>::zeros(0, 0),
            |f, (h, fs)| {
                let (nr, np6) = (fs.z.nrows(), fs.z.ncols());
                if f.shape() != (np6, nd) {
                    *f = DMatrix::zeros(np6, nd);
                }
                if h.shape() != (nr, nd) {
                    *h = DMatrix::zeros(nr, nd);
                }
                excitation.fill(fs.omega, f)?;
                // Fixed summation order: the same bits on every CPU (see numeric::simd).
                crate::numeric::cgemm::matmul(h, &fs.z, f);
                Ok(())
            },
        )?;
        out.omegas = self.omegas();
        out.directions = directions.to_vec();
        Ok(())
    }
}

/// Wave excitation of a fixed set of directions, evaluated one frequency at a time.
pub trait DirectionalExcitation: Sync {
    /// The wave directions θ \[rad\], one per column of [`Self::fill`].
    fn directions(&self) -> &[f64];
    /// Writes the pontoon forces (6P node DOFs) per metre of wave amplitude at ω \[rad/s\] into the
    /// columns of `out` (6P × n_dir), overwriting every entry (the buffer is reused across
    /// frequencies).
    fn fill(&self, omega: f64, out: &mut DMatrix<C64>) -> Result<()>;
}

/// Excitation of the incident waves without current: the wave number from the linear
/// dispersion relation at the model's depth, the heading interpolation planned once.
pub struct IncidentExcitation<'a> {
    hydro: &'a PontoonHydro,
    plan: DirectionPlan,
    depth: crate::waves::Depth,
    g: f64,
}

impl<'a> IncidentExcitation<'a> {
    /// Directions θ \[rad\]; depth and g \[m/s²\] from the model's environment.
    pub fn new(hydro: &'a PontoonHydro, directions: &[f64], depth: crate::waves::Depth, g: f64) -> Result<Self> {
        Ok(IncidentExcitation { hydro, plan: hydro.direction_plan(directions)?, depth, g })
    }
}

impl DirectionalExcitation for IncidentExcitation<'_> {
    fn directions(&self) -> &[f64] {
        self.plan.directions()
    }

    fn fill(&self, omega: f64, out: &mut DMatrix<C64>) -> Result<()> {
        let k = crate::waves::wave_number(omega, self.depth, self.g)?;
        self.hydro.excitation_at(omega)?.fill(&self.plan, &[k], out);
        Ok(())
    }
}

/// Checks that every frequency lies inside the hydrodynamic database.
pub fn check_frequencies(hydro: &PontoonHydro, omegas: &[f64]) -> Result<()> {
    let (lo, hi) = hydro.omega_range();
    // The same relative slack as the database lookups (the files print frequencies as periods).
    let tol = 1e-6 * hi;
    match omegas.iter().find(|&&w| w < lo - tol || w > hi + tol) {
        Some(w) => Err(Error::OutOfRange {
            file: "hydrodynamic database".into(),
            message: format!(
                "frequency {w:.4} rad/s (period {:.3} s) lies outside the database range {lo:.4}..{hi:.4} rad/s",
                2.0 * std::f64::consts::PI / w
            ),
        }),
        None => Ok(()),
    }
}

/// RAOs of `responses` at wave periods `periods` \[s\] for directions `dirs_deg` \[deg\] (the model's
/// direction offset added), without current; the pontoon hydrodynamics are read from their
/// databases ([`raos_with`] for a caller that already holds them).
pub fn raos(bridge: &Bridge, responses: &[Response], periods: &[f64], dirs_deg: &[f64]) -> Result<DirectionalTransfer> {
    check_periods(periods)?;
    raos_with(bridge, &PontoonHydro::load(bridge)?, responses, periods, dirs_deg)
}

/// [`raos`] with the hydrodynamics `hydro` of the bridge's pontoons (as [`PontoonHydro::load`]
/// gives them).
pub fn raos_with(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    responses: &[Response],
    periods: &[f64],
    dirs_deg: &[f64],
) -> Result<DirectionalTransfer> {
    let mut out = DirectionalTransfer::default();
    RaoSolver::with_hydro(bridge, hydro, responses, periods)?.directions_into(dirs_deg, &mut out)?;
    Ok(out)
}

/// The RAO problem solved once per frequency (unit pontoon forces), ready to be combined with
/// any set of wave directions: a command can then produce a few directions at a time and write
/// them before the next, so its memory does not grow with the number of directions. Each
/// direction's values are the same whichever set it is computed in.
///
/// It borrows the pontoon hydrodynamics it is given ([`Self::with_hydro`]) or owns those it read
/// ([`Self::new`], `RaoSolver<'static>`).
pub struct RaoSolver<'a> {
    hydro: Cow<'a, PontoonHydro>,
    tf: TransferFunctions,
    offset_deg: f64,
    depth: crate::waves::Depth,
    g: f64,
}

impl RaoSolver<'static> {
    /// Solves the unit-force problems at the periods \[s\] (any order; stored by ascending ω),
    /// with the pontoon hydrodynamics read from their databases; [`RaoSolver::with_hydro`] for a
    /// caller that already holds them.
    pub fn new(bridge: &Bridge, responses: &[Response], periods: &[f64]) -> Result<Self> {
        check_periods(periods)?;
        let hydro = PontoonHydro::load(bridge)?;
        RaoSolver::solve(bridge, Cow::Owned(hydro), responses, periods)
    }
}

/// Refuses wave periods \[s\] that are not finite numbers > 0 (a usage error).
pub fn check_periods(periods: &[f64]) -> Result<()> {
    if periods.iter().any(|&t| !(t > 0.0 && t.is_finite())) {
        return Err(Error::Usage("periods must be positive".into()));
    }
    Ok(())
}

impl<'a> RaoSolver<'a> {
    /// Solves the unit-force problems at the periods \[s\] (any order; stored by ascending ω)
    /// with the hydrodynamics `hydro` of the bridge's pontoons (as [`PontoonHydro::load`] gives
    /// them), which the solver borrows.
    pub fn with_hydro(
        bridge: &Bridge,
        hydro: &'a PontoonHydro,
        responses: &[Response],
        periods: &[f64],
    ) -> Result<Self> {
        check_periods(periods)?;
        RaoSolver::solve(bridge, Cow::Borrowed(hydro), responses, periods)
    }

    fn solve(bridge: &Bridge, hydro: Cow<'a, PontoonHydro>, responses: &[Response], periods: &[f64]) -> Result<Self> {
        let mut omegas: Vec<f64> = periods.iter().map(|t| 2.0 * std::f64::consts::PI / t).collect();
        omegas.sort_by(f64::total_cmp);
        check_frequencies(&hydro, &omegas)?;
        let sys = System { bridge, hydro: &hydro, responses, extra_damping: None };
        let tf = sys.solve(&omegas, true)?;
        let env = &bridge.model().environment;
        let offset_deg = bridge.model().analysis.direction_offset;
        Ok(RaoSolver { hydro, tf, offset_deg, depth: env.depth, g: env.g })
    }

    /// Number of frequencies.
    pub fn n_omega(&self) -> usize {
        self.tf.frequencies.len()
    }

    /// Splits `n` directions into consecutive chunks of at most `max` (at least 3) and at least
    /// two directions each (one chunk if `n` < 2), sizes as equal as possible.
    ///
    /// Why at least two: the complex GEMM H = Z F computes every column of a product with two or
    /// more columns with the same kernels and summation order, but a one-column product takes a
    /// matrix-vector path whose last bits differ. Chunks of ≥ 2 columns therefore give values
    /// bit-identical to solving all `n` directions at once.
    pub fn direction_chunks(n: usize, max: usize) -> Vec<std::ops::Range<usize>> {
        let max = max.max(3);
        let k = n.div_ceil(max).max(1);
        let (base, rem) = (n / k, n % k);
        let mut start = 0;
        (0..k)
            .map(|i| {
                let len = base + usize::from(i < rem);
                start += len;
                start - len..start
            })
            .collect()
    }

    /// RAOs for wave directions \[deg\] (the model's `direction_offset` is added) into `out`,
    /// reusing its storage.
    pub fn directions_into(&self, dirs_deg: &[f64], out: &mut DirectionalTransfer) -> Result<()> {
        let dirs: Vec<f64> = dirs_deg.iter().map(|d| (d + self.offset_deg).to_radians()).collect();
        self.tf.for_directions_into(&IncidentExcitation::new(&self.hydro, &dirs, self.depth, self.g)?, out)
    }
}

impl System<'_> {
    /// Period \[s\] of the peak of a mode's forced response: the modal coordinate φᵀM u under a
    /// harmonic force distributed like the mode's inertia, f = M φ, scanned over 0.75–1.3 ω_n and
    /// refined by a parabola through the highest three points. This is the model counterpart of
    /// a period read from a resonance peak (RAO or spectrum), damping and frequency-dependent
    /// added mass included. None if no interior peak is found.
    pub fn forced_peak_period(&self, shape: &DVector<f64>, omega_n: f64) -> Result<Option<f64>> {
        let (lo, hi) = self.hydro.omega_range();
        let (a, b) = ((0.75 * omega_n).max(lo), (1.3 * omega_n).min(hi));
        if b <= a {
            return Ok(None);
        }
        let mphi = self.bridge.matrices.mass.mul_vec(shape);
        let f = mphi.map(|v| C64::new(v, 0.0));
        let n = 81;
        let grid: Vec<f64> = (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect();
        let amp: Vec<f64> = grid
            .par_iter()
            .map(|&w| {
                self.solve_vector(w, &f).map(|u| u.iter().zip(mphi.iter()).map(|(x, m)| x * *m).sum::<C64>().norm())
            })
            .collect::<Result<_>>()?;
        let k = (1..n - 1)
            .filter(|&i| amp[i] >= amp[i - 1] && amp[i] >= amp[i + 1])
            .max_by(|&i, &j| amp[i].total_cmp(&amp[j]));
        Ok(k.map(|k| {
            let (y0, y1, y2) = (amp[k - 1], amp[k], amp[k + 1]);
            let h = grid[1] - grid[0];
            let d = y0 - 2.0 * y1 + y2;
            let w = if d < 0.0 { grid[k] + 0.5 * h * (y0 - y2) / d } else { grid[k] };
            2.0 * std::f64::consts::PI / w
        }))
    }
}

/// Adds the frequency to a numerical error of the solve at ω [rad/s].
fn at_frequency(e: Error, omega: f64) -> Error {
    match e {
        Error::Numerical(m) => Error::Numerical(format!(
            "at ω = {omega:.6} rad/s (period {:.4} s): {m}",
            2.0 * std::f64::consts::PI / omega
        )),
        other => other,
    }
}

/// R(ω) G: each response Σ_t (k_t − ω²m_t + iωc_t) u_{dof_t} applied to every column of the
/// planar unit-load solutions G (n_resp × 6P). The columns of one DOF are contiguous in planar
/// storage, so each term is one vectorised pass over them.
fn response_rows(responses: &[Response], g: &PlanarRhs, omega: f64) -> DMatrix<C64> {
    let k = g.k;
    let mut out = DMatrix::zeros(responses.len(), k);
    let (mut acc_r, mut acc_i) = (vec![0.0; k], vec![0.0; k]);
    for (i, r) in responses.iter().enumerate() {
        acc_r.fill(0.0);
        acc_i.fill(0.0);
        for t in &r.terms {
            let (cr, ci) = (t.k - omega * omega * t.m, omega * t.c);
            let (gr, gi) = (&g.re[t.dof * k..(t.dof + 1) * k], &g.im[t.dof * k..(t.dof + 1) * k]);
            for j in 0..k {
                acc_r[j] += cr * gr[j] - ci * gi[j];
                acc_i[j] += cr * gi[j] + ci * gr[j];
            }
        }
        for j in 0..k {
            out[(i, j)] = C64::new(acc_r[j], acc_i[j]);
        }
    }
    out
}
