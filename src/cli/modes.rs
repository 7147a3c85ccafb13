//! `floatbridge modes`: natural periods, labels, damping of the hydroelastic system.

use super::ModelArgs;
use floatbridge::Result;
use floatbridge::frequency::modal::{self, Mode};
use floatbridge::report::output::{CsvTable, fmt_f64};
use std::path::{Path, PathBuf};

/// Natural periods with frequency-dependent added mass, mode labels (Y/Z/RX + half waves),
/// potential and structural damping ratios and damped poles; writes DIR/modes.csv.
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
    /// Output directory.
    #[arg(long, default_value = "outputs/modes")]
    pub out: PathBuf,
}

/// Writes modes.csv.
pub fn write_csv(modes: &[Mode], path: &Path) -> Result<()> {
    let mut t = CsvTable::new([
        "n",
        "period_s",
        "label",
        "dominant",
        "potential_damping_ratio",
        "structural_damping_ratio",
        "damped_period_s",
        "damping_ratio",
        "forced_peak_period_s",
        "period_start_s",
        "energy_y",
        "energy_z",
        "energy_rx",
        "iterations",
    ]);
    for (i, m) in modes.iter().enumerate() {
        t.push_row([
            (i + 1).to_string(),
            fmt_f64(m.period),
            m.label.clone(),
            m.dominant.name().to_string(),
            fmt_f64(m.potential_damping_ratio),
            fmt_f64(m.structural_damping_ratio),
            fmt_f64(m.damped_period),
            fmt_f64(m.damping_ratio),
            m.forced_peak_period.map_or(String::new(), fmt_f64),
            fmt_f64(m.period_start),
            fmt_f64(m.energy[0]),
            fmt_f64(m.energy[1]),
            fmt_f64(m.energy[2]),
            m.iterations.to_string(),
        ]);
    }
    t.write(path)
}

pub fn run(args: &Args) -> Result<()> {
    if args.n == 0 {
        return Err(floatbridge::Error::Usage("--n must be at least 1".into()));
    }
    floatbridge::model::limits::usage_count(args.n, floatbridge::model::limits::MAX_MODES, "--n")?;
    floatbridge::model::args::output_dir(&args.out)?;
    let bridge = args.model.bridge()?;
    let modes = modal::analyse_bridge(&bridge, args.n, !args.a_inf_only)?;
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
    let path = args.out.join("modes.csv");
    write_csv(&modes, &path)?;
    floatbridge::report::figures::mode_shapes_figure(&bridge, &modes[..modes.len().min(12)])
        .write_svg(&args.out.join("modes.svg"))?;
    println!("wrote {}", path.display());
    Ok(())
}
