//! `floatbridge time`: time-domain verification of a frequency-domain case (Cummins equation,
//! Newmark-β, fitted radiation memory, nonlinear Morison drag), a regular wave, or a numerical
//! decay test.

use super::ModelArgs;
use super::stats::default_seastates;
use floatbridge::analysis::{TimeCheck, TimeDomainOptions};
use floatbridge::frequency::response;
use floatbridge::hydro::PontoonHydro;
use floatbridge::report::table::{FormatChoice, TableOut};
use floatbridge::report::timedomain as out;
use floatbridge::structure::Bridge;
use floatbridge::timedomain::bridge::driver::RunConfig;
use floatbridge::timedomain::bridge::fitdata::{AInfSource, FitDataOptions};
use floatbridge::timedomain::bridge::reduced::{ReducedBridge, ReductionOptions};
use floatbridge::timedomain::verify::{self, Drag, Models, RegularWave, SeaStateRun};
use floatbridge::timedomain::{FitOptions, MatrixFitOptions, NewmarkParams};
use floatbridge::waves::{SeaState, SeaStates};
use floatbridge::{Error, Result};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Source of A∞.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AInfArg {
    /// Kramers–Kronig estimate.
    Kk,
    /// The database value.
    Database,
}

/// Drag of the pontoons in the simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DragArg {
    /// ½ρCA u_r|u_r| on the relative velocity (paper Eq. 5).
    Nonlinear,
    /// The frequency domain's converged linear damping and mean force.
    Linearised,
    /// No drag.
    None,
}

/// Simulates an irregular sea state (`--case`), a regular wave (`--regular-period`) or a decay
/// test (`--decay`) with the reduced time-domain model and compares with the frequency domain;
/// writes DIR/series.csv, DIR/stats.csv, DIR/spectra.csv, DIR/compare.csv and DIR/compare.svg
/// (DIR/regular.csv for a regular wave; DIR/decay.csv and DIR/decay_summary.csv for a decay);
/// the tables as .parquet with `--format parquet`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Sea-state file (TOML). Default: inputs/seastates.toml (paper Table 4).
    #[arg(long, value_name = "FILE")]
    pub seastates: Option<PathBuf>,
    /// Test number from the sea-state file (irregular sea).
    #[arg(long)]
    pub case: Option<String>,
    /// Analysed duration [s] (default: 10800 for a sea state, 20 periods for a regular wave,
    /// 30 periods for a decay test).
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Time step [s].
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub dt: f64,
    /// Seed of the random wave phases.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Rayleigh-distributed component amplitudes (a Gaussian sea) instead of the paper's
    /// deterministic amplitudes.
    #[arg(long)]
    pub rayleigh: bool,
    /// Pontoon drag (default: nonlinear for a sea state, none for a regular wave).
    #[arg(long, value_enum)]
    pub drag: Option<DragArg>,
    /// Regular wave period [s].
    #[arg(long, allow_hyphen_values = true)]
    pub regular_period: Option<f64>,
    /// Regular wave amplitude [m].
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub regular_amplitude: f64,
    /// Regular wave direction [deg] (propagation, counter-clockwise from X; the model's
    /// direction offset is added).
    #[arg(long, default_value_t = -90.0, allow_hyphen_values = true)]
    pub dir: f64,
    /// Offset added to the sea state's wave direction [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub dir_offset: f64,
    /// Numerical decay test of a mode: label (e.g. Y2) or number in period order.
    #[arg(long)]
    pub decay: Option<String>,
    /// Number of modes of the reduced model (default: all modes up to --omega-max).
    #[arg(long)]
    pub modes: Option<usize>,
    /// Highest natural frequency kept in the reduced model [rad/s].
    #[arg(long, default_value_t = 9.0)]
    pub omega_max: f64,
    /// Leave out the static correction vectors of the reduced model.
    #[arg(long)]
    pub no_static_correction: bool,
    /// Target relative error of the radiation-memory fit per kernel (single-body databases).
    #[arg(long, default_value_t = 0.003)]
    pub fit_error: f64,
    /// Largest number of states per memory kernel (single-body databases).
    #[arg(long, default_value_t = 12)]
    pub fit_order: usize,
    /// Coupled database: number of common pole pairs of the matrix fit of the radiation memory.
    #[arg(long, default_value_t = 40)]
    pub fit_poles: usize,
    /// Memory kernels whose peak is below this fraction of the geometric mean of the two
    /// diagonal peaks are neglected (single-body databases).
    #[arg(long, default_value_t = 1e-3)]
    pub fit_skip: f64,
    /// Infinite-frequency added mass: the Kramers–Kronig estimate consistent with A(ω), B(ω)
    /// (default) or the database value.
    #[arg(long, value_enum, default_value_t = AInfArg::Kk)]
    pub a_inf: AInfArg,
    /// Simulated time before the analysed window [s].
    #[arg(long, default_value_t = 300.0, allow_hyphen_values = true)]
    pub lead_in: f64,
    /// Load ramp [s].
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub ramp: f64,
    /// Sample step of the outputs [s].
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub output_dt: f64,
    /// Time series to write: comma-separated POSITION (all responses there), QUANTITY:POSITION
    /// (e.g. MZG:Pos1) or `all`.
    #[arg(long, default_value = "Pos3")]
    pub series: String,
    /// Welch segment length [s] (rounded to a power of two of samples).
    #[arg(long, default_value_t = 409.6)]
    pub welch_segment: f64,
    /// Table format: csv, parquet, or auto (CSV up to 1 000 000 rows, Parquet beyond, judged by
    /// the series table).
    #[arg(long, default_value = "csv")]
    pub format: FormatChoice,
    /// Output directory.
    #[arg(long, default_value = "outputs/time")]
    pub out: PathBuf,
}

