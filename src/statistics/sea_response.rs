//! Response of the bridge to irregular seas: response spectra and statistics for long- and
//! short-crested JONSWAP seas with and without current, with the pontoons' viscous drag
//! (paper Eq. 5) by statistical linearisation.
//!
//! Drag. Each pontoon carries Morison drag elements ([`crate::hydro::drag`]: one at its centre of
//! buoyancy as in paper §3.2, or strips over its bottom and sides with moment arms) with
//! f_j = ½ ρ C_j A_j u_j|u_j| along its axes j = x, y, z, u the relative velocity of the water
//! (incident-wave particle velocity plus current) to the element's point on the pontoon. For a Gaussian u with mean μ_j
//! (the current) and standard deviation σ_j the force is replaced by its mean (applied as a static
//! load) and a linear damping b_j = E[∂f/∂u] (for μ = 0: √(8/π) σ ½ρCA). The linear damping also
//! carries the wave particle velocity into the excitation, b_j v_water,j. σ_j depends on the
//! response, so the loop solve → σ → b is iterated until b changes less than `tol` relatively.
//!
//! Current. The structure is fixed, so the encounter frequency equals the earth-fixed ω; the
//! current changes the wave number (Doppler, `waves::wave_number_in_current`), hence the phase
//! between pontoons and the particle kinematics (computed with the intrinsic frequency), and adds
//! the mean relative velocity in the drag. Radiation coefficients are those without current; the
//! pontoons' still-water excitation is evaluated at the intrinsic frequency σ, whose still-water
//! wave number is k (`analysis.current_excitation_at_intrinsic`, default), or at ω without it.
//! The paper's Wadam run changed the excitation only.

use crate::C64;
use crate::error::{Error, Result};
use crate::frequency::response::Response;
use crate::frequency::solve::{DirectionalExcitation, System, TransferFunctions};
use crate::hydro::drag::{DragElement, drag_elements};
use crate::hydro::{DirectionPlan, PontoonHydro};
use crate::numeric::quadrature_weights;
use crate::statistics::{ResponseStats, linearise_drag};
use crate::structure::{Bridge, rigid};
use crate::waves::{
    DirectionWeight, SeaState, Spreading, intrinsic_frequency, particle_velocity, wave_number, wave_number_in_current,
};
use nalgebra::{DMatrix, DVector, Matrix6, Vector3};

/// Drag-linearisation settings.
#[derive(Debug, Clone, Copy)]
pub struct DragOptions {
    /// Include drag at all.
    pub enabled: bool,
    /// Relative tolerance on the linear damping coefficients.
    pub tol: f64,
    /// Maximum number of fixed-point linearisation iterations before giving up.
    pub max_iterations: usize,
}

impl Default for DragOptions {
    fn default() -> Self {
        DragOptions { enabled: true, tol: 1e-4, max_iterations: 50 }
    }
}

/// Linearised drag of one drag element (pontoon axes x, y, z; see [`crate::hydro::drag`]).
#[derive(Debug, Clone, Copy)]
pub struct DragState {
    /// Index of the element's pontoon.
    pub pontoon: usize,
    /// Mean relative velocity (current) [m/s].
    pub mean_velocity: [f64; 3],
    /// Standard deviation of the relative velocity [m/s].
    pub std_velocity: [f64; 3],
    /// Equivalent linear damping [kN·s/m].
    pub damping: [f64; 3],
    /// Mean drag force \[kN\].
    pub mean_force: [f64; 3],
}

/// Convergence record of the drag linearisation.
#[derive(Debug, Clone)]
pub struct DragReport {
    /// Number of linearisation iterations performed.
    pub iterations: usize,
    /// Whether the damping coefficients met the tolerance `tol` within `max_iterations`.
    pub converged: bool,
    /// Largest relative change of a damping coefficient in the last iteration.
    pub last_change: f64,
    /// Final linearised drag state, one per drag element ([`crate::hydro::drag::drag_elements`]
    /// order: pontoon by pontoon).
    pub elements: Vec<DragState>,
}

/// Results for one sea state.
#[derive(Debug, Clone)]
pub struct SeaResponse {
    /// Name of the sea-state case.
    pub case: String,
    /// Angular frequencies ω of the response grid \[rad/s\].
    pub omegas: Vec<f64>,
    /// The responses evaluated, in the order of `spectra` and `stats`.
    pub responses: Vec<Response>,
    /// Response spectra, one per response, on `omegas` [unit²·s/rad].
    pub spectra: Vec<Vec<f64>>,
    /// Spectral statistics (standard deviation, zero-crossing period, …) per response.
    pub stats: Vec<ResponseStats>,
    /// Mean (static) response to the mean drag force of the current.
    pub mean: Vec<f64>,
    /// Convergence record of the drag linearisation for this sea state.
    pub drag: DragReport,
    /// Wave directions used \[rad\] with their weights.
    pub directions: Vec<DirectionWeight>,
    /// Transfer functions per unit pontoon force (with the converged drag damping), for sweeps.
    pub transfer: TransferFunctions,
    /// Wave spectrum on the grid [m²·s/rad].
    pub wave_spectrum: Vec<f64>,
}

