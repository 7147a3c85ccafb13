//! Time domain against frequency domain: the checks of `floatbridge time`, as library functions.
//!
//! Each check simulates the reduced bridge ([`ReducedBridge`]) and compares it with the
//! frequency-domain result of the same model:
//! - [`regular_wave`]: the steady-state harmonic (amplitude and phase, least-squares fit at the
//!   wave frequency) against the RAO;
//! - [`sea_state`]: the standard deviations of an irregular sea against the spectral analysis,
//!   with the relative sampling error of a record of that length;
//! - [`decay`]: a numerical decay test of one mode against the modal analysis (damped period and
//!   damping ratio).
//!
//! The time domain samples displacements only; section forces come from the stiffness terms
//! ([`stiffness_only`]), so the frequency domain is evaluated for the same stiffness-only
//! responses (and, for reference, for the full ones). Units: responses in their own units
//! (m, rad, kN, kN·m) per metre of wave amplitude for RAOs; times in s; directions in degrees.

use std::f64::consts::PI;
use std::time::Instant;

use crate::C64;
use crate::error::{Error, Result};
use crate::frequency::modal::{self, Mode};
use crate::frequency::response::{Quantity, Response};
use crate::frequency::solve;
use crate::hydro::PontoonHydro;
use crate::statistics::relative_std_sampling_error;
use crate::statistics::sea_response::{self, DragOptions, SeaResponse};
use crate::structure::Bridge;
use crate::timedomain::bridge::driver::{self, RunConfig, Simulation};
use crate::timedomain::bridge::loads::{BridgeLoads, DragModel};
use crate::timedomain::bridge::reduced::{ReducedBridge, stiffness_only};
use crate::timedomain::bridge::synthesis::{Amplitudes, SynthesisOptions, WaveRecord};
use crate::timedomain::core::decay::DecayEstimate;
use crate::timedomain::core::newmark::{NewmarkParams, Output};
use crate::timedomain::core::signal::{SeriesStats, harmonic_fit, series_stats};
use crate::waves::SeaState;

/// Progress callback of a simulation: (steps done, steps in all).
pub type Progress<'a> = Option<&'a mut dyn FnMut(usize, usize)>;

/// The models a check compares: the FE model with its pontoon hydrodynamics (frequency domain)
/// and the reduced time-domain model built from them.
#[derive(Clone, Copy)]
pub struct Models<'a> {
    /// The FE model.
    pub bridge: &'a Bridge,
    /// The pontoons' hydrodynamic coefficients.
    pub hydro: &'a PontoonHydro,
    /// The reduced time-domain model.
    pub reduced: &'a ReducedBridge,
}

/// Pontoon drag in a time-domain check.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drag {
    /// ½ρCA u_r|u_r| on the relative velocity (paper Eq. 5).
    Nonlinear,
    /// The frequency domain's converged linear damping and mean force (sea states only).
    Linearised,
    /// No drag.
    None,
}

/// A regular wave: period \[s\], amplitude \[m\], direction \[deg\] (propagation, counter-clockwise
/// from X; the model's direction offset is added, as in the RAOs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularWave {
    /// Wave period \[s\].
    pub period: f64,
    /// Wave amplitude \[m\].
    pub amplitude: f64,
    /// Direction of propagation \[deg\].
    pub direction_deg: f64,
    /// Drag: [`Drag::None`] or [`Drag::Nonlinear`].
    pub drag: Drag,
}

/// One response of a regular-wave check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularRow {
    /// Frequency-domain amplitude of the stiffness-only response: RAO × wave amplitude.
    pub fd: C64,
    /// Frequency-domain amplitude of the full response (with element inertia and damping).
    pub fd_full: C64,
    /// Time-domain steady-state harmonic at the wave frequency.
    pub td: C64,
}

impl RegularRow {
    /// |TD| / |FD|.
    pub fn ratio(&self) -> f64 {
        self.td.norm() / self.fd.norm()
    }

