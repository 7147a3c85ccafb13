//! `floatbridge stats` and `floatbridge sweep`: irregular-sea response statistics.

use super::ModelArgs;
use floatbridge::Result;
use floatbridge::frequency::response::{self, Quantity};
use floatbridge::hydro::PontoonHydro;
use floatbridge::model::{args as check_args, limits};
use floatbridge::report::output::{CsvTable, fmt_f64};
use floatbridge::report::schemas;
use floatbridge::report::table::{Column, FormatChoice, TableMeta, TableOut, TableWriter, Value};
use floatbridge::statistics::sea_response::{self, DragOptions, SeaResponse};
use floatbridge::structure::Bridge;
use floatbridge::waves::SeaStates;
use std::path::PathBuf;
use std::time::Instant;

/// Default sea-state file: the paper's Table 4.
pub fn default_seastates() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/seastates.toml"))
}

/// Options shared by `stats` and `sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct SeaArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Sea-state file (TOML). Default: inputs/seastates.toml (paper Table 4).
    #[arg(long, value_name = "FILE")]
    pub seastates: Option<PathBuf>,
    /// Leave out the viscous drag of the pontoons.
    #[arg(long)]
    pub no_drag: bool,
}

impl SeaArgs {
    pub fn load(&self) -> Result<(Bridge, PontoonHydro, SeaStates)> {
        let bridge = self.model.bridge()?;
        let hydro = PontoonHydro::load(&bridge)?;
        let seas = SeaStates::load(self.seastates.clone().unwrap_or_else(default_seastates))?;
        Ok((bridge, hydro, seas))
    }

    pub fn drag(&self) -> DragOptions {
        DragOptions { enabled: !self.no_drag, ..Default::default() }
    }
}

/// Standard deviations, zero-crossing periods and expected maxima of the paper's responses;
/// writes DIR/stats.csv, DIR/spectra.csv (or .parquet) and DIR/spectra.svg.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub sea: SeaArgs,
    /// Test number from the sea-state file (repeatable).
    #[arg(long = "case", required = true)]
    pub cases: Vec<String>,
    /// Offset added to the sea state's wave direction [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub dir_offset: f64,
    /// Table format: csv, parquet, or auto (CSV up to 1 000 000 rows, Parquet beyond).
    #[arg(long, default_value = "csv")]
    pub format: FormatChoice,
    /// Output directory.
    #[arg(long, default_value = "outputs/stats")]
    pub out: PathBuf,
}

/// Runs one case.
pub fn analyse_case(
    bridge: &Bridge,
    hydro: &PontoonHydro,
    seas: &SeaStates,
    case: &str,
    offset: f64,
    drag: &DragOptions,
) -> Result<SeaResponse> {
    let sea = seas.case(case)?;
    let responses = response::standard_set(bridge);
    sea_response::analyse(bridge, hydro, &responses, sea, &sea_response::omega_grid(bridge), offset, drag)
}

/// The responses of the paper's Fig. 7 (horizontal response types and torsion where they are
/// most influenced by the wave direction).
pub const FIG7_RESPONSES: [(Quantity, &str); 6] = [
    (Quantity::YG, "Pos1"),
    (Quantity::YG, "Pos3"),
    (Quantity::MZG, "Pos1"),
    (Quantity::QYG, "End1"),
    (Quantity::RXG, "Pos3"),
    (Quantity::ZG, "Pos3"),
];

pub fn stats_rows(t: &mut CsvTable, r: &SeaResponse) {
    for ((resp, st), mean) in r.responses.iter().zip(&r.stats).zip(&r.mean) {
        t.push_row([
            r.case.clone(),
            resp.quantity.name().to_string(),
            resp.position.clone(),
            resp.unit().to_string(),
            fmt_f64(st.std),
            fmt_f64(st.tz_s),
            fmt_f64(st.expected_max),
            fmt_f64(*mean),
        ]);
    }
}

pub fn stats_table() -> CsvTable {
    CsvTable::new(["case", "response", "position", "unit", "std", "tz_s", "expected_max", "mean"])
}