/// Wave number for direction θ with or without current.
fn wave_k(bridge: &Bridge, sea: &SeaState, omega: f64, theta: f64) -> Result<(f64, f64)> {
    let env = &bridge.model().environment;
    match (&sea.current, bridge.model().analysis.current_wave_interaction) {
        (Some(c), true) => {
            let ua = c.along(theta);
            let k = wave_number_in_current(omega, ua, env.depth, env.g)?;
            Ok((k, intrinsic_frequency(omega, k, ua)))
        }
        _ => Ok((wave_number(omega, env.depth, env.g)?, omega)),
    }
}

/// The wave directions of a sea state, with the model's direction offset and residual spreading.
pub fn sea_directions(bridge: &Bridge, sea: &SeaState, extra_offset_deg: f64) -> Result<Vec<DirectionWeight>> {
    let a = &bridge.model().analysis;
    let offset = a.direction_offset + extra_offset_deg;
    match (sea.spreading, a.residual_spreading) {
        (None, Some(s)) => Ok(Spreading::cos_power(s)?.discretise((sea.direction_deg + offset).to_radians(), 41)),
        _ => Ok(sea.directions(offset)),
    }
}

/// Builds the pontoon-force excitation (6P) of unit wave amplitude for (ω, θ): diffraction
/// forces plus the linearised drag's share of the water particle velocity.
struct Excitation<'a> {
    bridge: &'a Bridge,
    hydro: &'a PontoonHydro,
    sea: &'a SeaState,
    drag: &'a [DragElement],
    damping: Vec<[f64; 3]>,
}

impl<'a> Excitation<'a> {
    /// Prepares the excitation at one frequency (the still-water table at ω is built only if a
    /// direction needs it: in a current, [`crate::model::Analysis::excitation_frequency`] may ask
    /// for σ instead).
    fn at_omega(&'a self, omega: f64) -> ExcitationAtOmega<'a> {
        ExcitationAtOmega { exc: self, omega, table: std::cell::OnceCell::new() }
    }

    /// Adds the linearised drag's share of the water particle velocity (direction θ, wave number
    /// k, intrinsic frequency σ) to the pontoon forces `f` (6P); returns the velocities (pontoon
    /// axes at the drag points).
    fn add_drag(&self, theta: f64, k: f64, sigma: f64, f: &mut [C64]) -> Vec<[C64; 3]> {
        let depth = self.bridge.model().environment.depth;
        let mut vel = Vec::with_capacity(self.drag.len());
        for (i, d) in self.drag.iter().enumerate() {
            let v = particle_velocity(sigma, k, theta, d.point.x, d.point.y, d.point.z, depth);
            let vg = nalgebra::Vector3::new(v[0], v[1], v[2]);
            let vl = d.frame.transpose().map(C64::from) * vg;
            let vl = [vl[0], vl[1], vl[2]];
            for r in 0..6 {
                let add: C64 = (0..3).map(|j| d.link[(j, r)] * self.damping[i][j] * vl[j]).sum();
                f[6 * d.pontoon + r] += add;
            }
            vel.push(vl);
        }
        vel
    }
}

/// [`Excitation`] at one frequency.
struct ExcitationAtOmega<'a> {
    exc: &'a Excitation<'a>,
    omega: f64,
    /// The still-water table at ω, built on first use.
    table: std::cell::OnceCell<crate::hydro::PontoonExcitation<'a>>,
}

impl ExcitationAtOmega<'_> {
    /// Returns (force 6P, water velocity 3P in pontoon axes at the drag points) for direction θ.
    fn at(&self, theta: f64) -> Result<(DVector<C64>, Vec<[C64; 3]>)> {
        let e = self.exc;
        let (k, sigma) = wave_k(e.bridge, e.sea, self.omega, theta)?;
        let w = e.bridge.model().analysis.excitation_frequency(self.omega, sigma);
        let mut f = if w == self.omega {
            let table = match self.table.get() {
                Some(t) => t,
                None => {
                    let t = e.hydro.excitation_at(self.omega)?;
                    self.table.get_or_init(|| t)
                }
            };
            table.eval(theta, k)?
        } else {
            e.hydro.excitation_for_component(self.omega, w)?.eval(theta, k)?
        };
        let vel = e.add_drag(theta, k, sigma, f.as_mut_slice());
        Ok((f, vel))
    }
}

