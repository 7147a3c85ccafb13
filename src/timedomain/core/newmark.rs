//! Newmark-β integration of Cummins' equation (paper Eq. 1) for a structure with floating bodies:
//!
//! (M + Bᵀ A∞ B) ü + D u̇ + K u = Bᵀ [ r(t) f(t) − μ(t) + f_nl(t, B u̇) ],
//!
//! u the n system DOFs, B the n_b × n map from system DOFs to body DOFs (body DOFs = B u, forces
//! back through Bᵀ), μ the radiation memory force from the state-space model, f(t) the external
//! (wave) load on the body DOFs, r(t) the load ramp, and f_nl a nonlinear velocity-dependent
//! force on the body DOFs (Morison drag) entering with a plus sign (a resisting force returns
//! −c v|v|). M excludes A∞ (added here from the radiation model), K includes hydrostatics.
//!
//! Each step is solved for the new acceleration: with predictors
//! ũ = u_n + h v_n + h²(½ − β) a_n and ṽ = v_n + h(1 − γ) a_n,
//!
//! M_eff a_{n+1} = Bᵀ(r f − μ̂ + f_nl) − D' ṽ − K ũ,  M_eff = M + Bᵀ A∞ B + γh D' + βh² K,
//!
//! where μ̂ is the memory force from the states at the start of the step and D' = D + Bᵀ G B
//! adds the memory feed-through G (first-order-hold exact, see [`super::statespace`]), which
//! makes the memory coupling implicit at no extra cost. M_eff is factorised once (LU with partial
//! pivoting: D' is not symmetric in general) and the constant products M_eff⁻¹ [K | D' | Bᵀ] are
//! formed once, so a step costs one n × (2n + n_b) and one n_b × n matrix–vector product plus the
//! memory update in O(states). Nothing is allocated per step.
//!
//! Nonlinear force: the linear part of the step is solved first; f_nl is then evaluated at the
//! body velocity v_b = v_b,lin + γh H f with H = B M_eff⁻¹ Bᵀ and f the previous step's force
//! (extrapolation), then re-evaluated `corrector_iterations` times at the updated v_b (fixed-point
//! corrector, each costing one n_b × n_b product). With no corrector the force lags by O(h²) in
//! velocity, so the scheme stays second order in h for smooth forces; each corrector reduces the
//! remaining inconsistency by the factor γh‖H ∂f/∂v‖ ≪ 1.

use nalgebra::{DMatrix, DVector};

use super::statespace::{MemoryStepper, RadiationModel};
use crate::C64;
use crate::error::{Error, Result};

/// Newmark-β parameters. Unconditionally stable for γ ≥ ½ and β ≥ (γ + ½)²/4; γ > ½ adds
/// algorithmic damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewmarkParams {
    /// β: weight of the new acceleration in the displacement update.
    pub beta: f64,
    /// γ: weight of the new acceleration in the velocity update.
    pub gamma: f64,
}

impl NewmarkParams {
    /// Average acceleration (trapezoidal) rule, β = ¼, γ = ½: energy conserving, no damping.
    pub const AVERAGE_ACCELERATION: Self = Self { beta: 0.25, gamma: 0.5 };
}

impl Default for NewmarkParams {
    /// The paper's β = 0.256, γ = 0.505 (section 3.6).
    fn default() -> Self {
        Self { beta: 0.256, gamma: 0.505 }
    }
}

/// Structural matrices of the n system DOFs [t, kN·s/m, kN/m and rotational counterparts].
/// The mass excludes the bodies' A∞; the stiffness includes hydrostatic restoring.
#[derive(Debug, Clone)]
pub struct StructuralSystem {
    /// Mass matrix M (n × n), symmetric, without A∞ \[t, t·m, t·m²\].
    pub mass: DMatrix<f64>,
    /// Linear damping matrix C (n × n), without radiation damping.
    pub damping: DMatrix<f64>,
    /// Stiffness matrix K (n × n), elastic plus hydrostatic restoring.
    pub stiffness: DMatrix<f64>,
}

/// Floating bodies attached to the system: body DOFs = `map` · system DOFs (n_b × n), and the
/// radiation model of those n_b DOFs (none: loads only, no added mass or memory).
#[derive(Debug, Clone)]
pub struct Bodies {
    /// Map from system DOFs to body DOFs (n_b × n); its transpose maps body loads back.
    pub map: DMatrix<f64>,
    /// Radiation model of the n_b body DOFs (A∞ and the fitted memory); `None` for loads only.
    pub radiation: Option<RadiationModel>,
}

