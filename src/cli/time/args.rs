//! The options of `floatbridge time` (clap declarations).

use crate::cli::ModelArgs;
use floatbridge::report::table::FormatChoice;
use std::path::PathBuf;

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