/// The library names the option it refuses (`run.dt`, `regular.period`, ...); on the command
/// line these are flags.
const FLAGS: [(&str, &str); 17] = [
    ("`run.dt`", "--dt"),
    ("`run.output_dt`", "--output-dt"),
    ("`run.duration`", "--duration"),
    ("`run.lead_in`", "--lead-in"),
    ("`run.ramp`", "--ramp"),
    ("`reduction.omega_max`", "--omega-max"),
    ("`reduction.fit.target_error`", "--fit-error"),
    ("`reduction.fit.skip_tolerance`", "--fit-skip"),
    ("`reduction.fit.max_order`", "--fit-order"),
    ("`reduction.matrix_fit.pole_pairs`", "--fit-poles"),
    ("`reduction.n_modes`", "--modes"),
    ("`welch_segment`", "--welch-segment"),
    ("`regular.period`", "--regular-period"),
    ("`regular.amplitude`", "--regular-amplitude"),
    ("`regular.direction_deg`", "--dir"),
    ("`regular.drag`", "--drag"),
    ("`sea.drag`", "--drag"),
];

fn name_flags(e: Error) -> Error {
    match e {
        Error::Usage(m) => Error::Usage(FLAGS.iter().fold(m, |m, (field, flag)| m.replace(field, flag))),
        e => e,
    }
}

/// The check selected by `--case`, `--regular-period` or `--decay` (exactly one).
fn check_of(args: &Args) -> Result<TimeCheck> {
    match (&args.case, args.regular_period, &args.decay) {
        (Some(_), None, None) => Ok(TimeCheck::SeaState),
        (None, Some(period), None) => Ok(TimeCheck::Regular(RegularWave {
            period,
            amplitude: args.regular_amplitude,
            direction_deg: args.dir,
            drag: drag_of(args.drag.unwrap_or(DragArg::None)),
        })),
        (None, None, Some(_)) => Ok(TimeCheck::Decay),
        _ => Err(Error::Usage("give exactly one of --case, --regular-period and --decay".into())),
    }
}