/// Loads on the body DOFs [kN, kN·m]. `out` is zeroed before each call.
pub trait BodyLoads {
    /// External load f(t) before the ramp (first-order wave excitation).
    fn excitation(&mut self, t: f64, out: &mut [f64]);

    /// Whether [`nonlinear`](Self::nonlinear) contributes (skips its evaluation when false).
    fn has_nonlinear(&self) -> bool {
        false
    }

    /// Nonlinear force for body velocities `v_body` [m/s, rad/s] at time t; `ramp` is the
    /// current load-ramp factor (to ramp e.g. the current in a relative velocity).
    fn nonlinear(&mut self, _t: f64, _ramp: f64, _v_body: &[f64], _out: &mut [f64]) {}
}

/// No external load (free vibration).
#[derive(Debug, Clone, Copy, Default)]
pub struct NoLoads;

impl BodyLoads for NoLoads {
    fn excitation(&mut self, _t: f64, _out: &mut [f64]) {}
}

/// Harmonic load f(t) = Re{F e^{iωt}} on the body DOFs (regular-wave excitation).
#[derive(Debug, Clone)]
pub struct HarmonicLoad {
    /// ω [rad/s].
    pub omega: f64,
    /// Complex amplitudes F per body DOF [kN, kN·m].
    pub amplitude: Vec<C64>,
}

impl BodyLoads for HarmonicLoad {
    fn excitation(&mut self, t: f64, out: &mut [f64]) {
        let (s, c) = (self.omega * t).sin_cos();
        for (o, f) in out.iter_mut().zip(&self.amplitude) {
            *o = f.re * c - f.im * s;
        }
    }
}

/// Smooth half-cosine load ramp r(t) = ½(1 − cos(πt/T)) for t < T, 1 afterwards [T in s].
pub fn ramp(t: f64, duration: f64) -> f64 {
    if t >= duration {
        1.0
    } else if t <= 0.0 {
        0.0
    } else {
        0.5 * (1.0 - (std::f64::consts::PI * t / duration).cos())
    }
}

/// Options of one simulation.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Simulated time \[s\] (rounded to whole steps).
    pub duration: f64,
    /// Load-ramp duration \[s\] (0: no ramp).
    pub ramp: f64,
    /// Output every this many steps (t = 0 is always sampled).
    pub output_every: usize,
    /// Corrector evaluations of the nonlinear force per step after the first (see module docs).
    pub corrector_iterations: usize,
    /// Initial displacement and velocity of the system DOFs (zero if `None`).
    pub initial_displacement: Option<DVector<f64>>,
    /// Initial velocity of the system DOFs (zero if `None`).
    pub initial_velocity: Option<DVector<f64>>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            duration: 10800.0,
            ramp: 100.0,
            output_every: 1,
            corrector_iterations: 1,
            initial_displacement: None,
            initial_velocity: None,
        }
    }
}

/// State of the system DOFs.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Displacements u of the n system DOFs.
    pub u: DVector<f64>,
    /// Velocities u̇.
    pub v: DVector<f64>,
    /// Accelerations ü.
    pub a: DVector<f64>,
}

/// Sampled responses: `responses[(s, r)]` = (R u)_r at `time[s]`; columns are time series.
#[derive(Debug, Clone)]
pub struct Output {
    /// Sample times \[s\], starting at 0, every `output_every` steps.
    pub time: Vec<f64>,
    /// Sampled responses, one row per sample time and one column per response.
    pub responses: DMatrix<f64>,
    /// State at the end of the run.
    pub final_state: State,
}

/// A Newmark integrator for one system and time step, with everything constant precomputed.
#[derive(Debug, Clone)]
pub struct Simulator {
    n: usize,
    n_b: usize,
    dt: f64,
    params: NewmarkParams,
    /// M_eff⁻¹ [K | D' | Bᵀ], n × (2n + n_b).
    step_matrix: DMatrix<f64>,
    /// H = B M_eff⁻¹ Bᵀ (n_b × n_b), for the nonlinear corrector.
    h_body: DMatrix<f64>,
    /// Body map B (n_b × n).
    map: DMatrix<f64>,
    /// LU of M + Bᵀ A∞ B, for the initial acceleration.
    mass_lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    memory: Option<MemoryStepper>,
}

