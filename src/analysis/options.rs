//! Option structs of the [`Analysis`](super::Analysis) front door. Every field has a default that
//! reproduces what the CLI does without flags. Units: periods in s, directions in degrees
//! (propagation, counter-clockwise from global +X), frequencies in rad/s.

use std::fmt;
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::frequency::response::{self, Response};
use crate::statistics::sea_response::DragOptions;
use crate::structure::Bridge;
use crate::timedomain::bridge::driver::RunConfig;
use crate::timedomain::bridge::reduced::ReductionOptions;
use crate::timedomain::bridge::synthesis::{SynthesisOptions, check_record_for};
use crate::timedomain::verify::{Drag, RegularWave, SeaStateRun};

/// Which response quantities an analysis evaluates.
#[derive(Debug, Clone, Default)]
pub enum Responses {
    /// The paper's quantities (Fig. 6 layout): displacements and rotations at Pos1–Pos5 and the
    /// section forces at the ends and the gauges of Pos1, 3, 5.
    #[default]
    Standard,
    /// Every DOF of every node.
    AllDofs,
    /// The six displacements/rotations of one node.
    Node(usize),
    /// A list built by the caller (e.g. with [`crate::frequency::response::section_force`]).
    Custom(Vec<Response>),
}

impl Responses {
    /// The response list for `bridge`.
    pub fn resolve(&self, bridge: &Bridge) -> Vec<Response> {
        match self {
            Responses::Standard => response::standard_set(bridge),
            Responses::AllDofs => response::all_dofs(bridge),
            Responses::Node(n) => response::at_node(bridge, *n),
            Responses::Custom(list) => list.clone(),
        }
    }
}

/// Options of [`Analysis::raos`](super::Analysis::raos).
#[derive(Debug, Clone)]
pub struct RaoOptions {
    /// Wave periods \[s\] (ascending or not; each is solved).
    pub periods: Vec<f64>,
    /// Wave directions \[deg\]; the model's direction offset is added.
    pub directions_deg: Vec<f64>,
    /// Quantities to evaluate.
    pub responses: Responses,
}

impl Default for RaoOptions {
    /// The CLI's defaults: periods 3–16 s every 0.02 s, the paper's two directions −90° and −67.5°.
    fn default() -> Self {
        let periods = (0..=650).map(|i| 3.0 + 0.02 * i as f64).collect();
        RaoOptions { periods, directions_deg: vec![-90.0, -67.5], responses: Responses::Standard }
    }
}

/// Options of [`Analysis::sea_response`](super::Analysis::sea_response) and
/// [`Analysis::sweep`](super::Analysis::sweep).
#[derive(Debug, Clone, Default)]
pub struct SeaOptions {
    /// Offset added to the sea state's main direction \[deg\].
    pub direction_offset_deg: f64,
    /// Drag linearisation (on by default, as in the paper).
    pub drag: DragOptions,
    /// Frequency grid [rad/s]; `None`: the model's `analysis` grid.
    pub omegas: Option<Vec<f64>>,
    /// Quantities to evaluate.
    pub responses: Responses,
}

/// Options of [`Analysis::modes`](super::Analysis::modes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeOptions {
    /// Number of modes, in period order.
    pub n_modes: usize,
    /// Added mass at each mode's own frequency (true) or A∞ (false).
    pub frequency_dependent: bool,
}

impl Default for ModeOptions {
    fn default() -> Self {
        ModeOptions { n_modes: 20, frequency_dependent: true }
    }
}

/// Options of [`Analysis::time_domain`](super::Analysis::time_domain): the reduced model and the
/// time stepping of its simulations.
#[derive(Debug, Clone, Default)]
pub struct TimeDomainOptions {
    /// Modal reduction and radiation-memory fit.
    pub reduction: ReductionOptions,
    /// Time step, lead-in, ramp and output step, and the analysed duration of a sea state
    /// (3 h by default) when [`Self::duration`] is `None`.
    pub run: RunConfig,
    /// Analysed duration \[s\] of whichever check runs (after the lead-in); `None`: the check's
    /// default, `run.duration` for a sea state, 20 wave periods for a regular wave, 30 damped
    /// periods of the mode for a decay test.
    pub duration: Option<f64>,
    /// Phases, amplitudes, offset and drag of sea-state simulations.
    pub sea: SeaStateRun,
    /// Called as the sea-state and regular-wave simulations advance; `None` (the default):
    /// no progress report.
    pub progress: Option<ProgressCallback>,
}

/// A progress report `(done, total)` in time steps of a simulation, called on the simulating
/// thread (e.g. to move a terminal progress bar).
#[derive(Clone)]
pub struct ProgressCallback(Arc<dyn Fn(usize, usize) + Send + Sync>);

impl ProgressCallback {
    /// Wraps `report(done, total)`.
    pub fn new(report: impl Fn(usize, usize) + Send + Sync + 'static) -> Self {
        ProgressCallback(Arc::new(report))
    }

    /// Reports that `done` of `total` time steps are simulated.
    pub fn report(&self, done: usize, total: usize) {
        (self.0)(done, total)
    }
}

impl fmt::Debug for ProgressCallback {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("ProgressCallback(..)")
    }
}

/// What a time-domain run checks against the frequency domain (the three modes of
/// `floatbridge time`).
#[derive(Debug, Clone, PartialEq)]
pub enum TimeCheck {
    /// An irregular sea state of the sea-state file.
    SeaState,
    /// A regular wave.
    Regular(RegularWave),
    /// A numerical decay test of a mode; its duration is chosen from the mode unless given.
    Decay,
}