    /// Phase of TD relative to FD \[deg\].
    pub fn phase_error_deg(&self) -> f64 {
        (self.td / self.fd).arg().to_degrees()
    }
}

/// Result of [`regular_wave`].
#[derive(Debug, Clone)]
pub struct RegularComparison {
    /// The stiffness-only responses compared (what the time domain samples).
    pub responses: Vec<Response>,
    /// One row per response.
    pub rows: Vec<RegularRow>,
    /// The simulated window.
    pub simulation: Simulation,
    /// Statistics of each simulated response.
    pub stats: Vec<SeriesStats>,
    /// Wall time of the simulation \[s\].
    pub wall_s: f64,
}

impl RegularComparison {
    /// Whether response `r` is large enough to compare (not zero by symmetry): its RAO exceeds
    /// 1e-9 of the largest.
    pub fn significant(&self, r: usize) -> bool {
        let peak = self.rows.iter().map(|x| x.fd.norm()).fold(0.0, f64::max);
        self.rows[r].fd.norm() > 1e-9 * peak
    }
}

/// Regular-wave check: the steady state of the reduced model against the RAOs of `responses`
/// (full responses; the comparison uses their stiffness-only copies).
pub fn regular_wave(
    m: Models,
    responses: &[Response],
    wave: &RegularWave,
    cfg: &RunConfig,
    progress: Progress,
) -> Result<RegularComparison> {
    let (bridge, hydro, model) = (m.bridge, m.hydro, m.reduced);
    if wave.drag == Drag::Linearised {
        return Err(Error::input("regular wave", "drag", "linearised drag needs a sea state; use none or nonlinear"));
    }
    cfg.validate()?;
    let k_only = stiffness_only(responses);
    let n_r = k_only.len();
    let both: Vec<Response> = k_only.iter().chain(responses).cloned().collect();
    let rao = solve::raos_with(bridge, hydro, &both, &[wave.period], &[wave.direction_deg])?;
    let omega = 2.0 * PI / wave.period;
    let theta = (wave.direction_deg + bridge.model().analysis.direction_offset).to_radians();
    let waves = WaveRecord::regular(model, bridge, hydro, omega, wave.amplitude, theta)?;
    let drag = if wave.drag == Drag::Nonlinear { DragModel::Nonlinear } else { DragModel::Off };
    let mut loads = BridgeLoads::new(model, &waves, drag, vec![[0.0; 3]; model.drag.len()])?;
    let t = Instant::now();
    let simulation = driver::simulate(model, &mut loads, &model.response_matrix(&k_only), cfg, progress)?;
    let wall_s = t.elapsed().as_secs_f64();
    let rows = (0..n_r)
        .map(|r| {
            let (td, _) = harmonic_fit(&simulation.time, simulation.values.column(r).as_slice(), omega)?;
            let fd = rao.values[0][(r, 0)] * wave.amplitude;
            let fd_full = rao.values[0][(n_r + r, 0)] * wave.amplitude;
            Ok(RegularRow { fd, fd_full, td })
        })
        .collect::<Result<Vec<_>>>()?;
    let stats = all_stats(&simulation)?;
    Ok(RegularComparison { responses: k_only, rows, simulation, stats, wall_s })
}

/// An irregular-sea simulation: phases, amplitudes, direction offset and drag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaStateRun {
    /// Seed of the random wave phases.
    pub seed: u64,
    /// Rayleigh-distributed component amplitudes (a Gaussian sea) instead of the paper's
    /// deterministic amplitudes.
    pub rayleigh: bool,
    /// Offset added to the sea state's main direction \[deg\].
    pub direction_offset_deg: f64,
    /// Pontoon drag.
    pub drag: Drag,
}

impl Default for SeaStateRun {
    fn default() -> Self {
        SeaStateRun { seed: 1, rayleigh: false, direction_offset_deg: 0.0, drag: Drag::Nonlinear }
    }
}