/// [`Excitation`] for a fixed set of wave directions, the heading interpolation planned once.
struct SeaExcitation<'a> {
    exc: &'a Excitation<'a>,
    plan: DirectionPlan,
}

impl<'a> SeaExcitation<'a> {
    fn new(exc: &'a Excitation<'a>, thetas: &[f64]) -> Result<Self> {
        Ok(SeaExcitation { exc, plan: exc.hydro.direction_plan(thetas)? })
    }
}

impl DirectionalExcitation for SeaExcitation<'_> {
    fn directions(&self) -> &[f64] {
        self.plan.directions()
    }

    fn fill(&self, omega: f64, out: &mut DMatrix<C64>) -> Result<()> {
        let e = self.exc;
        let dirs = self.plan.directions();
        let waves: Vec<(f64, f64)> =
            dirs.iter().map(|&th| wave_k(e.bridge, e.sea, omega, th)).collect::<Result<_>>()?;
        let ks: Vec<f64> = waves.iter().map(|w| w.0).collect();
        let analysis = &e.bridge.model().analysis;
        let freqs: Vec<f64> = waves.iter().map(|&(_, sigma)| analysis.excitation_frequency(omega, sigma)).collect();
        match freqs.first() {
            // One table for every direction (no current, or a long-crested sea): at ω or σ.
            Some(&w) if freqs.iter().all(|&x| x == w) => {
                e.hydro.excitation_for_component(omega, w)?.fill(&self.plan, &ks, out)
            }
            _ => {
                for (j, ((&th, &k), &w)) in dirs.iter().zip(&ks).zip(&freqs).enumerate() {
                    out.set_column(j, &e.hydro.excitation_for_component(omega, w)?.eval(th, k)?);
                }
            }
        }
        let rows = out.nrows();
        let has_drag = e.damping.iter().any(|c| c.iter().any(|&v| v != 0.0));
        if has_drag {
            for ((col, &th), &(k, sigma)) in out.as_mut_slice().chunks_exact_mut(rows).zip(dirs).zip(&waves) {
                e.add_drag(th, k, sigma, col);
            }
        }
        Ok(())
    }
}

/// Linear drag damping (6P × 6P node DOFs of the P pontoons) from per-element coefficients.
fn drag_matrix(n_pontoons: usize, drag: &[DragElement], damping: &[[f64; 3]]) -> DMatrix<f64> {
    let n = 6 * n_pontoons;
    let mut b = DMatrix::zeros(n, n);
    for (d, c) in drag.iter().zip(damping) {
        let diag = Matrix6::from_diagonal(&nalgebra::Vector6::new(c[0], c[1], c[2], 0.0, 0.0, 0.0));
        let mut block = b.view_mut((6 * d.pontoon, 6 * d.pontoon), (6, 6));
        block += rigid::to_node(&d.link, &diag);
    }
    b
}

/// Spectral integration of a set of transfer functions over directions: per response
/// S_r(ω) = Σ_θ w_θ |Z(ω) F(ω, θ)|² S_η(ω).
fn response_spectra(
    tf: &TransferFunctions,
    dirs: &[DirectionWeight],
    wave: &[f64],
    exc: &Excitation,
) -> Result<Vec<Vec<f64>>> {
    let thetas: Vec<f64> = dirs.iter().map(|d| d.theta).collect();
    let h = tf.for_directions(&SeaExcitation::new(exc, &thetas)?)?;
    let nr = tf.responses.len();
    let mut spectra = vec![vec![0.0; h.omegas.len()]; nr];
    for (i, vals) in h.values.iter().enumerate() {
        for r in 0..nr {
            spectra[r][i] =
                dirs.iter().enumerate().map(|(j, d)| d.weight * vals[(r, j)].norm_sqr()).sum::<f64>() * wave[i];
        }
    }
    Ok(spectra)
}

