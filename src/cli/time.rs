//! `floatbridge time`: time-domain verification of a frequency-domain case (Cummins equation,
//! Newmark-β, fitted radiation memory, nonlinear Morison drag), a regular wave, or a numerical
//! decay test.

use super::ModelArgs;
use super::stats::{default_seastates, stats_table};
use floatbridge::frequency::modal;
use floatbridge::frequency::response::{self, Quantity, Response};
use floatbridge::frequency::solve::{self};
use floatbridge::hydro::PontoonHydro;
use floatbridge::report::output::{CsvTable, fmt_f64};
use floatbridge::report::plot::{Figure, Panel, Series};
use floatbridge::statistics::relative_std_sampling_error;
use floatbridge::statistics::sea_response::{self, DragOptions};
use floatbridge::structure::Bridge;
use floatbridge::timedomain::bridge::fitdata::{AInfSource, FitDataOptions};
use floatbridge::timedomain::bridge::reduced::{
    self as td, BridgeLoads, DragModel, ReducedBridge, ReductionOptions, RunConfig, Simulation,
};
use floatbridge::timedomain::bridge::synthesis::{Amplitudes, SynthesisOptions, WaveRecord};
use floatbridge::timedomain::core::signal::{SeriesStats, harmonic_fit, series_stats, welch};
use floatbridge::timedomain::{FitOptions, MatrixFitOptions, NewmarkParams};
use floatbridge::waves::{SeaState, SeaStates};
use floatbridge::{C64, Error, Result};
use std::f64::consts::PI;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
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
/// (DIR/regular.csv for a regular wave; DIR/decay.csv and DIR/decay_summary.csv for a decay).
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
    /// Output directory.
    #[arg(long, default_value = "outputs/time")]
    pub out: PathBuf,
}

pub fn run(args: &Args) -> Result<()> {
    let modes_given = [args.case.is_some(), args.regular_period.is_some(), args.decay.is_some()];
    if modes_given.iter().filter(|x| **x).count() != 1 {
        return Err(Error::Usage("give exactly one of --case, --regular-period and --decay".into()));
    }
    let positive = |v: f64, name: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(Error::Usage(format!("{name} must be a finite number > 0, got {v}")))
        }
    };
    positive(args.dt, "--dt")?;
    positive(args.output_dt, "--output-dt")?;
    positive(args.omega_max, "--omega-max")?;
    positive(args.fit_error, "--fit-error")?;
    positive(args.fit_skip, "--fit-skip")?;
    positive(args.welch_segment, "--welch-segment")?;
    if let Some(d) = args.duration {
        positive(d, "--duration")?;
    }
    if !(args.lead_in.is_finite() && args.lead_in >= 0.0 && args.ramp.is_finite() && args.ramp >= 0.0) {
        return Err(Error::Usage("--lead-in and --ramp must be finite numbers >= 0".into()));
    }
    if args.fit_poles == 0 {
        return Err(Error::Usage("--fit-poles must be >= 1".into()));
    }
    if args.modes == Some(0) {
        return Err(Error::Usage("--modes must be >= 1".into()));
    }
    if let Some(period) = args.regular_period {
        positive(period, "--regular-period")?;
        positive(args.regular_amplitude, "--regular-amplitude")?;
        if !args.dir.is_finite() || args.drag == Some(DragArg::Linearised) {
            return Err(Error::Usage(
                "regular waves need a finite --dir and take --drag none or nonlinear (linearised needs a sea state)"
                    .into(),
            ));
        }
    }
    check_time_sizes(args)?;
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
    select_series(&args.series, &response::standard_set(&bridge))?;
    let hydro = PontoonHydro::load(&bridge)?;
    let opts = ReductionOptions {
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
    };
    let model = ReducedBridge::build(&bridge, &hydro, &opts)?;
    report_model(&model, t0.elapsed().as_secs_f64());
    match (sea, args.regular_period, &args.decay) {
        (Some(sea), ..) => run_irregular(args, &bridge, &hydro, &model, sea),
        (None, Some(period), _) => run_regular(args, &bridge, &hydro, &model, period),
        (None, None, Some(key)) => run_decay(args, &bridge, &hydro, &model, key),
        _ => Err(Error::Usage("give exactly one of --case, --regular-period and --decay".into())),
    }
}