/// One response of a sea-state check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaStateRow {
    /// Frequency-domain std of the stiffness-only response.
    pub fd_std: f64,
    /// Frequency-domain std of the full response.
    pub fd_std_full: f64,
    /// Time-domain std.
    pub td_std: f64,
    /// Relative standard error of a std estimated from a record of the simulated length.
    pub sampling_error: f64,
    /// Frequency-domain mean (static drag load) and time-domain mean.
    pub fd_mean: f64,
    /// Time-domain mean.
    pub td_mean: f64,
    /// Frequency-domain and time-domain mean zero-upcrossing periods \[s\].
    pub fd_tz_s: f64,
    /// Time-domain mean zero-upcrossing period \[s\].
    pub td_tz_s: f64,
}

impl SeaStateRow {
    /// TD / FD std.
    pub fn ratio(&self) -> f64 {
        self.td_std / self.fd_std
    }

    /// (ratio − 1) in units of the sampling error.
    pub fn z(&self) -> f64 {
        (self.ratio() - 1.0) / self.sampling_error
    }
}

/// Result of [`sea_state`].
#[derive(Debug, Clone)]
pub struct SeaStateComparison {
    /// The stiffness-only responses compared.
    pub responses: Vec<Response>,
    /// One row per response.
    pub rows: Vec<SeaStateRow>,
    /// The frequency-domain analysis (stiffness-only responses first, then the full ones).
    pub frequency_domain: SeaResponse,
    /// The simulated window.
    pub simulation: Simulation,
    /// Statistics of each simulated response.
    pub stats: Vec<SeriesStats>,
    /// Statistics of the simulated wave elevation at the global origin.
    pub elevation: SeriesStats,
    /// Number of wave components and the repeat period of the synthesised sea \[s\].
    pub components: (usize, f64),
    /// Wall times \[s\]: frequency domain, wave synthesis, simulation.
    pub wall_s: [f64; 3],
}

impl SeaStateComparison {
    /// Whether response `r` is large enough to compare (not zero by symmetry).
    pub fn significant(&self, r: usize) -> bool {
        let big = self.rows.iter().map(|x| x.fd_std).fold(0.0, f64::max);
        self.rows[r].fd_std > 1e-9 * big
    }
}

/// Sea-state check: simulate `sea` with the reduced model and compare the standard deviations
/// of `responses` (full responses; compared through their stiffness-only copies) with the
/// spectral analysis of the same model and drag.
pub fn sea_state(
    m: Models,
    responses: &[Response],
    sea: &SeaState,
    run: &SeaStateRun,
    cfg: &RunConfig,
    progress: Progress,
) -> Result<SeaStateComparison> {
    let (bridge, hydro, model) = (m.bridge, m.hydro, m.reduced);
    cfg.validate()?;
    let k_only = stiffness_only(responses);
    let n_r = k_only.len();
    let both: Vec<Response> = k_only.iter().chain(responses).cloned().collect();
    let t = Instant::now();
    let drag_opts = DragOptions { enabled: run.drag != Drag::None, ..Default::default() };
    let omegas = sea_response::omega_grid(bridge);
    let fd = sea_response::analyse(bridge, hydro, &both, sea, &omegas, run.direction_offset_deg, &drag_opts)?;
    let fd_s = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let synth = SynthesisOptions {
        length: cfg.lead_in + cfg.duration,
        seed: run.seed,
        offset_deg: run.direction_offset_deg,
        amplitudes: if run.rayleigh { Amplitudes::Rayleigh } else { Amplitudes::Deterministic },
        ..Default::default()
    };
    let waves = WaveRecord::irregular(model, bridge, hydro, sea, &synth)?;
    let synth_s = t.elapsed().as_secs_f64();
    let drag = match run.drag {
        Drag::Nonlinear => DragModel::Nonlinear,
        Drag::Linearised => DragModel::Linearised(fd.drag.elements.clone()),
        Drag::None => DragModel::Off,
    };
    let mut loads = BridgeLoads::new(model, &waves, drag, model.mean_current(Some(sea)))?;
    let t = Instant::now();
    let simulation = driver::simulate(model, &mut loads, &model.response_matrix(&k_only), cfg, progress)?;
    let td_s = t.elapsed().as_secs_f64();
    let stats = all_stats(&simulation)?;
    let elevation = series_stats(&simulation.elevation, simulation.sample_dt)?;
    let rows = (0..n_r)
        .map(|r| SeaStateRow {
            fd_std: fd.stats[r].std,
            fd_std_full: fd.stats[n_r + r].std,
            td_std: stats[r].std,
            sampling_error: relative_std_sampling_error(&fd.omegas, &fd.spectra[r], cfg.duration).unwrap_or(f64::NAN),
            fd_mean: fd.mean[r],
            td_mean: stats[r].mean,
            fd_tz_s: fd.stats[r].tz_s,
            td_tz_s: stats[r].tz_s,
        })
        .collect();
    Ok(SeaStateComparison {
        responses: k_only,
        rows,
        frequency_domain: fd,
        simulation,
        stats,
        elevation,
        components: (waves.n_components(), waves.repeat_period()),
        wall_s: [fd_s, synth_s, td_s],
    })
}