/// Standard deviation of the relative velocity at every drag element and axis.
fn relative_velocity_std(
    tf: &TransferFunctions,
    dirs: &[DirectionWeight],
    wave: &[f64],
    weights: &[f64],
    exc: &Excitation,
) -> Result<Vec<[f64; 3]>> {
    let np = exc.drag.len();
    let mut var = vec![[0.0f64; 3]; np];
    for (i, fs) in tf.frequencies.iter().enumerate() {
        let w = fs.omega;
        let at = exc.at_omega(w);
        for d in dirs {
            let (f, vw) = at.at(d.theta)?;
            let up = &fs.pontoon * &f;
            for (p, el) in exc.drag.iter().enumerate() {
                let u6 = nalgebra::Vector6::from_fn(|r, _| up[6 * el.pontoon + r]);
                let x = el.link.map(C64::from) * u6;
                for j in 0..3 {
                    let rel = vw[p][j] - C64::new(0.0, w) * x[j];
                    var[p][j] += d.weight * rel.norm_sqr() * wave[i] * weights[i];
                }
            }
        }
    }
    Ok(var.into_iter().map(|v| v.map(f64::sqrt)).collect())
}

/// The sea state's current in the axes `frame` (columns = axes in global) [m/s]; zero without
/// current. This is the mean relative velocity of the water at a fixed drag element.
pub fn current_in_axes(sea: Option<&SeaState>, frame: &nalgebra::Matrix3<f64>) -> [f64; 3] {
    match sea.and_then(|s| s.current.as_ref()) {
        Some(c) => {
            let v = c.velocity();
            let l = frame.transpose() * Vector3::new(v[0], v[1], 0.0);
            [l[0], l[1], 0.0]
        }
        None => [0.0; 3],
    }
}

/// Mean relative velocity (current) at each drag element, pontoon axes.
fn mean_velocity(sea: &SeaState, drag: &[DragElement]) -> Vec<[f64; 3]> {
    drag.iter().map(|d| current_in_axes(Some(sea), &d.frame)).collect()
}

