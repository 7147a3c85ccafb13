//! The front door: [`Analysis`] holds a model (file and `--set`-style overrides), the bridge
//! built from it, the pontoons' hydrodynamics and the sea states, and offers every analysis of
//! the crate as one method with an option struct ([`options`]).
//!
//! ```no_run
//! use floatbridge::analysis::{Analysis, RaoOptions, SeaOptions};
//!
//! let bridge = Analysis::paper_bridge()?;
//! let raos = bridge.raos(&RaoOptions { periods: vec![6.0, 8.0], ..Default::default() })?;
//! let sea = bridge.sea_response("532", &SeaOptions::default())?;
//! println!("{} frequencies, YG at Pos1: std {:.3} m", raos.transfer.values.len(), sea.stats[0].std);
//! # Ok::<(), floatbridge::Error>(())
//! ```
//!
//! Units: kN, tonne, m, s; angles in degrees here (radians inside the stages).

pub mod options;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

pub use options::{ModeOptions, ProgressCallback, RaoOptions, Responses, SeaOptions, TimeCheck, TimeDomainOptions};

use crate::calibrate::{self, Input, Observation, Report, Setup};
use crate::error::Result;
use crate::frequency::modal::{self, Mode};
use crate::frequency::response::Response;
use crate::frequency::solve::{self, DirectionalTransfer, RaoSolver};
use crate::hydro::PontoonHydro;
use crate::model::ModelFile;
use crate::statistics::sea_response::{self, SeaResponse};
use crate::structure::Bridge;
use crate::structure::statics::{self, StaticLoad, StaticSolution};
use crate::timedomain::bridge::driver::RunConfig;
use crate::timedomain::bridge::reduced::ReducedBridge;
use crate::timedomain::verify::{self, DecayComparison, Models, RegularComparison, RegularWave, SeaStateComparison};
use crate::waves::{SeaState, SeaStates};

/// Path of the paper's bridge shipped with the crate (`inputs/bridge.toml`).
pub fn paper_model_path() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/bridge.toml"))
}

/// Path of the paper's sea states shipped with the crate (`inputs/seastates.toml`, Table 4).
pub fn paper_seastates_path() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/seastates.toml"))
}

/// A model ready to analyse: the loaded file, the FE model, the pontoon hydrodynamics and the
/// sea states.
///
/// The model file and the FE model are loaded (and validated) when the analysis is opened, and
/// so is a sea-state file given to [`Self::open_with_seas`]; the pontoons' hydrodynamic databases
/// ([`Self::hydro`]) and the paper's sea states on first use, then shared by every analysis
/// (RAOs, modes, sea responses, time domain); an analysis that needs neither ([`Self::statics`])
/// neither reads them nor fails on them.
pub struct Analysis {
    file: ModelFile,
    overrides: Vec<String>,
    bridge: Bridge,
    hydro: OnceLock<PontoonHydro>,
    seas: OnceLock<SeaStates>,
}

/// Transfer functions of [`Analysis::raos`]: per ω, n_resp × n_dir complex amplitudes per metre
/// of wave amplitude, with the responses they belong to.
pub struct Raos {
    /// The evaluated responses (rows of each matrix).
    pub responses: Vec<Response>,
    /// ω [rad/s], directions \[rad\] and values.
    pub transfer: DirectionalTransfer,
}

/// Result of [`Analysis::statics`]: the solution and the value of every response.
pub struct Statics {
    /// Displacements, loads and reactions at every DOF.
    pub solution: StaticSolution,
    /// The evaluated responses.
    pub responses: Vec<Response>,
    /// Static value of each response (m, rad, kN, kN·m).
    pub values: Vec<f64>,
}

impl Analysis {
    /// The paper's bridge (`inputs/bridge.toml`) with the paper's sea states.
    pub fn paper_bridge() -> Result<Analysis> {
        Analysis::open(&paper_model_path(), &[])
    }

    /// A model file with overrides `KEY=VALUE` (as `--set`), with the paper's sea states.
    pub fn open(model: &Path, overrides: &[String]) -> Result<Analysis> {
        Analysis::open_with_seas(model, overrides, None)
    }

    /// A model file with overrides `KEY=VALUE` (as `--set`) and the sea states of `seastates`
    /// (TOML, the format of `inputs/seastates.toml`; `None`: the paper's,
    /// [`paper_seastates_path`], read on first use). Errors name the file and field at fault.
    pub fn open_with_seas(model: &Path, overrides: &[String], seastates: Option<&Path>) -> Result<Analysis> {
        let file = ModelFile::load(model, overrides)?;
        let bridge = Bridge::build(&file)?;
        let seas = match seastates {
            Some(path) => OnceLock::from(SeaStates::load(path)?),
            None => OnceLock::new(),
        };
        Ok(Analysis { file, overrides: overrides.to_vec(), bridge, hydro: OnceLock::new(), seas })
    }

