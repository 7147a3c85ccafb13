//! `floatbridge calibrate`: trace residuals against measured data to missing effects, refit,
//! and report before/after.

use super::stats::default_seastates;
use super::ModelArgs;
use floatbridge::calibrate::{self, convert, measured, Filter, Input, Setup};
use floatbridge::output::write_text_atomic;
use floatbridge::waves::SeaStates;
use floatbridge::{Error, Result};
use std::path::PathBuf;

/// Calibrates the model on measured data (CSV, see validation/measured/README.md): writes
/// DIR/report.json, DIR/report.md, DIR/errors.svg and DIR/calibrated.toml.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Measured-data CSV (repeatable).
    #[arg(long, value_name = "FILE.csv", required_unless_present = "convert_paper_data")]
    pub measured: Vec<PathBuf>,
    /// Candidate effects, comma separated (default: the whole library except pontoon_mass).
    #[arg(long, value_name = "LIST")]
    pub effects: Vec<String>,
    /// Hold out observations matching KEY=V1|V2 or KEY~TEXT (KEY: kind, case, response,
    /// position, label, unit); repeatable (any match). Default: the last irregular-wave test.
    #[arg(long, value_name = "FILTER")]
    pub holdout: Vec<String>,
    /// Sea-state file (TOML). Default: inputs/seastates.toml (paper Table 4).
    #[arg(long, value_name = "FILE")]
    pub seastates: Option<PathBuf>,
    /// Frequencies of the analysis grid while fitting (0: the model's own); the reported
    /// before/after values always use the model's own grid.
    #[arg(long, default_value_t = 120)]
    pub fit_n_omega: usize,
    /// Most effects to add.
    #[arg(long, default_value_t = 6)]
    pub max_effects: usize,
    /// Modes computed first for the period observations (more are added while a label is missing).
    #[arg(long, default_value_t = 10)]
    pub n_modes: usize,
    /// Extra model to report on every observation: NAME:KEY=VALUE;KEY=VALUE (repeatable).
    #[arg(long, value_name = "NAME:OVERRIDES")]
    pub compare: Vec<String>,
    /// Reference model values in the measured-data format: NAME=FILE.csv (repeatable).
    #[arg(long, value_name = "NAME=FILE")]
    pub reference: Vec<String>,
    /// Title of report.md.
    #[arg(long, default_value = "Calibration report")]
    pub title: String,
    /// Also write report.md (with the title) to this file.
    #[arg(long, value_name = "FILE")]
    pub markdown: Option<PathBuf>,
    /// Convert the paper's tables in DIR (../shared/data) into the measured-data format in --out
    /// and exit.
    #[arg(long, value_name = "DIR")]
    pub convert_paper_data: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "outputs/calibrate")]
    pub out: PathBuf,
}

fn setup(args: &Args) -> Result<Setup> {
    let model_path = args.model.model.clone().unwrap_or_else(super::default_model);
    let seastates = SeaStates::load(args.seastates.clone().unwrap_or_else(default_seastates))?;
    Ok(Setup { model_path, overrides: args.model.set.clone(), seastates, n_modes: args.n_modes })
}

fn parse_compare(spec: &str) -> Result<(String, Vec<String>)> {
    let (name, rest) = spec.split_once(':').ok_or_else(|| Error::Usage(format!("--compare `{spec}`: expected NAME:KEY=VALUE;KEY=VALUE")))?;
    let ov: Vec<String> = rest.split(';').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    if ov.is_empty() || ov.iter().any(|o| !o.contains('=')) {
        return Err(Error::Usage(format!("--compare `{spec}`: every override needs KEY=VALUE")));
    }
    Ok((name.trim().to_string(), ov))
}

fn run_convert(args: &Args, dir: &std::path::Path) -> Result<()> {
    let files = convert::convert_paper_data(dir, &setup(args)?)?;
    for f in files {
        let path = args.out.join(&f.file_name);
        write_text_atomic(&path, &measured::to_csv(&f.observations, &f.comments))?;
        println!("wrote {} ({} observations)", path.display(), f.observations.len());
    }
    Ok(())
}

pub fn run(args: &Args) -> Result<()> {
    if let Some(dir) = &args.convert_paper_data {
        return run_convert(args, dir);
    }
    let mut observations = Vec::new();
    for m in &args.measured {
        observations.extend(measured::read(m)?);
    }
    let fit_n = (args.fit_n_omega > 0).then_some(args.fit_n_omega);
    let mut input = Input::new(setup(args)?, observations, fit_n);
    input.sources = args.measured.iter().map(|p| p.display().to_string()).collect();
    input.effects = args.effects.clone();
    input.holdout = args.holdout.iter().map(|h| Filter::parse(h)).collect::<Result<_>>()?;
    input.select.max_effects = args.max_effects;
    input.comparisons = args.compare.iter().map(|c| parse_compare(c)).collect::<Result<_>>()?;
    for r in &args.reference {
        let (name, file) = r.split_once('=').ok_or_else(|| Error::Usage(format!("--reference `{r}`: expected NAME=FILE.csv")))?;
        input.references.push((name.trim().to_string(), measured::read(std::path::Path::new(file.trim()))?));
    }
    input.select.progress = true;
    let report = calibrate::calibrate(&input)?;
    report.write(&args.out, &input)?;
    if let Some(md) = &args.markdown {
        write_text_atomic(md, &report.markdown(&args.title))?;
    }
    if args.title != "Calibration report" {
        write_text_atomic(&args.out.join("report.md"), &report.markdown(&args.title))?;
    }
    let (b, a, hb, ha) = (&report.error_before, &report.error_after, &report.holdout_before, &report.holdout_after);
    println!("calibration: rms log error {:.3} -> {:.3} (n = {}), held out: {:.3} -> {:.3} (n = {})", b.rms_log, a.rms_log, b.n, hb.rms_log, ha.rms_log, hb.n);
    for e in &report.effects {
        let p: Vec<String> = e.parameters.iter().map(|(k, v)| format!("{k} = {v}{}", e.uncertainty.get(k).map_or(String::new(), |u| format!(" ± {u:.3}")))).collect();
        println!("  effect {}: {}", e.name, p.join(", "));
    }
    if report.effects.is_empty() {
        println!("  no effect added");
    }
    println!("{}", report.verdict);
    println!("wrote {}/report.json, report.md, errors.svg, calibrated.toml ({:.0} s)", args.out.display(), report.run.seconds);
    Ok(())
}
