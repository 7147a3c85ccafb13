//! `floatbridge modes`: natural periods, labels, damping of the hydroelastic system.

use super::ModelArgs;
use floatbridge::Result;
use floatbridge::analysis::ModeOptions;
use floatbridge::frequency::modal::Mode;
use floatbridge::report::table::{Column, Format, FormatChoice, Provenance, TableMeta, TableWriter, Value};
use std::path::{Path, PathBuf};

/// Natural periods with frequency-dependent added mass, mode labels (Y/Z/RX + half waves),
/// potential and structural damping ratios and damped poles; writes DIR/modes.csv (or .parquet).
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Number of modes.
    #[arg(long, default_value_t = 20)]
    pub n: usize,
    /// Use the infinite-frequency added mass only (no iteration to each mode's frequency).
    #[arg(long)]
    pub a_inf_only: bool,
    /// Table format: csv, parquet, or auto (CSV for a table this small).
    #[arg(long, default_value = "auto")]
    pub format: FormatChoice,
    /// Output directory.
    #[arg(long, default_value = "outputs/modes")]
    pub out: PathBuf,
}

/// The columns of modes.csv.
fn columns() -> Vec<Column> {
    vec![
        Column::int("n"),
        Column::float("period_s", "s"),
        Column::text("label"),
        Column::text("dominant"),
        Column::float("potential_damping_ratio", ""),
        Column::float("structural_damping_ratio", ""),
        Column::float("damped_period_s", "s"),
        Column::float("damping_ratio", ""),
        Column::float("forced_peak_period_s", "s").nullable(),
        Column::float("period_start_s", "s"),
        Column::float("energy_y", ""),
        Column::float("energy_z", ""),
        Column::float("energy_rx", ""),
        Column::int("iterations"),
    ]
}

/// Writes the modes table (CSV, or Parquet if the extension says so).
pub fn write_csv(modes: &[Mode], path: &Path) -> Result<()> {
    write_table(modes, path, Format::from_path(path).unwrap_or(Format::Csv), Provenance::of_run(None)?)
}

/// Writes the modes table in `format`.
pub fn write_table(modes: &[Mode], path: &Path, format: Format, provenance: Provenance) -> Result<()> {
    let meta = TableMeta { table: "modes".into(), conventions: Vec::new(), provenance };
    let mut w = TableWriter::create(path, format, columns(), &meta)?;
    for (i, m) in modes.iter().enumerate() {
        w.write_row(&[
            Value::Int(i as i64 + 1),
            Value::Float(m.period),
            Value::Text(&m.label),
            Value::Text(m.dominant.name()),
            Value::Float(m.potential_damping_ratio),
            Value::Float(m.structural_damping_ratio),
            Value::Float(m.damped_period),
            Value::Float(m.damping_ratio),
            m.forced_peak_period.map_or(Value::Missing, Value::Float),
            Value::Float(m.period_start),
            Value::Float(m.energy[0]),
            Value::Float(m.energy[1]),
            Value::Float(m.energy[2]),
            Value::Int(m.iterations as i64),
        ])?;
    }
    w.finish().map(|_| ())
}

pub fn run(args: &Args) -> Result<()> {
    if args.n == 0 {
        return Err(floatbridge::Error::Usage("--n must be at least 1".into()));
    }
    floatbridge::model::limits::usage_count(args.n, floatbridge::model::limits::MAX_MODES, "--n")?;
    floatbridge::model::args::output_dir(&args.out)?;
    let analysis = args.model.analysis(None)?;
    let modes = analysis.modes(&ModeOptions { n_modes: args.n, frequency_dependent: !args.a_inf_only })?;
    println!(
        "{:>3} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8}",
        "n", "label", "T [s]", "T_d [s]", "T_peak", "T_A∞ [s]", "ζ_pot", "ζ_pole"
    );
    for (i, m) in modes.iter().enumerate() {
        let peak = m.forced_peak_period.map_or("–".to_string(), |t| format!("{t:.3}"));
        println!(
            "{:>3} {:>6} {:>9.3} {:>9.3} {:>9} {:>9.3} {:>8.3} {:>8.3}",
            i + 1,
            m.label,
            m.period,
            m.damped_period,
            peak,
            m.period_start,
            m.potential_damping_ratio,
            m.damping_ratio
        );
    }
    let (path, format) = args.format.path_in(&args.out, "modes", modes.len());
    write_table(&modes, &path, format, args.model.provenance()?)?;
    floatbridge::report::figures::mode_shapes_figure(analysis.bridge(), &modes[..modes.len().min(12)])
        .write_svg(&args.out.join("modes.svg"))?;
    println!("wrote {}", path.display());
    Ok(())
}