impl TimeCheck {
    /// The analysed duration \[s\] when none is given: 3 h for a sea state, 20 periods for a
    /// regular wave; 0 for a decay test (whose duration depends on the mode).
    pub fn default_duration(&self) -> f64 {
        match self {
            TimeCheck::SeaState => 10800.0,
            TimeCheck::Regular(w) => 20.0 * w.period,
            TimeCheck::Decay => 0.0,
        }
    }
}

impl TimeDomainOptions {
    /// The analysed duration \[s\] of a sea state: [`Self::duration`], else `run.duration`.
    pub fn sea_duration(&self) -> f64 {
        self.duration.unwrap_or(self.run.duration)
    }

    /// Refuses, before the expensive reduced model is built, a sea-state wave record of
    /// `run.lead_in` + [`Self::sea_duration`] \[s\] (sampled as [`SynthesisOptions::default`] does) for the
    /// pontoons and drag elements of `bridge` that exceeds the limits of
    /// [`check_record_for`] (an input error naming `length/sample_dt`, or
    /// `length/sample_dt/pontoon_type.drag.cells` when the drag strips make it too wide).
    pub fn check_sea_record(&self, bridge: &Bridge) -> Result<()> {
        check_record_for(bridge, self.run.lead_in + self.sea_duration(), SynthesisOptions::default().sample_dt)
    }

    /// Refuses options a run of `check` cannot use, naming the field (`run.dt`,
    /// `reduction.matrix_fit.pole_pairs`, ...; the regular wave's as `regular.period`, ...):
    /// non-positive or non-finite steps, tolerances and durations, negative lead-in or ramp,
    /// zero counts, linearised drag in a regular wave, and runs whose step or sample count
    /// exceeds [`crate::model::limits`] (a duration of 1e12 s would otherwise allocate or run
    /// for ever). `duration` is the requested duration (`None`: the check's default, also in
    /// [`Self::run`]); `welch_segment` \[s\] the segment length of the response spectra.
    pub fn validate(&self, check: &TimeCheck, duration: Option<f64>, welch_segment: f64) -> Result<()> {
        self.validate_with(check, duration, Some(welch_segment))
    }

    /// [`Self::validate`] without the spectra's segment length: what a run of `check` itself
    /// uses (the [`Analysis`](super::Analysis) checks write no spectra).
    pub fn validate_run(&self, check: &TimeCheck, duration: Option<f64>) -> Result<()> {
        self.validate_with(check, duration, None)
    }

    fn validate_with(&self, check: &TimeCheck, duration: Option<f64>, welch_segment: Option<f64>) -> Result<()> {
        use crate::model::limits;
        let positive = |v: f64, name: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::Usage(format!("`{name}` must be a finite number > 0, got {}", crate::error::shown(v))))
            }
        };
        let (run, red) = (&self.run, &self.reduction);
        positive(run.dt, "run.dt")?;
        positive(run.output_dt, "run.output_dt")?;
        positive(red.omega_max, "reduction.omega_max")?;
        positive(red.fit.target_error, "reduction.fit.target_error")?;
        positive(red.fit.skip_tolerance, "reduction.fit.skip_tolerance")?;
        if let Some(w) = welch_segment {
            positive(w, "welch_segment")?;
        }
        if let Some(d) = duration {
            positive(d, "run.duration")?;
        }
        if !(run.lead_in.is_finite() && run.lead_in >= 0.0 && run.ramp.is_finite() && run.ramp >= 0.0) {
            return Err(Error::Usage("`run.lead_in` and `run.ramp` must be finite numbers >= 0".into()));
        }
        if red.matrix_fit.pole_pairs == 0 {
            return Err(Error::Usage("`reduction.matrix_fit.pole_pairs` must be >= 1".into()));
        }
        if red.n_modes == Some(0) {
            return Err(Error::Usage("`reduction.n_modes` must be >= 1".into()));
        }
        if let TimeCheck::Regular(w) = check {
            positive(w.period, "regular.period")?;
            positive(w.amplitude, "regular.amplitude")?;
            crate::model::args::angle(w.direction_deg, "`regular.direction_deg`")?;
            if w.drag == Drag::Linearised {
                return Err(Error::Usage(
                    "regular waves take `regular.drag` none or nonlinear (linearised needs a sea state)".into(),
                ));
            }
        }
        crate::model::args::angle(self.sea.direction_offset_deg, "`sea.direction_offset_deg`")?;
        let duration = duration.unwrap_or_else(|| check.default_duration());
        let steps = (run.lead_in + duration) / run.dt;
        let samples = duration / run.output_dt;
        if steps.is_nan() || steps > limits::MAX_TIME_STEPS as f64 {
            return Err(Error::Usage(format!(
                "`run.duration`/`run.lead_in`/`run.dt`: {steps:.3e} time steps, more than the limit of {} (floatbridge::model::limits)",
                limits::MAX_TIME_STEPS
            )));
        }
        if samples.is_nan() || samples > limits::MAX_OUTPUT_SAMPLES as f64 {
            return Err(Error::Usage(format!(
                "`run.duration`/`run.output_dt`: {samples:.3e} output samples, more than the limit of {} (floatbridge::model::limits)",
                limits::MAX_OUTPUT_SAMPLES
            )));
        }
        if let Some(m) = red.n_modes {
            limits::usage_count(m, limits::MAX_MODES, "`reduction.n_modes`")?;
        }
        limits::usage_count(red.matrix_fit.pole_pairs, 500, "`reduction.matrix_fit.pole_pairs`")?;
        limits::usage_count(red.fit.max_order, 200, "`reduction.fit.max_order`")
    }
}