/// The frequency grid of the model's analysis settings [rad/s].
pub fn omega_grid(bridge: &Bridge) -> Vec<f64> {
    let a = &bridge.model().analysis;
    let (lo, hi, n) = (a.omega_range[0], a.omega_range[1], a.n_omega);
    (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect()
}

/// Full analysis of one sea state.
pub fn analyse(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    responses: &[Response],
    sea: &SeaState,
    omegas: &[f64],
    extra_offset_deg: f64,
    opts: &DragOptions,
) -> Result<SeaResponse> {
    crate::frequency::solve::check_frequencies(hydro, omegas)?;
    let weights = quadrature_weights(omegas)?;
    let wave = sea.discretise(omegas)?;
    let dirs = sea_directions(bridge, sea, extra_offset_deg)?;
    let drag = drag_elements(bridge);
    let mu = mean_velocity(sea, &drag);
    let mut damping = vec![[0.0f64; 3]; drag.len()];
    let mut states: Vec<DragState> = Vec::new();
    let mut report = DragReport { iterations: 0, converged: !opts.enabled, last_change: 0.0, elements: Vec::new() };
    let mut tf;
    loop {
        let bl = drag_matrix(bridge.pontoons.len(), &drag, &damping);
        let sys = System { bridge, hydro, responses, extra_damping: Some(&bl) };
        tf = sys.solve(omegas, true)?;
        if !opts.enabled || report.iterations >= opts.max_iterations {
            break;
        }
        report.iterations += 1;
        let exc = Excitation { bridge, hydro, sea, drag: &drag, damping: damping.clone() };
        let sd = relative_velocity_std(&tf, &dirs, &wave, &weights, &exc)?;
        let mut change = 0.0f64;
        states.clear();
        for (p, el) in drag.iter().enumerate() {
            let mut st = DragState {
                pontoon: el.pontoon,
                mean_velocity: mu[p],
                std_velocity: sd[p],
                damping: [0.0; 3],
                mean_force: [0.0; 3],
            };
            for j in 0..3 {
                let lin = linearise_drag(el.coeff[j], mu[p][j], sd[p][j]);
                st.damping[j] = lin.damping;
                st.mean_force[j] = lin.mean_force;
                let old = damping[p][j];
                // Under-relaxed update: the fixed point is the same, the iteration cannot oscillate.
                let new = if report.iterations == 1 { lin.damping } else { 0.5 * (old + lin.damping) };
                change = change.max((new - old).abs() / new.abs().max(1e-12));
                damping[p][j] = new;
            }
            states.push(st);
        }
        report.last_change = change;
        if change < opts.tol {
            report.converged = true;
            let bl = drag_matrix(bridge.pontoons.len(), &drag, &damping);
            let sys = System { bridge, hydro, responses, extra_damping: Some(&bl) };
            tf = sys.solve(omegas, true)?;
            break;
        }
    }
    if opts.enabled && !report.converged {
        return Err(Error::Numerical(format!(
            "drag linearisation did not converge in {} iterations (last change {:.2e})",
            opts.max_iterations, report.last_change
        )));
    }
    report.elements = states;
    let exc = Excitation { bridge, hydro, sea, drag: &drag, damping: damping.clone() };
    let spectra = response_spectra(&tf, &dirs, &wave, &exc)?;
    let stats =
        spectra.iter().map(|s| ResponseStats::from_spectrum(omegas, s, sea.duration_s)).collect::<Result<Vec<_>>>()?;
    let mean = mean_response(bridge, responses, &drag, &report.elements)?;
    check_finite(&sea.id, responses, &spectra, &stats, &mean)?;
    Ok(SeaResponse {
        case: sea.id.clone(),
        omegas: omegas.to_vec(),
        responses: responses.to_vec(),
        spectra,
        stats,
        mean,
        drag: report,
        directions: dirs,
        transfer: tf,
        wave_spectrum: wave,
    })
}

/// No NaN or infinity leaves the analysis: a non-finite spectrum value or statistic is a
/// numerical error naming the case and the response.
fn check_finite(
    case: &str,
    responses: &[Response],
    spectra: &[Vec<f64>],
    stats: &[ResponseStats],
    mean: &[f64],
) -> Result<()> {
    for (i, r) in responses.iter().enumerate() {
        let st = &stats[i];
        let ok = spectra[i].iter().all(|v| v.is_finite())
            && st.std.is_finite()
            && st.tz_s.is_finite()
            && st.expected_max.is_finite()
            && mean[i].is_finite();
        if !ok {
            return Err(Error::Numerical(format!(
                "case {case}: non-finite spectrum or statistic of {} at {}",
                r.quantity.name(),
                r.position
            )));
        }
    }
    Ok(())
}

/// Static response to the mean drag forces.
fn mean_response(
    bridge: &Bridge,
    responses: &[Response],
    drag: &[DragElement],
    states: &[DragState],
) -> Result<Vec<f64>> {
    let mut f = DVector::zeros(bridge.n_dof());
    let mut any = false;
    for (el, st) in drag.iter().zip(states) {
        let p = &bridge.pontoons[el.pontoon];
        let fb = nalgebra::Vector6::new(st.mean_force[0], st.mean_force[1], st.mean_force[2], 0.0, 0.0, 0.0);
        let fnode = el.link.transpose() * fb;
        for r in 0..6 {
            f[6 * p.node + r] += fnode[r];
            any |= fnode[r] != 0.0;
        }
    }
    if !any {
        return Ok(vec![0.0; responses.len()]);
    }
    let sol = crate::structure::statics::solve(bridge, &f)?;
    Ok(responses.iter().map(|r| r.evaluate_static(sol.displacement.as_slice())).collect())
}

/// Standard deviations of every response for many main directions, reusing the transfer
/// functions of `base` (the drag damping stays that of the base analysis): the direction sweep.
/// All directions of all offsets go through one combination pass. Returns \[offset\]\[response\].
pub fn sweep(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    sea: &SeaState,
    base: &SeaResponse,
    offsets_deg: &[f64],
) -> Result<Vec<Vec<f64>>> {
    let drag = drag_elements(bridge);
    let damping: Vec<[f64; 3]> = if base.drag.elements.is_empty() {
        vec![[0.0; 3]; drag.len()]
    } else {
        base.drag.elements.iter().map(|s| s.damping).collect()
    };
    let exc = Excitation { bridge, hydro, sea, drag: &drag, damping };
    let weights = quadrature_weights(&base.omegas)?;
    let sets: Vec<Vec<DirectionWeight>> =
        offsets_deg.iter().map(|&off| sea_directions(bridge, sea, off)).collect::<Result<_>>()?;
    let thetas: Vec<f64> = sets.iter().flatten().map(|d| d.theta).collect();
    let h = base.transfer.for_directions(&SeaExcitation::new(&exc, &thetas)?)?;
    let nr = base.responses.len();
    let mut out = vec![vec![0.0; nr]; sets.len()];
    for (i, vals) in h.values.iter().enumerate() {
        let sw = base.wave_spectrum[i] * weights[i];
        let mut col = 0;
        for (o, set) in sets.iter().enumerate() {
            for d in set {
                for r in 0..nr {
                    out[o][r] += d.weight * vals[(r, col)].norm_sqr() * sw;
                }
                col += 1;
            }
        }
    }
    let stds: Vec<Vec<f64>> = out.into_iter().map(|v| v.into_iter().map(f64::sqrt).collect()).collect();
    if let Some(o) = stds.iter().position(|row| row.iter().any(|v| !v.is_finite())) {
        return Err(Error::Numerical(format!(
            "case {}: non-finite standard deviation in the sweep at direction offset {} deg",
            sea.id, offsets_deg[o]
        )));
    }
    Ok(stds)
}