fn check_square(m: &DMatrix<f64>, n: usize, field: &str) -> Result<()> {
    if m.nrows() != n || m.ncols() != n || !m.iter().all(|v| v.is_finite()) {
        return Err(Error::input("structural system", field, format!("must be a finite {n}x{n} matrix")));
    }
    Ok(())
}

impl Simulator {
    /// Precomputes the step matrices for time step `dt` \[s\].
    pub fn new(system: &StructuralSystem, bodies: Option<&Bodies>, dt: f64, params: NewmarkParams) -> Result<Self> {
        let n = system.mass.nrows();
        check_square(&system.mass, n, "mass")?;
        check_square(&system.damping, n, "damping")?;
        check_square(&system.stiffness, n, "stiffness")?;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(Error::input("newmark", "dt", "must be > 0"));
        }
        if !(params.beta > 0.0 && params.gamma > 0.0 && params.beta.is_finite() && params.gamma.is_finite()) {
            return Err(Error::input("newmark", "beta/gamma", "must be > 0"));
        }
        let map = bodies.map_or_else(|| DMatrix::zeros(0, n), |b| b.map.clone());
        if map.ncols() != n || !map.iter().all(|v| v.is_finite()) {
            return Err(Error::input("bodies", "map", format!("must have {n} columns")));
        }
        let n_b = map.nrows();
        let radiation = bodies.and_then(|b| b.radiation.as_ref());
        let mut mass = system.mass.clone();
        let mut damping = system.damping.clone();
        let mut memory = None;
        if let Some(rad) = radiation {
            if rad.n_dof() != n_b {
                return Err(Error::input("bodies", "radiation", format!("model has {} DOFs, map {n_b}", rad.n_dof())));
            }
            mass += map.transpose() * rad.a_inf() * &map;
            let mem = rad.discretize(dt)?;
            damping += map.transpose() * mem.feedthrough() * &map;
            memory = Some(mem);
        }
        let (beta, gamma) = (params.beta, params.gamma);
        let m_eff = &mass + &damping * (gamma * dt) + &system.stiffness * (beta * dt * dt);
        let lu = m_eff.lu();
        let mut rhs = DMatrix::zeros(n, 2 * n + n_b);
        rhs.columns_mut(0, n).copy_from(&system.stiffness);
        rhs.columns_mut(n, n).copy_from(&damping);
        rhs.columns_mut(2 * n, n_b).copy_from(&map.transpose());
        if !lu.solve_mut(&mut rhs) || !rhs.iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical("newmark: effective mass matrix is singular".into()));
        }
        let h_body = &map * rhs.columns(2 * n, n_b);
        let mass_lu = mass.lu();
        if !mass_lu.is_invertible() {
            return Err(Error::Numerical("newmark: mass matrix (with A∞) is singular".into()));
        }
        Ok(Self {
            n,
            n_b,
            dt,
            params,
            step_matrix: rhs,
            h_body,
            map,
            mass_lu,
            damping: system.damping.clone(),
            stiffness: system.stiffness.clone(),
            memory,
        })
    }

    /// Number of system DOFs n.
    pub fn n_dof(&self) -> usize {
        self.n
    }

    /// Time step \[s\].
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Integrates from rest (or the given initial state, memory at rest) for `opts.duration`,
    /// sampling R u (`response`: n_r × n) every `opts.output_every` steps. `progress(done, total)`
    /// is called about every 1 % of the steps.
    pub fn run<L: BodyLoads + ?Sized>(
        &mut self,
        loads: &mut L,
        response: &DMatrix<f64>,
        opts: &RunOptions,
        mut progress: Option<&mut dyn FnMut(usize, usize)>,
    ) -> Result<Output> {
        let n = self.n;
        if response.ncols() != n {
            return Err(Error::input("run options", "response", format!("must have {n} columns")));
        }
        let valid = |x: f64| x.is_finite() && x >= 0.0;
        if opts.output_every == 0 || !valid(opts.duration) || !valid(opts.ramp) {
            return Err(Error::input("run options", "duration/ramp/output_every", "must be >= 0 (output_every >= 1)"));
        }
        let init = |v: &Option<DVector<f64>>, name: &str| match v {
            None => Ok(DVector::zeros(n)),
            Some(x) if x.len() == n => Ok(x.clone()),
            Some(_) => Err(Error::input("run options", name, format!("must have {n} entries"))),
        };
        let u = init(&opts.initial_displacement, "initial_displacement")?;
        let v = init(&opts.initial_velocity, "initial_velocity")?;
        let n_steps = (opts.duration / self.dt).round() as usize;
        let n_out = n_steps / opts.output_every + 1;
        let mut ws = Workspace::new(n, self.n_b, response.nrows());
        let mut state = self.initial_state(u, v, loads, &mut ws, opts.ramp)?;
        let mut out = DMatrix::zeros(n_out, response.nrows());
        let mut time = Vec::with_capacity(n_out);
        record(response, state.u.as_slice(), &mut ws.y, &mut out, 0);
        time.push(0.0);
        let report_every = (n_steps / 100).max(1);
        for step in 1..=n_steps {
            let t = step as f64 * self.dt;
            self.step(&mut state, &mut ws, loads, t, ramp(t, opts.ramp), opts.corrector_iterations);
            if step % opts.output_every == 0 {
                record(response, state.u.as_slice(), &mut ws.y, &mut out, time.len());
                time.push(t);
            }
            if let Some(p) = progress.as_mut().filter(|_| step % report_every == 0 || step == n_steps) {
                p(step, n_steps);
            }
        }
        if !state.u.iter().all(|x| x.is_finite()) {
            return Err(Error::Numerical("newmark: response became non-finite".into()));
        }
        Ok(Output { time, responses: out, final_state: state })
    }

    /// State at t = 0: acceleration from equilibrium with the memory at rest (μ = 0); also sets
    /// the body velocity and the nonlinear force in the workspace.
    fn initial_state<L: BodyLoads + ?Sized>(
        &mut self,
        u: DVector<f64>,
        v: DVector<f64>,
        loads: &mut L,
        ws: &mut Workspace,
        ramp_duration: f64,
    ) -> Result<State> {
        gemv(&self.map, v.as_slice(), &mut ws.vb);
        let mut fb = vec![0.0; self.n_b];
        loads.excitation(0.0, &mut fb);
        let r0 = ramp(0.0, ramp_duration);
        fb.iter_mut().for_each(|f| *f *= r0);
        if loads.has_nonlinear() {
            loads.nonlinear(0.0, r0, &ws.vb, &mut ws.f_nl);
            fb.iter_mut().zip(&ws.f_nl).for_each(|(a, b)| *a += b);
        }
        let mut a = self.map.transpose() * DVector::from_vec(fb) - &self.damping * &v - &self.stiffness * &u;
        if !self.mass_lu.solve_mut(&mut a) {
            return Err(Error::Numerical("newmark: singular mass matrix".into()));
        }
        if let Some(mem) = self.memory.as_mut() {
            mem.reset();
        }
        Ok(State { u, v, a })
    }

    /// One step to time `t` with ramp factor `r` (see the module documentation). No allocation.
    #[inline]
    fn step<L: BodyLoads + ?Sized>(
        &mut self,
        st: &mut State,
        ws: &mut Workspace,
        loads: &mut L,
        t: f64,
        r: f64,
        correctors: usize,
    ) {
        let (n, h) = (self.n, self.dt);
        let (beta, gamma) = (self.params.beta, self.params.gamma);
        let (cu, cv) = (h * h * (0.5 - beta), h * (1.0 - gamma));
        let (u, v, a) = (st.u.as_mut_slice(), st.v.as_mut_slice(), st.a.as_mut_slice());
        // x = [−ũ; −ṽ; r f − μ̂].
        for i in 0..n {
            ws.x[i] = -(u[i] + h * v[i] + cu * a[i]);
            ws.x[n + i] = -(v[i] + cv * a[i]);
        }
        let fbody = &mut ws.x[2 * n..];
        fbody.fill(0.0);
        loads.excitation(t, fbody);
        fbody.iter_mut().for_each(|f| *f *= r);
        if let Some(mem) = self.memory.as_mut() {
            mem.predict(&ws.vb, &mut ws.mu_hat);
            fbody.iter_mut().zip(&ws.mu_hat).for_each(|(f, m)| *f -= m);
        }
        gemv(&self.step_matrix, &ws.x, a);
        let nonlinear = loads.has_nonlinear();
        if nonlinear {
            self.add_nonlinear(ws, a, loads, t, r, correctors);
        }
        let (cau, cav) = (beta * h * h, gamma * h);
        for i in 0..n {
            u[i] = -ws.x[i] + cau * a[i];
            v[i] = -ws.x[n + i] + cav * a[i];
        }
        if !nonlinear {
            gemv(&self.map, v, &mut ws.vb);
        }
        if let Some(mem) = self.memory.as_mut() {
            mem.correct(&ws.vb);
        }
    }

    /// Fixed-point treatment of f_nl given the linear acceleration `a`: v_b = v_b,lin + γh H f,
    /// starting from the previous step's f; adds M_eff⁻¹ Bᵀ f to `a` and leaves the consistent
    /// new body velocity in `ws.vb`.
    fn add_nonlinear<L: BodyLoads + ?Sized>(
        &self,
        ws: &mut Workspace,
        a: &mut [f64],
        loads: &mut L,
        t: f64,
        r: f64,
        correctors: usize,
    ) {
        let (n, cav) = (self.n, self.params.gamma * self.dt);
        for ((t, x), ai) in ws.tmp.iter_mut().zip(&ws.x[n..2 * n]).zip(a.iter()) {
            *t = -x + cav * ai;
        }
        gemv(&self.map, &ws.tmp, &mut ws.vb_lin);
        let body_velocity = |ws: &mut Workspace| {
            gemv(&self.h_body, &ws.f_nl, &mut ws.vb);
            ws.vb.iter_mut().zip(&ws.vb_lin).for_each(|(v, l)| *v = l + cav * *v);
        };
        for _ in 0..=correctors {
            body_velocity(ws);
            ws.f_tmp.fill(0.0);
            loads.nonlinear(t, r, &ws.vb, &mut ws.f_tmp);
            std::mem::swap(&mut ws.f_nl, &mut ws.f_tmp);
        }
        gemv_acc(&self.step_matrix.as_slice()[2 * n * n..], n, &ws.f_nl, a);
        body_velocity(ws);
    }
}

