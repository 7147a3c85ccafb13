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

pub use options::{ModeOptions, RaoOptions, Responses, SeaOptions, TimeCheck, TimeDomainOptions};

use crate::calibrate::{self, Input, Observation, Report, Setup};
use crate::error::Result;
use crate::frequency::modal::{self, Mode};
use crate::frequency::response::Response;
use crate::frequency::solve::{self, DirectionalTransfer};
use crate::hydro::PontoonHydro;
use crate::model::ModelFile;
use crate::statistics::sea_response::{self, SeaResponse};
use crate::structure::Bridge;
use crate::structure::statics::{self, StaticSolution};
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
pub struct Analysis {
    file: ModelFile,
    overrides: Vec<String>,
    bridge: Bridge,
    hydro: PontoonHydro,
    seas: SeaStates,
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
        let file = ModelFile::load(model, overrides)?;
        let bridge = Bridge::build(&file)?;
        let hydro = PontoonHydro::load(&bridge)?;
        let seas = SeaStates::load(paper_seastates_path())?;
        Ok(Analysis { file, overrides: overrides.to_vec(), bridge, hydro, seas })
    }

    /// Replaces the sea states by those of `path` (TOML, the format of `inputs/seastates.toml`).
    pub fn with_seastates(mut self, path: &Path) -> Result<Analysis> {
        self.seas = SeaStates::load(path)?;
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

    /// The pontoons' hydrodynamic coefficients.
    pub fn hydro(&self) -> &PontoonHydro {
        &self.hydro
    }

    /// The sea states.
    pub fn seastates(&self) -> &SeaStates {
        &self.seas
    }

    /// One sea state by its test number, e.g. `"532"`.
    pub fn sea_state(&self, case: &str) -> Result<&SeaState> {
        self.seas.case(case)
    }

    /// Regular-wave transfer functions (no drag: its linearisation depends on the sea state).
    pub fn raos(&self, opts: &RaoOptions) -> Result<Raos> {
        let responses = opts.responses.resolve(&self.bridge);
        let transfer = solve::raos(&self.bridge, &responses, &opts.periods, &opts.directions_deg)?;
        Ok(Raos { responses, transfer })
    }

    /// Response spectra and statistics in sea state `case`, with linearised drag.
    pub fn sea_response(&self, case: &str, opts: &SeaOptions) -> Result<SeaResponse> {
        let sea = self.seas.case(case)?;
        let responses = opts.responses.resolve(&self.bridge);
        let omegas = opts.omegas.clone().unwrap_or_else(|| sea_response::omega_grid(&self.bridge));
        sea_response::analyse(
            &self.bridge,
            &self.hydro,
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
        sea_response::sweep(&self.bridge, &self.hydro, self.seas.case(case)?, base, offsets_deg)
    }

    /// Natural modes with frequency-dependent added mass, labels, damping and damped poles.
    pub fn modes(&self, opts: &ModeOptions) -> Result<Vec<Mode>> {
        modal::analyse_bridge(&self.bridge, opts.n_modes, opts.frequency_dependent)
    }

    /// Static point loads, e.g. `"Pos3:FZ=-6396"` (see [`statics::parse_load`]), with the
    /// standard responses.
    pub fn statics(&self, loads: &str) -> Result<Statics> {
        let loads = statics::parse_load(loads)?;
        let solution = statics::solve(&self.bridge, &statics::load_vector(&self.bridge, &loads)?)?;
        let responses = Responses::Standard.resolve(&self.bridge);
        let values = responses.iter().map(|r| r.evaluate_static(solution.displacement.as_slice())).collect();
        Ok(Statics { solution, responses, values })
    }

    /// The reduced time-domain model, ready for its checks against the frequency domain.
    ///
    /// The sea-state wave record of `opts.run` (lead-in + duration) is checked first
    /// ([`TimeDomainOptions::check_sea_record`], as `floatbridge time --case` does): an
    /// oversized record is refused with an input error before the reduced model is built.
    pub fn time_domain(&self, opts: &TimeDomainOptions) -> Result<TimeDomain<'_>> {
        opts.check_sea_record(&self.bridge)?;
        let model = ReducedBridge::build(&self.bridge, &self.hydro, &opts.reduction)?;
        Ok(TimeDomain { analysis: self, model, opts: opts.clone() })
    }

    /// The calibration input for `observations` with the default settings (all default effects,
    /// default holdout, fit on `fit_n_omega` frequencies); adjust its fields, then
    /// [`Self::calibrate`].
    pub fn calibration_input(&self, observations: Vec<Observation>, fit_n_omega: Option<usize>) -> Input {
        let setup = Setup {
            model_path: self.file.path.clone(),
            overrides: self.overrides.clone(),
            seastates: self.seas.clone(),
            n_modes: ModeOptions::default().n_modes,
        };
        Input::new(setup, observations, fit_n_omega)
    }

    /// Runs the calibration loop (residuals, effect tracing, refit, before/after).
    pub fn calibrate(&self, input: &Input) -> Result<Report> {
        calibrate::calibrate(input)
    }
}

/// The reduced time-domain model of an [`Analysis`] and its checks.
pub struct TimeDomain<'a> {
    analysis: &'a Analysis,
    model: ReducedBridge,
    opts: TimeDomainOptions,
}

impl TimeDomain<'_> {
    fn models(&self) -> Models<'_> {
        Models { bridge: &self.analysis.bridge, hydro: &self.analysis.hydro, reduced: &self.model }
    }

    /// The reduced model.
    pub fn model(&self) -> &ReducedBridge {
        &self.model
    }

    /// Steady state in a regular wave against the RAOs of the standard responses; the run lasts
    /// 20 periods after the lead-in.
    pub fn regular_wave(&self, wave: &RegularWave) -> Result<RegularComparison> {
        let a = self.analysis;
        let cfg = RunConfig { duration: 20.0 * wave.period, ..self.opts.run };
        let responses = Responses::Standard.resolve(&a.bridge);
        verify::regular_wave(self.models(), &responses, wave, &cfg, None)
    }

    /// Irregular sea state `case` against the spectral analysis of the standard responses.
    pub fn sea_state(&self, case: &str) -> Result<SeaStateComparison> {
        let a = self.analysis;
        let responses = Responses::Standard.resolve(&a.bridge);
        let sea = a.seas.case(case)?;
        verify::sea_state(self.models(), &responses, sea, &self.opts.sea, &self.opts.run, None)
    }

    /// Numerical decay test of mode `key` (label such as `Y2`, or number) against the modal
    /// analysis.
    pub fn decay(&self, key: &str) -> Result<DecayComparison> {
        verify::decay(self.models(), key, None, self.opts.run.dt)
    }
}