/// The library's options from the flags.
fn options_of(args: &Args, check: &TimeCheck) -> TimeDomainOptions {
    let duration = args.duration.unwrap_or_else(|| check.default_duration());
    TimeDomainOptions {
        reduction: reduction_options(args),
        run: run_config(args, duration),
        sea: SeaStateRun {
            seed: args.seed,
            rayleigh: args.rayleigh,
            direction_offset_deg: args.dir_offset,
            drag: drag_of(args.drag.unwrap_or(DragArg::Nonlinear)),
        },
    }
}

pub fn run(args: &Args) -> Result<()> {
    let check = check_of(args)?;
    let opts = options_of(args, &check);
    opts.validate(&check, args.duration, args.welch_segment).map_err(name_flags)?;
    floatbridge::model::args::output_dir(&args.out)?;
    let seas = match &args.case {
        Some(_) => Some(SeaStates::load(args.seastates.clone().unwrap_or_else(default_seastates))?),
        None => None,
    };
    let sea = match (&seas, &args.case) {
        (Some(s), Some(c)) => Some(s.case(c)?),
        _ => None,
    };
    let t0 = Instant::now();
    let bridge = args.model.bridge()?;
    let series = response::select(&args.series, &response::standard_set(&bridge))
        .map_err(|e| Error::Usage(format!("--series: {e}")))?;
    if sea.is_some() {
        use floatbridge::timedomain::bridge::synthesis::{SynthesisOptions, check_record_for};
        check_record_for(&bridge, opts.run.lead_in + opts.run.duration, SynthesisOptions::default().sample_dt)?;
    }
    let hydro = PontoonHydro::load(&bridge)?;
    let model = ReducedBridge::build(&bridge, &hydro, &opts.reduction)?;
    print!("{}", out::model_summary(&model, t0.elapsed().as_secs_f64()));
    let run = Run { args, bridge: &bridge, hydro: &hydro, model: &model, series: &series, opts: &opts };
    match (sea, &check, &args.decay) {
        (Some(sea), ..) => run.irregular(sea),
        (None, TimeCheck::Regular(wave), _) => run.regular(wave),
        (None, _, Some(key)) => run.decay(key),
        _ => Err(Error::Usage("give exactly one of --case, --regular-period and --decay".into())),
    }
}

fn reduction_options(args: &Args) -> ReductionOptions {
    ReductionOptions {
        omega_max: args.omega_max,
        n_modes: args.modes,
        static_correction: !args.no_static_correction,
        fit: FitOptions {
            target_error: args.fit_error,
            max_order: args.fit_order,
            skip_tolerance: args.fit_skip,
            ..Default::default()
        },
        fit_data: FitDataOptions {
            a_inf: match args.a_inf {
                AInfArg::Kk => AInfSource::KramersKronig,
                AInfArg::Database => AInfSource::Database,
            },
            ..Default::default()
        },
        matrix_fit: MatrixFitOptions { pole_pairs: args.fit_poles, ..Default::default() },
    }
}

/// Terminal progress bar (hidden when stdout is not a terminal).
fn progress_bar(label: &str) -> indicatif::ProgressBar {
    let pb =
        if std::io::stdout().is_terminal() { indicatif::ProgressBar::new(1) } else { indicatif::ProgressBar::hidden() };
    if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% {elapsed}/{duration}") {
        pb.set_style(style.progress_chars("=> "));
    }
    pb.set_message(label.to_string());
    pb
}

fn run_config(args: &Args, duration: f64) -> RunConfig {
    RunConfig {
        dt: args.dt,
        lead_in: args.lead_in,
        duration,
        ramp: args.ramp,
        output_dt: args.output_dt,
        params: NewmarkParams::default(),
        corrector_iterations: 1,
    }
}

fn drag_of(arg: DragArg) -> Drag {
    match arg {
        DragArg::Nonlinear => Drag::Nonlinear,
        DragArg::Linearised => Drag::Linearised,
        DragArg::None => Drag::None,
    }
}