/// Preallocated per-run buffers.
struct Workspace {
    /// [−ũ; −ṽ; body force] (2n + n_b).
    x: Vec<f64>,
    /// Body velocity B v (n_b), the linear-step body velocity, the nonlinear force and a spare.
    vb: Vec<f64>,
    vb_lin: Vec<f64>,
    f_nl: Vec<f64>,
    f_tmp: Vec<f64>,
    /// Memory force from the predicted states (n_b).
    mu_hat: Vec<f64>,
    /// Scratch (n) and sampled responses (n_r).
    tmp: Vec<f64>,
    y: Vec<f64>,
}

impl Workspace {
    fn new(n: usize, n_b: usize, n_r: usize) -> Self {
        let z = |k| vec![0.0; k];
        Self {
            x: z(2 * n + n_b),
            vb: z(n_b),
            vb_lin: z(n_b),
            f_nl: z(n_b),
            f_tmp: z(n_b),
            mu_hat: z(n_b),
            tmp: z(n),
            y: z(n_r),
        }
    }
}

/// Writes R u into row `row` of `out`.
fn record(r: &DMatrix<f64>, u: &[f64], y: &mut [f64], out: &mut DMatrix<f64>, row: usize) {
    gemv(r, u, y);
    for (k, val) in y.iter().enumerate() {
        out[(row, k)] = *val;
    }
}