/// Refuses runs whose step or sample count exceeds [`floatbridge::model::limits`] (a
/// `--duration 1e12` would otherwise allocate or run for ever), with the default durations
/// (3 h for a sea state, 20 periods for a regular wave; a decay test's depends on the mode).
fn check_time_sizes(args: &Args) -> Result<()> {
    use floatbridge::model::limits;
    let default = match (&args.case, args.regular_period) {
        (Some(_), _) => 10800.0,
        (None, Some(t)) => 20.0 * t,
        _ => 0.0,
    };
    let duration = args.duration.unwrap_or(default);
    let steps = (args.lead_in + duration) / args.dt;
    let samples = duration / args.output_dt;
    if steps.is_nan() || steps > limits::MAX_TIME_STEPS as f64 {
        return Err(Error::Usage(format!(
            "--duration/--lead-in/--dt: {steps:.3e} time steps, more than the limit of {} (floatbridge::model::limits)",
            limits::MAX_TIME_STEPS
        )));
    }
    if samples.is_nan() || samples > limits::MAX_OUTPUT_SAMPLES as f64 {
        return Err(Error::Usage(format!(
            "--duration/--output-dt: {samples:.3e} output samples, more than the limit of {} (floatbridge::model::limits)",
            limits::MAX_OUTPUT_SAMPLES
        )));
    }
    if let Some(m) = args.modes {
        limits::usage_count(m, limits::MAX_MODES, "--modes")?;
    }
    limits::usage_count(args.fit_poles, 500, "--fit-poles")?;
    limits::usage_count(args.fit_order, 200, "--fit-order")
}

fn report_model(model: &ReducedBridge, seconds: f64) {
    let s = model.radiation_summary();
    println!(
        "reduced model: {} modes (up to {:.2} rad/s) + {} static correction vectors; {:.2} s",
        model.n_eigenmodes,
        model.omegas[model.n_eigenmodes - 1],
        model.n_modes() - model.n_eigenmodes,
        seconds
    );
    match &s.matrix {
        Some(m) => report_matrix_fit(&s, m),
        None => report_kernel_fit(&s),
    }
    println!(
        "Kramers–Kronig: largest relative error of a diagonal term {:.2e}; A∞ used differs from the database's by up to {:.2} % (diagonal)",
        s.kk_max_rel_error,
        100.0 * s.a_inf_database_difference
    );
}

fn report_kernel_fit(s: &td::RadiationSummary) {
    println!(
        "radiation memory: {} kernels, {} states; fit error {:.2e} in the database band (to {:.2} rad/s), {:.2e} with the causal continuation (to {:.2} rad/s); passivity {:+.2e} at {:.2} rad/s",
        s.kernels,
        s.states,
        s.max_fit_error_band,
        s.omega_data_max,
        s.max_fit_error,
        s.omega_fit_max,
        s.passivity.0,
        s.passivity.1
    );
    if s.max_fit_error_band > 0.05 {
        println!(
            "warning: a memory kernel misses the database by {:.0} %: the time domain does not represent the radiation accurately",
            100.0 * s.max_fit_error_band
        );
    }
}