    /// Replaces the sea states by those of `path` (TOML, the format of `inputs/seastates.toml`).
    pub fn with_seastates(mut self, path: &Path) -> Result<Analysis> {
        self.seas = OnceLock::from(SeaStates::load(path)?);
        Ok(self)
    }

    /// The loaded model file.
    pub fn model(&self) -> &ModelFile {
        &self.file
    }

    /// The FE model of the bridge.
    pub fn bridge(&self) -> &Bridge {
        &self.bridge
    }

    /// The pontoons' hydrodynamic coefficients, read from their databases on the first call (an
    /// input error names a missing or malformed database).
    pub fn hydro(&self) -> Result<&PontoonHydro> {
        if let Some(h) = self.hydro.get() {
            return Ok(h);
        }
        let h = PontoonHydro::load(&self.bridge)?;
        Ok(self.hydro.get_or_init(|| h))
    }

    /// The sea states (the paper's are read on the first call).
    pub fn seastates(&self) -> Result<&SeaStates> {
        if let Some(s) = self.seas.get() {
            return Ok(s);
        }
        let s = SeaStates::load(paper_seastates_path())?;
        Ok(self.seas.get_or_init(|| s))
    }

    /// One sea state by its test number, e.g. `"532"`.
    pub fn sea_state(&self, case: &str) -> Result<&SeaState> {
        self.seastates()?.case(case)
    }

    /// Regular-wave transfer functions (no drag: its linearisation depends on the sea state).
    pub fn raos(&self, opts: &RaoOptions) -> Result<Raos> {
        let responses = opts.responses.resolve(&self.bridge);
        solve::check_periods(&opts.periods)?;
        let transfer = solve::raos_with(&self.bridge, self.hydro()?, &responses, &opts.periods, &opts.directions_deg)?;
        Ok(Raos { responses, transfer })
    }

    /// The regular-wave problem of `responses` solved at the wave periods \[s\], ready to give the
    /// RAOs of any directions a few at a time ([`RaoSolver::directions_into`]), so that a caller
    /// can write each chunk before solving the next; [`Self::raos`] in one go. The periods are
    /// checked before the hydrodynamic databases are read.
    pub fn rao_solver(&self, responses: &[Response], periods: &[f64]) -> Result<RaoSolver<'_>> {
        solve::check_periods(periods)?;
        RaoSolver::with_hydro(&self.bridge, self.hydro()?, responses, periods)
    }

    /// Response spectra and statistics in sea state `case`, with linearised drag.
    pub fn sea_response(&self, case: &str, opts: &SeaOptions) -> Result<SeaResponse> {
        let sea = self.sea_state(case)?;
        let responses = opts.responses.resolve(&self.bridge);
        let omegas = opts.omegas.clone().unwrap_or_else(|| sea_response::omega_grid(&self.bridge));
        sea_response::analyse(
            &self.bridge,
            self.hydro()?,
            &responses,
            sea,
            &omegas,
            opts.direction_offset_deg,
            &opts.drag,
        )
    }

    /// Standard deviation of every response of `base` (a [`Self::sea_response`] of `case`) for
    /// each main-direction offset \[deg\], reusing its transfer functions: `[offset][response]`.
    pub fn sweep(&self, case: &str, base: &SeaResponse, offsets_deg: &[f64]) -> Result<Vec<Vec<f64>>> {
        let sea = self.sea_state(case)?;
        sea_response::sweep(&self.bridge, self.hydro()?, sea, base, offsets_deg)
    }

    /// Natural modes with frequency-dependent added mass, labels, damping and damped poles.
    pub fn modes(&self, opts: &ModeOptions) -> Result<Vec<Mode>> {
        modal::analyse_bridge_with(&self.bridge, self.hydro()?, opts.n_modes, opts.frequency_dependent)
    }

    /// Static point loads, e.g. `"Pos3:FZ=-6396"` (see [`statics::parse_load`]), with the
    /// standard responses.
    pub fn statics(&self, loads: &str) -> Result<Statics> {
        self.static_loads(&statics::parse_load(loads)?)
    }

    /// Static point loads already parsed (e.g. several `--load` specifications, each by
    /// [`statics::parse_load`]), with the standard responses.
    pub fn static_loads(&self, loads: &[StaticLoad]) -> Result<Statics> {
        let solution = statics::solve(&self.bridge, &statics::load_vector(&self.bridge, loads)?)?;
        let responses = Responses::Standard.resolve(&self.bridge);
        let values = responses.iter().map(|r| r.evaluate_static(solution.displacement.as_slice())).collect();
        Ok(Statics { solution, responses, values })
    }

    /// The reduced time-domain model, ready for its checks against the frequency domain.
    ///
    /// The options every check uses (time step, lead-in, ramp, output step, reduction and fit)
    /// are validated first ([`TimeDomainOptions::validate_run`], as `floatbridge time` does), so
    /// a bad value is refused with a usage error naming the field before the reduced model is
    /// built. What only one check uses (the regular wave, the sea-state duration and its wave
    /// record) is validated by that check.
    pub fn time_domain(&self, opts: &TimeDomainOptions) -> Result<TimeDomain<'_>> {
        opts.validate_run(&TimeCheck::Decay, None)?;
        let hydro = self.hydro()?;
        let model = ReducedBridge::build(&self.bridge, hydro, &opts.reduction)?;
        Ok(TimeDomain { analysis: self, hydro, model, opts: opts.clone() })
    }

    /// The calibration input for `observations` with the default settings (all default effects,
    /// default holdout, fit on `fit_n_omega` frequencies); adjust its fields, then
    /// [`Self::calibrate`].
    pub fn calibration_input(&self, observations: Vec<Observation>, fit_n_omega: Option<usize>) -> Result<Input> {
        let setup = Setup {
            model_path: self.file.path.clone(),
            overrides: self.overrides.clone(),
            seastates: self.seastates()?.clone(),
            n_modes: ModeOptions::default().n_modes,
        };
        Ok(Input::new(setup, observations, fit_n_omega))
    }

    /// Runs the calibration loop (residuals, effect tracing, refit, before/after).
    pub fn calibrate(&self, input: &Input) -> Result<Report> {
        calibrate::calibrate(input)
    }
}

