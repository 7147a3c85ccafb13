//! The simulation driver of the reduced bridge: run configuration, the analysed window of a
//! simulation under [`BridgeLoads`], and the numerical decay test of a mode.

use nalgebra::{DMatrix, DVector};

use super::loads::BridgeLoads;
use super::reduced::ReducedBridge;
use crate::error::{Error, Result};
use crate::frequency::modal::Mode;
use crate::timedomain::core::decay::{DecayEstimate, decay_test};
use crate::timedomain::core::newmark::{NewmarkParams, Output, RunOptions};

/// Time stepping and output of one simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunConfig {
    /// Time step \[s\].
    pub dt: f64,
    /// Simulated time before the analysed window (ramp and transient) \[s\].
    pub lead_in: f64,
    /// Length of the analysed window \[s\].
    pub duration: f64,
    /// Load ramp \[s\].
    pub ramp: f64,
    /// Output sample step \[s\] (rounded to whole time steps).
    pub output_dt: f64,
    /// Newmark-β parameters of the integrator.
    pub params: NewmarkParams,
    /// Corrector evaluations of the drag per step.
    pub corrector_iterations: usize,
}

impl Default for RunConfig {
    /// dt = 0.01 s, 100 s ramp and 300 s lead-in, 3 h window, output every 0.1 s, the paper's
    /// β = 0.256, γ = 0.505.
    fn default() -> Self {
        Self {
            dt: 0.01,
            lead_in: 300.0,
            duration: 10800.0,
            ramp: 100.0,
            output_dt: 0.1,
            params: NewmarkParams::default(),
            corrector_iterations: 1,
        }
    }
}

impl RunConfig {
    /// Checks the values (named errors for the command line).
    pub fn validate(&self) -> Result<()> {
        let bad = |field: &str, rule: &str| Err(Error::input("time-domain run", field, rule.to_string()));
        let pos = |x: f64| x.is_finite() && x > 0.0;
        let nonneg = |x: f64| x.is_finite() && x >= 0.0;
        if !pos(self.dt) {
            return bad("dt", "must be a finite number > 0 [s]");
        }
        if !pos(self.duration) {
            return bad("duration", "must be a finite number > 0 [s]");
        }
        if !nonneg(self.lead_in) || !nonneg(self.ramp) {
            return bad("lead_in/ramp", "must be finite numbers >= 0 [s]");
        }
        if !(pos(self.output_dt) && self.output_dt >= self.dt) {
            return bad("output_dt", "must be >= dt [s]");
        }
        if self.duration < 10.0 * self.output_dt {
            return bad("duration", "must cover at least 10 output samples");
        }
        Ok(())
    }

    /// Output every this many steps.
    pub fn output_every(&self) -> usize {
        ((self.output_dt / self.dt).round() as usize).max(1)
    }
}

/// Sampled responses of the analysed window.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// Sample times \[s\] (from the end of the lead-in).
    pub time: Vec<f64>,
    /// `values[(s, r)]`: response r at `time[s]`.
    pub values: DMatrix<f64>,
    /// Incident wave elevation at the global origin \[m\].
    pub elevation: Vec<f64>,
    /// Sample step \[s\].
    pub sample_dt: f64,
}

/// Runs the reduced model under `loads`, sampling `response` (n_r × N, see
/// [`ReducedBridge::response_matrix`]); returns the window after the lead-in.
pub fn simulate(
    model: &ReducedBridge,
    loads: &mut BridgeLoads,
    response: &DMatrix<f64>,
    cfg: &RunConfig,
    progress: Option<&mut dyn FnMut(usize, usize)>,
) -> Result<Simulation> {
    cfg.validate()?;
    let mut sim = model.simulator(cfg.dt, cfg.params)?;
    let every = cfg.output_every();
    let opts = RunOptions {
        duration: cfg.lead_in + cfg.duration,
        ramp: cfg.ramp,
        output_every: every,
        corrector_iterations: cfg.corrector_iterations,
        initial_displacement: None,
        initial_velocity: None,
    };
    let out: Output = sim.run(loads, response, &opts, progress)?;
    let first = out.time.iter().position(|t| *t >= cfg.lead_in - 1e-9).unwrap_or(out.time.len());
    let time: Vec<f64> = out.time[first..].to_vec();
    let values = out.responses.rows(first, time.len()).into_owned();
    let elevation = time.iter().map(|t| loads.elevation(*t)).collect();
    Ok(Simulation { time, values, elevation, sample_dt: every as f64 * cfg.dt })
}

/// Finds a mode by label (e.g. "Y2", case-insensitive) or by 1-based number in `modes`.
pub fn find_mode<'m>(modes: &'m [Mode], key: &str) -> Result<&'m Mode> {
    let by_label = modes.iter().find(|m| m.label.eq_ignore_ascii_case(key.trim()));
    let by_number = key.trim().parse::<usize>().ok().and_then(|k| k.checked_sub(1)).and_then(|k| modes.get(k));
    by_label.or(by_number).ok_or_else(|| {
        let labels: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
        Error::input(
            "decay test",
            "mode",
            format!("unknown mode `{key}`; known: {} (or a number 1..={})", labels.join(", "), modes.len()),
        )
    })
}

/// Numerical decay test of the reduced model released from the full-DOF `shape` (scaled so that
/// its largest translation is `amplitude` \[m\]), free motion for `duration` \[s\]. The record is
/// the reduced-coordinate amplitude along the released shape.
pub fn decay(
    model: &ReducedBridge,
    shape: &DVector<f64>,
    amplitude: f64,
    duration: f64,
    dt: f64,
    params: NewmarkParams,
) -> Result<(DecayEstimate, Output)> {
    let peak = (0..shape.len()).filter(|i| i % 6 < 3).map(|i| shape[i].abs()).fold(0.0, f64::max);
    if !(peak > 0.0 && amplitude.is_finite() && amplitude > 0.0) {
        return Err(Error::input("decay test", "shape/amplitude", "need a non-zero shape and amplitude > 0"));
    }
    let q0 = model.project(&(shape * (amplitude / peak)))?;
    let mut sim = model.simulator(dt, params)?;
    decay_test(&mut sim, &q0, None, duration)
}
