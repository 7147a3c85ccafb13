//! `floatbridge stats` and `floatbridge sweep`: irregular-sea response statistics.

use super::ModelArgs;
use floatbridge::Result;
use floatbridge::analysis::{Analysis, SeaOptions};
use floatbridge::model::{args as check_args, limits};
use floatbridge::report::sea_response as tables;
use floatbridge::report::table::{FormatChoice, TableOut};
use floatbridge::report::{figures, schemas};
use floatbridge::statistics::sea_response::{DragOptions, SeaResponse};
use std::path::PathBuf;
use std::time::Instant;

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
    /// The model (`--model`, `--set`) with the sea states of `--seastates`.
    pub fn analysis(&self) -> Result<Analysis> {
        self.model.analysis(self.seastates.as_deref())
    }

    /// The paper's responses on the model's frequency grid, the main wave direction offset by
    /// `offset_deg` \[deg\], drag as `--no-drag` says.
    pub fn options(&self, offset_deg: f64) -> SeaOptions {
        let drag = DragOptions { enabled: !self.no_drag, ..Default::default() };
        SeaOptions { direction_offset_deg: offset_deg, drag, ..Default::default() }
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

pub fn run(args: &Args) -> Result<()> {
    check_args::angle(args.dir_offset, "--dir-offset")?;
    check_args::output_dir(&args.out)?;
    let analysis = args.sea.analysis()?;
    let opts = args.sea.options(args.dir_offset);
    let mut stats = tables::stats_table();
    let mut spectra = tables::spectra_table();
    let mut runs = Vec::new();
    for case in &args.cases {
        let t0 = Instant::now();
        let r = analysis.sea_response(case, &opts)?;
        println!(
            "case {case}: {} directions, drag linearisation {} iterations (converged: {}, last change {:.1e}), {:.2} s",
            r.directions.len(),
            r.drag.iterations,
            r.drag.converged,
            r.drag.last_change,
            t0.elapsed().as_secs_f64()
        );
        tables::stats_rows(&mut stats, &r);
        tables::spectra_rows(&mut spectra, case, &r);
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
    figures::spectra_figure("Response spectra", &labelled, &figures::FIG7_RESPONSES)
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
    let analysis = args.sea.analysis()?;
    let main_deg = analysis.sea_state(&args.case)?.direction_deg;
    let t0 = Instant::now();
    let base = analysis.sea_response(&args.case, &args.sea.options(0.0))?;
    let t1 = Instant::now();
    let offsets: Vec<f64> = dirs.iter().map(|d| d - main_deg).collect();
    let stds = analysis.sweep(&args.case, &base, &offsets)?;
    let t2 = Instant::now();
    let format = args.format.resolve(dirs.len() * base.responses.len());
    let out = TableOut { dir: args.out.clone(), format, provenance: args.sea.model.provenance()? };
    let path = tables::write_sweep(&out, &args.case, &dirs, &base.responses, &stds)?;
    figures::sweep_figure(&format!("Test {}: std against wave direction", args.case), &base.responses, &dirs, &stds)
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