pub fn run(args: &Args) -> Result<()> {
    check_args::finite(args.dir_offset, "--dir-offset")?;
    check_args::output_dir(&args.out)?;
    let (bridge, hydro, seas) = args.sea.load()?;
    let mut stats = stats_table();
    let mut spectra = CsvTable::new(["case", "response", "position", "omega_rad_s", "density"]);
    let mut runs = Vec::new();
    for case in &args.cases {
        let t0 = Instant::now();
        let r = analyse_case(&bridge, &hydro, &seas, case, args.dir_offset, &args.sea.drag())?;
        println!(
            "case {case}: {} directions, drag linearisation {} iterations (converged: {}, last change {:.1e}), {:.2} s",
            r.directions.len(),
            r.drag.iterations,
            r.drag.converged,
            r.drag.last_change,
            t0.elapsed().as_secs_f64()
        );
        stats_rows(&mut stats, &r);
        for (resp, s) in r.responses.iter().zip(&r.spectra) {
            for (w, d) in r.omegas.iter().zip(s) {
                spectra.push_row([
                    case.clone(),
                    resp.quantity.name().to_string(),
                    resp.position.clone(),
                    fmt_f64(*w),
                    fmt_f64(*d),
                ]);
            }
        }
        for (resp, st) in r.responses.iter().zip(&r.stats) {
            println!(
                "  {:>4} {:>5} std {:>11.4e} {:<3} Tz {:6.2} s",
                resp.quantity.name(),
                resp.position,
                st.std,
                resp.unit(),
                st.tz_s
            );
        }
        runs.push(r);
    }
    let format = args.format.resolve(spectra.rows().len());
    let out = TableOut { dir: args.out.clone(), format, provenance: args.sea.model.provenance()? };
    let stats_path = out.write("stats", &stats, schemas::response_stats(), &schemas::STATS_CONVENTIONS)?;
    let spectra_path = out.write("spectra", &spectra, schemas::spectra(), &schemas::STATS_CONVENTIONS)?;
    let labelled: Vec<(String, &SeaResponse)> = runs.iter().map(|r| (format!("test {}", r.case), r)).collect();
    floatbridge::report::figures::spectra_figure("Response spectra", &labelled, &FIG7_RESPONSES)
        .write_svg(&args.out.join("spectra.svg"))?;
    println!("wrote {} and {}", stats_path.display(), spectra_path.display());
    Ok(())
}

/// Standard deviation of every response against the main wave direction, reusing the transfer
/// functions; writes DIR/sweep.csv (or .parquet) and DIR/sweep.svg (lines thinned to at most
/// 1000 points, so the figure stays small for any number of directions).
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub sea: SeaArgs,
    /// Test number from the sea-state file.
    #[arg(long = "case")]
    pub case: String,
    /// Main wave directions START:STOP:STEP [deg].
    #[arg(long, default_value = "-95:-85:0.1", allow_hyphen_values = true)]
    pub dirs: String,
    /// Table format: csv, parquet, or auto (CSV up to 1 000 000 rows, Parquet beyond).
    #[arg(long, default_value = "auto")]
    pub format: FormatChoice,
    /// Output directory.
    #[arg(long, default_value = "outputs/sweep")]
    pub out: PathBuf,
}

pub fn run_sweep(args: &SweepArgs) -> Result<()> {
    let dirs = floatbridge::model::args::parse_range(&args.dirs, "--dirs", limits::MAX_DIRECTIONS)?;
    check_args::output_dir(&args.out)?;
    let (bridge, hydro, seas) = args.sea.load()?;
    let sea = seas.case(&args.case)?;
    let t0 = Instant::now();
    let base = analyse_case(&bridge, &hydro, &seas, &args.case, 0.0, &args.sea.drag())?;
    let t1 = Instant::now();
    let offsets: Vec<f64> = dirs.iter().map(|d| d - sea.direction_deg).collect();
    let stds = sea_response::sweep(&bridge, &hydro, sea, &base, &offsets)?;
    let t2 = Instant::now();
    let (path, format) = args.format.path_in(&args.out, "sweep", dirs.len() * base.responses.len());
    let columns = vec![
        Column::text("case"),
        Column::float("direction_deg", "deg"),
        Column::text("response"),
        Column::text("position"),
        Column::text("unit"),
        Column::float("std", "(unit)"),
    ];
    let conventions = vec![
        ("direction".to_string(), "main wave direction, travelling towards, deg counter-clockwise from X".to_string()),
        ("std".to_string(), "standard deviation of the response in the irregular sea, in the row's unit".to_string()),
    ];
    let meta = TableMeta { table: "sweep".into(), conventions, provenance: args.sea.model.provenance()? };
    let mut t = TableWriter::create(&path, format, columns, &meta)?;
    for (d, row) in dirs.iter().zip(&stds) {
        for (resp, s) in base.responses.iter().zip(row) {
            t.write_row(&[
                Value::Text(&args.case),
                Value::Float(*d),
                Value::Text(resp.quantity.name()),
                Value::Text(&resp.position),
                Value::Text(resp.unit()),
                Value::Float(*s),
            ])?;
        }
    }
    t.finish()?;
    floatbridge::report::figures::sweep_figure(
        &format!("Test {}: std against wave direction", args.case),
        &base.responses,
        &dirs,
        &stds,
    )
    .write_svg(&args.out.join("sweep.svg"))?;
    println!(
        "case {}: base analysis {:.3} s, sweep of {} directions {:.3} s; wrote {}",
        args.case,
        (t1 - t0).as_secs_f64(),
        dirs.len(),
        (t2 - t1).as_secs_f64(),
        path.display()
    );
    Ok(())
}