/// y = A x for a column-major matrix (overwrites y).
#[inline]
fn gemv(a: &DMatrix<f64>, x: &[f64], y: &mut [f64]) {
    y.fill(0.0);
    gemv_acc(a.as_slice(), a.nrows(), x, y);
}

/// y += A x where `a` holds the columns (length `m` each) of A; four columns per pass over y.
#[inline]
fn gemv_acc(a: &[f64], m: usize, x: &[f64], y: &mut [f64]) {
    if m == 0 {
        return;
    }
    let y = &mut y[..m];
    let mut cols = a.chunks_exact(4 * m);
    let mut xs = x.chunks_exact(4);
    for (block, xj) in (&mut cols).zip(&mut xs) {
        let (c0, rest) = block.split_at(m);
        let (c1, rest) = rest.split_at(m);
        let (c2, c3) = rest.split_at(m);
        let (x0, x1, x2, x3) = (xj[0], xj[1], xj[2], xj[3]);
        for i in 0..m {
            y[i] += c0[i] * x0 + c1[i] * x1 + c2[i] * x2 + c3[i] * x3;
        }
    }
    for (col, xj) in cols.remainder().chunks_exact(m).zip(xs.remainder()) {
        for i in 0..m {
            y[i] += col[i] * xj;
        }
    }
}