/// The reduced time-domain model of an [`Analysis`] and its checks.
pub struct TimeDomain<'a> {
    analysis: &'a Analysis,
    hydro: &'a PontoonHydro,
    model: ReducedBridge,
    opts: TimeDomainOptions,
}

impl TimeDomain<'_> {
    fn models(&self) -> Models<'_> {
        Models { bridge: &self.analysis.bridge, hydro: self.hydro, reduced: &self.model }
    }

    /// The reduced model.
    pub fn model(&self) -> &ReducedBridge {
        &self.model
    }

    /// Steady state in a regular wave against the RAOs of the standard responses; the run lasts
    /// [`TimeDomainOptions::duration`] (default 20 periods) after the lead-in. The wave and the
    /// duration are validated first (a usage error naming `regular.period`, `run.duration`, ...;
    /// [`TimeDomainOptions::validate_run`]).
    pub fn regular_wave(&self, wave: &RegularWave) -> Result<RegularComparison> {
        let a = self.analysis;
        let check = TimeCheck::Regular(*wave);
        let cfg =
            RunConfig { duration: self.opts.duration.unwrap_or_else(|| check.default_duration()), ..self.opts.run };
        self.opts.validate_run(&check, Some(cfg.duration))?;
        let responses = Responses::Standard.resolve(&a.bridge);
        self.with_progress(|p| verify::regular_wave(self.models(), &responses, wave, &cfg, p))
    }

    /// Irregular sea state `case` against the spectral analysis of the standard responses, over
    /// [`TimeDomainOptions::sea_duration`] after the lead-in.
    ///
    /// The duration is validated and the wave record (lead-in + duration) checked first
    /// ([`TimeDomainOptions::check_sea_record`], as `floatbridge time --case` does): an
    /// oversized record is refused with an input error before anything is allocated for it.
    pub fn sea_state(&self, case: &str) -> Result<SeaStateComparison> {
        let a = self.analysis;
        let sea = a.sea_state(case)?;
        let cfg = RunConfig { duration: self.opts.sea_duration(), ..self.opts.run };
        self.opts.validate_run(&TimeCheck::SeaState, Some(cfg.duration))?;
        self.opts.check_sea_record(&a.bridge)?;
        let responses = Responses::Standard.resolve(&a.bridge);
        self.with_progress(|p| verify::sea_state(self.models(), &responses, sea, &self.opts.sea, &cfg, p))
    }

    /// Runs `simulate` with the progress callback of the options, if any.
    fn with_progress<T>(&self, simulate: impl FnOnce(verify::Progress<'_>) -> Result<T>) -> Result<T> {
        match &self.opts.progress {
            Some(cb) => simulate(Some(&mut |done, total| cb.report(done, total))),
            None => simulate(None),
        }
    }

    /// Numerical decay test of mode `key` (label such as `Y2`, or number) against the modal
    /// analysis, over [`TimeDomainOptions::duration`] (default 30 damped periods of the mode),
    /// validated first (a usage error naming `run.duration`).
    pub fn decay(&self, key: &str) -> Result<DecayComparison> {
        self.opts.validate_run(&TimeCheck::Decay, self.opts.duration)?;
        verify::decay(self.models(), key, self.opts.duration, self.opts.run.dt)
    }
}