/// Result of [`decay`].
#[derive(Debug, Clone)]
pub struct DecayComparison {
    /// The mode released, from the modal analysis (damped period and damping ratio included).
    pub mode: Mode,
    /// Period and damping ratio estimated from the simulated free decay.
    pub estimate: DecayEstimate,
    /// The simulated record (reduced-coordinate amplitude along the released shape).
    pub record: Output,
    /// Simulated duration \[s\].
    pub duration: f64,
    /// Wall times \[s\]: modal analysis, simulation.
    pub wall_s: [f64; 2],
}

/// Decay check: release mode `key` (label such as `Y2`, or number in period order), simulate the
/// free decay for `duration` \[s\] (default: 30 damped periods) at step `dt` \[s\], and compare with
/// the modal analysis of the modes well inside the hydrodynamic database.
pub fn decay(m: Models, key: &str, duration: Option<f64>, dt: f64) -> Result<DecayComparison> {
    let (bridge, hydro, model) = (m.bridge, m.hydro, m.reduced);
    let top = 0.9 * hydro.omega_range().1;
    let n_modes = model.omegas[..model.n_eigenmodes].iter().filter(|w| **w < top).count().clamp(1, 30);
    let t = Instant::now();
    let modes = modal::analyse_bridge_with(bridge, hydro, n_modes, true)?;
    let mode = driver::find_mode(&modes, key)?.clone();
    let modal_s = t.elapsed().as_secs_f64();
    let duration = duration.unwrap_or(30.0 * mode.damped_period);
    let t = Instant::now();
    let (estimate, record) = driver::decay(model, &mode.shape, 1.0, duration, dt, NewmarkParams::default())?;
    Ok(DecayComparison { mode, estimate, record, duration, wall_s: [modal_s, t.elapsed().as_secs_f64()] })
}

/// Statistics of every sampled response of a simulation.
pub fn all_stats(sim: &Simulation) -> Result<Vec<SeriesStats>> {
    (0..sim.values.ncols()).map(|r| series_stats(sim.values.column(r).as_slice(), sim.sample_dt)).collect()
}

/// Mean, minimum, maximum and count of `ratios` per response quantity (quantities without a
/// ratio are left out), in the order of [`Quantity::ALL`].
pub fn ratio_summary(ratios: &[(Quantity, f64)]) -> Vec<(Quantity, f64, f64, f64, usize)> {
    Quantity::ALL
        .iter()
        .filter_map(|&q| {
            let r: Vec<f64> = ratios.iter().filter(|(x, _)| *x == q).map(|(_, v)| *v).collect();
            if r.is_empty() {
                return None;
            }
            let mean = r.iter().sum::<f64>() / r.len() as f64;
            let (lo, hi) = r.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
            Some((q, mean, lo, hi, r.len()))
        })
        .collect()
}