fn report_matrix_fit(s: &td::RadiationSummary, m: &td::MatrixSummary) {
    println!(
        "radiation memory (coupled, common poles): {} poles, {} states; matrix-norm fit error {:.2e} in the database band (to {:.2} rad/s), {:.2e} with the continuation (to {:.2} rad/s); worst pontoon-pair block {:.2e} (pontoons {}, {}); passivity {:+.2e} at {:.2} rad/s",
        m.poles,
        s.states,
        m.band.matrix,
        s.omega_data_max,
        m.all.matrix,
        s.omega_fit_max,
        m.band.block,
        m.band.block_pair.0 + 1,
        m.band.block_pair.1 + 1,
        s.passivity.0,
        s.passivity.1
    );
    if m.band.matrix > m.target {
        println!(
            "warning: the radiation-memory fit misses the coupled kernels by {:.1} % (matrix norm), above its target of {:.1} %: raise --fit-poles",
            100.0 * m.band.matrix,
            100.0 * m.target
        );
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

/// Runs the simulation with a progress bar; returns it with the wall time.
fn simulate(
    model: &ReducedBridge,
    loads: &mut BridgeLoads,
    resp: &[Response],
    cfg: &RunConfig,
) -> Result<(Simulation, f64)> {
    let rmat = model.response_matrix(resp);
    let pb = progress_bar("simulating");
    let mut progress = |done: usize, total: usize| {
        pb.set_length(total as u64);
        pb.set_position(done as u64);
    };
    let t = Instant::now();
    let sim = td::simulate(model, loads, &rmat, cfg, Some(&mut progress));
    pb.finish_and_clear();
    Ok((sim?, t.elapsed().as_secs_f64()))
}

fn run_irregular(
    args: &Args,
    bridge: &Bridge,
    hydro: &PontoonHydro,
    model: &ReducedBridge,
    sea: &SeaState,
) -> Result<()> {
    let case = sea.id.as_str();
    let drag_arg = args.drag.unwrap_or(DragArg::Nonlinear);
    let cfg = run_config(args, args.duration.unwrap_or(10800.0));
    cfg.validate()?;
    // Frequency domain: displacement-only responses (what the time domain samples) and the full ones.
    let full = response::standard_set(bridge);
    let k_only = td::stiffness_only(&full);
    let n_r = full.len();
    let both: Vec<Response> = k_only.iter().chain(&full).cloned().collect();
    let t = Instant::now();
    let drag_opts = DragOptions { enabled: drag_arg != DragArg::None, ..Default::default() };
    let fd = sea_response::analyse(
        bridge,
        hydro,
        &both,
        sea,
        &sea_response::omega_grid(bridge),
        args.dir_offset,
        &drag_opts,
    )?;
    let fd_seconds = t.elapsed().as_secs_f64();
    println!(
        "frequency domain (case {case}, drag {}): {:.2} s",
        if drag_opts.enabled { "linearised" } else { "none" },
        fd_seconds
    );

    let t = Instant::now();
    let synth = SynthesisOptions {
        length: cfg.lead_in + cfg.duration,
        seed: args.seed,
        offset_deg: args.dir_offset,
        amplitudes: if args.rayleigh { Amplitudes::Rayleigh } else { Amplitudes::Deterministic },
        ..Default::default()
    };
    let waves = WaveRecord::irregular(model, bridge, hydro, sea, &synth)?;
    println!(
        "wave synthesis: {} components, repeat period {:.0} s, {:.2} s",
        waves.n_components(),
        waves.repeat_period(),
        t.elapsed().as_secs_f64()
    );
    let drag = match drag_arg {
        DragArg::Nonlinear => DragModel::Nonlinear,
        DragArg::Linearised => DragModel::Linearised(fd.drag.pontoons.clone()),
        DragArg::None => DragModel::Off,
    };
    let mut loads = BridgeLoads::new(model, &waves, drag, model.mean_current(Some(sea)))?;
    let (sim, wall) = simulate(model, &mut loads, &k_only, &cfg)?;
    let steps = ((cfg.lead_in + cfg.duration) / cfg.dt).round();
    println!(
        "time domain: {:.0} s simulated at dt = {} s ({steps:.0} steps) in {wall:.2} s ({:.0} steps/s); ratio to the frequency domain {:.1}",
        cfg.lead_in + cfg.duration,
        cfg.dt,
        steps / wall,
        wall / fd_seconds
    );
    let td_stats = all_stats(&sim)?;
    let eta = series_stats(&sim.elevation, sim.sample_dt)?;
    println!("wave elevation at the origin: std {:.4} m (target Hs/4 = {:.4} m)", eta.std, sea.spectrum.hs() / 4.0);

    let mut cmp = compare_table();
    let mut ratios: Vec<(Quantity, f64)> = Vec::new();
    let mut eps_all = Vec::with_capacity(n_r);
    for (r, resp) in k_only.iter().enumerate() {
        let fd_std = fd.stats[r].std;
        let eps = relative_std_sampling_error(&fd.omegas, &fd.spectra[r], cfg.duration).unwrap_or(f64::NAN);
        eps_all.push(eps);
        let ratio = td_stats[r].std / fd_std;
        if fd_std > 0.0 && fd_std > 1e-9 * fd.stats.iter().map(|s| s.std).fold(0.0, f64::max) {
            ratios.push((resp.quantity, ratio));
        }
        cmp.push_row([
            case.to_string(),
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(fd_std),
            fmt_f64(fd.stats[n_r + r].std),
            fmt_f64(td_stats[r].std),
            fmt_f64(ratio),
            fmt_f64(eps),
            fmt_f64((ratio - 1.0) / eps),
            fmt_f64(fd.mean[r]),
            fmt_f64(td_stats[r].mean),
            fmt_f64(fd.stats[r].tz_s),
            fmt_f64(td_stats[r].tz_s),
        ]);
    }
    println!("time/frequency-domain std ratio:");
    print_ratio_summary(&ratios, drag_arg);
    let spectra = write_common(args, case, &k_only, &sim, &td_stats)?;
    cmp.write(&args.out.join("compare.csv"))?;
    let fd_spectra: Vec<(Vec<f64>, Vec<f64>)> =
        fd.spectra[..n_r].iter().map(|s| (fd.omegas.clone(), s.clone())).collect();
    compare_figure(
        &format!("case {case}: time domain ({drag_arg:?} drag) vs frequency domain"),
        &k_only,
        &fd.stats.iter().map(|s| s.std).collect::<Vec<_>>(),
        &eps_all,
        &td_stats,
        &fd_spectra,
        &spectra,
        &args.out,
    )?;
    println!("wrote {}/series.csv, stats.csv, spectra.csv, compare.csv, compare.svg", args.out.display());
    Ok(())
}

fn compare_table() -> CsvTable {
    CsvTable::new([
        "case",
        "response",
        "position",
        "unit",
        "fd_std",
        "fd_std_full",
        "td_std",
        "ratio",
        "sampling_error",
        "z",
        "fd_mean",
        "td_mean",
        "fd_tz_s",
        "td_tz_s",
    ])
}

/// Mean TD/FD std ratio per response quantity.
fn print_ratio_summary(ratios: &[(Quantity, f64)], drag: DragArg) {
    println!("  per response type ({drag:?} drag; mean, min, max):");
    for q in Quantity::ALL {
        let r: Vec<f64> = ratios.iter().filter(|(x, _)| *x == q).map(|(_, v)| *v).collect();
        if r.is_empty() {
            continue;
        }
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        let (lo, hi) = r.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
        println!("  {:>4}: {mean:.4} ({lo:.4} … {hi:.4}), {} positions", q.name(), r.len());
    }
}

fn all_stats(sim: &Simulation) -> Result<Vec<SeriesStats>> {
    (0..sim.values.ncols()).map(|r| series_stats(sim.values.column(r).as_slice(), sim.sample_dt)).collect()
}

/// Writes series.csv, stats.csv and spectra.csv; returns the Welch spectra per response.
fn write_common(
    args: &Args,
    case: &str,
    resp: &[Response],
    sim: &Simulation,
    stats: &[SeriesStats],
) -> Result<Vec<(Vec<f64>, Vec<f64>)>> {
    let mut st = stats_table();
    for (r, s) in resp.iter().zip(stats) {
        st.push_row([
            case.to_string(),
            r.quantity.name().into(),
            r.position.clone(),
            r.unit().into(),
            fmt_f64(s.std),
            fmt_f64(s.tz_s),
            fmt_f64(s.max_abs_dev),
            fmt_f64(s.mean),
        ]);
    }
    st.write(&args.out.join("stats.csv"))?;
    let n = sim.time.len();
    let want = ((args.welch_segment / sim.sample_dt).round() as usize).max(8);
    let mut segment = want.next_power_of_two();
    if segment > want * 3 / 2 {
        segment /= 2;
    }
    while segment > n {
        segment /= 2;
    }
    let omega_max = 3.0f64.min(PI / sim.sample_dt);
    let mut sp = CsvTable::new(["case", "response", "position", "omega_rad_s", "density"]);
    let mut spectra = Vec::with_capacity(resp.len());
    for (r, rr) in resp.iter().enumerate() {
        let w = welch(sim.values.column(r).as_slice(), sim.sample_dt, segment, omega_max)?;
        for (o, d) in w.omega.iter().zip(&w.density) {
            sp.push_row([case.to_string(), rr.quantity.name().into(), rr.position.clone(), fmt_f64(*o), fmt_f64(*d)]);
        }
        spectra.push((w.omega, w.density));
    }
    sp.write(&args.out.join("spectra.csv"))?;
    write_series(&args.out.join("series.csv"), &args.series, resp, sim)?;
    Ok(spectra)
}

/// Indices of the responses selected by `spec` (see `--series`).
fn select_series(spec: &str, resp: &[Response]) -> Result<Vec<usize>> {
    let mut out = Vec::new();
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let hits: Vec<usize> = if item.eq_ignore_ascii_case("all") {
            (0..resp.len()).collect()
        } else if let Some((q, pos)) = item.split_once(':') {
            let q =
                Quantity::parse(q).ok_or_else(|| Error::Usage(format!("--series `{item}`: unknown quantity `{q}`")))?;
            resp.iter()
                .enumerate()
                .filter(|(_, r)| r.quantity == q && r.position.eq_ignore_ascii_case(pos))
                .map(|(i, _)| i)
                .collect()
        } else {
            resp.iter().enumerate().filter(|(_, r)| r.position.eq_ignore_ascii_case(item)).map(|(i, _)| i).collect()
        };
        if hits.is_empty() {
            let positions: std::collections::BTreeSet<&str> = resp.iter().map(|r| r.position.as_str()).collect();
            return Err(Error::Usage(format!(
                "--series `{item}`: no such response; positions: {}",
                positions.into_iter().collect::<Vec<_>>().join(", ")
            )));
        }
        out.extend(hits.into_iter().filter(|h| !out.contains(h)).collect::<Vec<_>>());
    }
    Ok(out)
}

fn write_series(path: &Path, spec: &str, resp: &[Response], sim: &Simulation) -> Result<()> {
    let sel = select_series(spec, resp)?;
    let header = ["time_s".to_string(), "eta_m".to_string()]
        .into_iter()
        .chain(sel.iter().map(|&i| format!("{}_{}_{}", resp[i].quantity.name(), resp[i].position, resp[i].unit())));
    let mut t = CsvTable::new(header);
    for (s, time) in sim.time.iter().enumerate() {
        t.push_row(
            [fmt_f64(*time), fmt_f64(sim.elevation[s])]
                .into_iter()
                .chain(sel.iter().map(|&i| fmt_f64(sim.values[(s, i)]))),
        );
    }
    t.write(path)
}

/// compare.svg: TD/FD std ratio per response with the ±2σ sampling band (`eps` relative), and
/// the spectra of YG, ZG, MZG at Pos3. Responses whose FD std is negligible (zero by symmetry)
/// are left out of the ratio panel.
#[allow(clippy::too_many_arguments)]
fn compare_figure(
    title: &str,
    resp: &[Response],
    fd_std: &[f64],
    eps: &[f64],
    td: &[SeriesStats],
    fd_spectra: &[(Vec<f64>, Vec<f64>)],
    td_spectra: &[(Vec<f64>, Vec<f64>)],
    out: &Path,
) -> Result<()> {
    let mut fig = Figure::new(title, 2, 2);
    let big = fd_std.iter().copied().fold(0.0, f64::max);
    let shown: Vec<usize> = (0..resp.len()).filter(|&r| fd_std[r] > 1e-9 * big).collect();
    let pts: Vec<(f64, f64)> = shown.iter().map(|&r| (r as f64, td[r].std / fd_std[r])).collect();
    let n = resp.len() as f64;
    let mut panel = Panel::xy("std ratio time / frequency domain", "response index (stats.csv order)", "ratio [-]");
    if shown.iter().any(|&r| eps[r] > 0.0) {
        let upper = shown.iter().map(|&r| (r as f64, 1.0 + 2.0 * eps[r])).collect();
        let lower = shown.iter().map(|&r| (r as f64, 1.0 - 2.0 * eps[r])).collect();
        panel = panel.with_series(Series::band("±2σ sampling", upper, lower));
    }
    fig.panels[0] =
        panel.with_series(Series::line("1", vec![(0.0, 1.0), (n, 1.0)])).with_series(Series::markers("TD/FD", pts));
    let picks: Vec<usize> = [(Quantity::YG, "Pos3"), (Quantity::ZG, "Pos3"), (Quantity::MZG, "Pos3")]
        .iter()
        .filter_map(|(q, p)| response::find(resp, *q, p).map(|x| x.0))
        .collect();
    for (k, &r) in picks.iter().enumerate() {
        let fd: Vec<(f64, f64)> = fd_spectra[r].0.iter().copied().zip(fd_spectra[r].1.iter().copied()).collect();
        let tdp: Vec<(f64, f64)> = td_spectra[r].0.iter().copied().zip(td_spectra[r].1.iter().copied()).collect();
        fig.panels[k + 1] = Panel::xy(
            format!("{} {} spectrum", resp[r].quantity.name(), resp[r].position),
            "ω [rad/s]",
            format!("S [{}²·s/rad]", resp[r].unit()),
        )
        .with_series(Series::line("frequency domain", fd))
        .with_series(Series::line("time domain (Welch)", tdp));
    }
    fig.write_svg(&out.join("compare.svg"))
}

fn run_regular(args: &Args, bridge: &Bridge, hydro: &PontoonHydro, model: &ReducedBridge, period: f64) -> Result<()> {
    let drag_arg = args.drag.unwrap_or(DragArg::None);
    let omega = 2.0 * PI / period;
    let cfg = run_config(args, args.duration.unwrap_or(20.0 * period));
    cfg.validate()?;
    let full = response::standard_set(bridge);
    let k_only = td::stiffness_only(&full);
    let n_r = full.len();
    let both: Vec<Response> = k_only.iter().chain(&full).cloned().collect();
    let rao = solve::raos(bridge, &both, &[period], &[args.dir])?;
    let theta = (args.dir + bridge.model().analysis.direction_offset).to_radians();
    let waves = WaveRecord::regular(model, bridge, hydro, omega, args.regular_amplitude, theta)?;
    let drag = if drag_arg == DragArg::Nonlinear { DragModel::Nonlinear } else { DragModel::Off };
    let mut loads = BridgeLoads::new(model, &waves, drag, vec![[0.0; 3]; model.drag.len()])?;
    let (sim, wall) = simulate(model, &mut loads, &k_only, &cfg)?;
    println!(
        "regular wave T = {period} s, a = {} m, θ = {} deg, drag {drag_arg:?}: simulated in {wall:.2} s",
        args.regular_amplitude, args.dir
    );
    let label = format!("T{period}");
    let td_stats = all_stats(&sim)?;
    let mut reg = CsvTable::new([
        "response",
        "position",
        "unit",
        "fd_amplitude",
        "td_amplitude",
        "ratio",
        "fd_phase_deg",
        "td_phase_deg",
    ]);
    let mut cmp = compare_table();
    let mut ratios = Vec::new();
    let scale = args.regular_amplitude;
    let peak = (0..n_r).map(|r| rao.values[0][(r, 0)].norm()).fold(0.0, f64::max);
    for (r, resp) in k_only.iter().enumerate() {
        let fd: C64 = rao.values[0][(r, 0)] * scale;
        let (x, _) = harmonic_fit(&sim.time, sim.values.column(r).as_slice(), omega)?;
        let ratio = x.norm() / fd.norm();
        if fd.norm() > 1e-9 * peak * scale {
            ratios.push((resp.quantity, ratio));
        }
        reg.push_row([
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(fd.norm()),
            fmt_f64(x.norm()),
            fmt_f64(ratio),
            fmt_f64(fd.arg().to_degrees()),
            fmt_f64(x.arg().to_degrees()),
        ]);
        let fd_full = rao.values[0][(n_r + r, 0)].norm() * scale / 2f64.sqrt();
        cmp.push_row([
            label.clone(),
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(fd.norm() / 2f64.sqrt()),
            fmt_f64(fd_full),
            fmt_f64(td_stats[r].std),
            fmt_f64(td_stats[r].std * 2f64.sqrt() / fd.norm()),
            "0".into(),
            "NaN".into(),
            "0".into(),
            fmt_f64(td_stats[r].mean),
            fmt_f64(period),
            fmt_f64(td_stats[r].tz_s),
        ]);
    }
    println!("steady-state amplitude / RAO:");
    print_ratio_summary(&ratios, drag_arg);
    let spectra = write_common(args, &label, &k_only, &sim, &td_stats)?;
    reg.write(&args.out.join("regular.csv"))?;
    cmp.write(&args.out.join("compare.csv"))?;
    let fd_std: Vec<f64> = (0..n_r).map(|r| rao.values[0][(r, 0)].norm() * scale / 2f64.sqrt()).collect();
    let fd_lines: Vec<(Vec<f64>, Vec<f64>)> = fd_std.iter().map(|_| (Vec::new(), Vec::new())).collect();
    compare_figure(
        &format!("regular wave T = {period} s"),
        &k_only,
        &fd_std,
        &vec![0.0; n_r],
        &td_stats,
        &fd_lines,
        &spectra,
        &args.out,
    )?;
    println!("wrote {}/regular.csv, series.csv, stats.csv, spectra.csv, compare.csv, compare.svg", args.out.display());
    Ok(())
}

fn run_decay(args: &Args, bridge: &Bridge, hydro: &PontoonHydro, model: &ReducedBridge, key: &str) -> Result<()> {
    // The modes whose frequency (with A∞) lies well inside the hydrodynamic database.
    let top = 0.9 * hydro.omega_range().1;
    let n_modes = model.omegas[..model.n_eigenmodes].iter().filter(|w| **w < top).count().clamp(1, 30);
    let t = Instant::now();
    let modes = modal::analyse_bridge(bridge, n_modes, true)?;
    let mode = td::find_mode(&modes, key)?;
    println!("modal analysis ({} modes): {:.2} s", modes.len(), t.elapsed().as_secs_f64());
    let duration = args.duration.unwrap_or(30.0 * mode.damped_period);
    let t = Instant::now();
    let (est, out) = td::decay(model, &mode.shape, 1.0, duration, args.dt, NewmarkParams::default())?;
    println!("decay test of {} ({:.0} s simulated in {:.2} s):", mode.label, duration, t.elapsed().as_secs_f64());
    println!(
        "  period: time domain {:.3} s, modal damped {:.3} s (ratio {:.4}), modal undamped {:.3} s",
        est.period,
        mode.damped_period,
        est.period / mode.damped_period,
        mode.period
    );
    println!(
        "  damping ratio: time domain {:.4}, modal {:.4} ({} cycles)",
        est.damping_ratio, mode.damping_ratio, est.cycles
    );
    let mut rec = CsvTable::new(["time_s", "amplitude"]);
    for (s, t) in out.time.iter().enumerate() {
        rec.push_row([fmt_f64(*t), fmt_f64(out.responses[(s, 0)])]);
    }
    rec.write(&args.out.join("decay.csv"))?;
    let mut sum = CsvTable::new([
        "label",
        "modal_period_s",
        "modal_damped_period_s",
        "td_period_s",
        "modal_damping_ratio",
        "td_damping_ratio",
        "cycles",
    ]);
    sum.push_row([
        mode.label.clone(),
        fmt_f64(mode.period),
        fmt_f64(mode.damped_period),
        fmt_f64(est.period),
        fmt_f64(mode.damping_ratio),
        fmt_f64(est.damping_ratio),
        est.cycles.to_string(),
    ]);
    sum.write(&args.out.join("decay_summary.csv"))?;
    println!("wrote {}/decay.csv and decay_summary.csv", args.out.display());
    Ok(())
}