/// One `time` run: the arguments, the model and the selected output series.
struct Run<'a> {
    args: &'a Args,
    bridge: &'a Bridge,
    hydro: &'a PontoonHydro,
    model: &'a ReducedBridge,
    series: &'a [usize],
    opts: &'a TimeDomainOptions,
}

impl Run<'_> {
    /// Where the tables go; the format for `auto` is judged by the samples of the series table.
    fn tables(&self, cfg: &RunConfig) -> Result<TableOut> {
        let samples = (cfg.duration / cfg.output_dt) as usize * (self.series.len() + 2);
        let format = self.args.format.resolve(samples);
        Ok(TableOut { dir: self.args.out.clone(), format, provenance: self.args.model.provenance()? })
    }

    fn models(&self) -> Models<'_> {
        Models { bridge: self.bridge, hydro: self.hydro, reduced: self.model }
    }

    fn irregular(&self, sea: &SeaState) -> Result<()> {
        let (args, case) = (self.args, sea.id.as_str());
        let (cfg, run) = (self.opts.run, self.opts.sea);
        let full = response::standard_set(self.bridge);
        let pb = progress_bar("simulating");
        let mut progress = |done: usize, total: usize| {
            pb.set_length(total as u64);
            pb.set_position(done as u64);
        };
        let c = verify::sea_state(self.models(), &full, sea, &run, &cfg, Some(&mut progress));
        pb.finish_and_clear();
        let c = c?;
        print!("{}", out::sea_state_summary(&c, sea, &cfg, run.drag));
        let (dir, tables) = (&args.out, self.tables(&cfg)?);
        let td_spectra =
            out::write_records(&tables, case, &c.responses, &c.simulation, &c.stats, self.series, args.welch_segment)?;
        out::write_sea_comparison(&tables, case, &c)?;
        let fig = out::sea_state_figure(case, run.drag, &c, &td_spectra);
        out::write_compare_figure(&dir.join("compare.svg"), &fig)?;
        let x = tables.format.extension();
        println!("wrote {}/series.{x}, stats.{x}, spectra.{x}, compare.{x}, compare.svg", dir.display());
        Ok(())
    }

    fn regular(&self, wave: &RegularWave) -> Result<()> {
        let args = self.args;
        let period = wave.period;
        let cfg = self.opts.run;
        let full = response::standard_set(self.bridge);
        let pb = progress_bar("simulating");
        let mut progress = |done: usize, total: usize| {
            pb.set_length(total as u64);
            pb.set_position(done as u64);
        };
        let c = verify::regular_wave(self.models(), &full, wave, &cfg, Some(&mut progress));
        pb.finish_and_clear();
        let c = c?;
        print!("{}", out::regular_wave_summary(&c, wave));
        let label = format!("T{period}");
        let (dir, tables) = (&args.out, self.tables(&cfg)?);
        let td_spectra = out::write_records(
            &tables,
            &label,
            &c.responses,
            &c.simulation,
            &c.stats,
            self.series,
            args.welch_segment,
        )?;
        out::write_regular_comparison(&tables, &label, period, &c)?;
        let fig = out::regular_wave_figure(period, &c, &td_spectra);
        out::write_compare_figure(&dir.join("compare.svg"), &fig)?;
        let x = tables.format.extension();
        println!("wrote {}/regular.{x}, series.{x}, stats.{x}, spectra.{x}, compare.{x}, compare.svg", dir.display());
        Ok(())
    }

    fn decay(&self, key: &str) -> Result<()> {
        let args = self.args;
        let c = verify::decay(self.models(), key, args.duration, args.dt).map_err(|e| match e {
            Error::Input { message, .. } => Error::Usage(format!("--decay: {message}")),
            e => e,
        })?;
        print!("{}", out::decay_summary(&c));
        let tables = self.tables(&self.opts.run)?;
        out::write_decay(&tables, &c)?;
        let x = tables.format.extension();
        println!("wrote {}/decay.{x} and decay_summary.{x}", args.out.display());
        Ok(())
    }
}
