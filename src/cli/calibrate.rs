//! `floatbridge calibrate`: trace residuals against measured data to missing effects, refit,
//! and report before/after.

use super::ModelArgs;
use floatbridge::calibrate::{self, Filter, Input, Setup, convert, measured, report};
use floatbridge::report::output::write_text_atomic;
use floatbridge::waves::SeaStates;
use floatbridge::{Error, Result};
use std::path::{Path, PathBuf};

/// Calibrates the model on measured data (CSV, see validation/measured/README.md): writes
/// DIR/report.json, DIR/report.md, DIR/errors.svg and DIR/calibrated.toml.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Measured-data CSV (repeatable).
    #[arg(long, value_name = "FILE.csv", required_unless_present_any = ["convert_paper_data", "summarize"])]
    pub measured: Vec<PathBuf>,
    /// Candidate effects, comma separated (default: the whole library except pontoon_mass).
    #[arg(long, value_name = "LIST")]
    pub effects: Vec<String>,
    /// Hold out observations matching KEY=V1|V2 or KEY~TEXT (KEY: kind, case, response,
    /// position, label, unit); repeatable (any match); `none`: hold out nothing, the final fit
    /// on every observation. Default: the last irregular-wave test.
    #[arg(long, value_name = "FILTER")]
    pub holdout: Vec<String>,
    /// Sea-state file (TOML). Default: inputs/seastates.toml (paper Table 4).
    #[arg(long, value_name = "FILE")]
    pub seastates: Option<PathBuf>,
    /// Frequencies of the analysis grid while fitting (0: the model's own); the reported
    /// before/after values always use the model's own grid.
    #[arg(long, default_value_t = 120)]
    pub fit_n_omega: usize,
    /// Plain EBIC: do not divide χ² changes by the overdispersion of the larger model.
    #[arg(long)]
    pub plain_ebic: bool,
    /// Accept effects without the leave-one-group-out cross-validation check.
    #[arg(long)]
    pub no_cross_validation: bool,
    /// Fit without subtracting the nominal reporting-minus-fit-grid offset, and accept effects
    /// without confirming them on the reporting model (the behaviour before issue 11).
    #[arg(long)]
    pub no_confirmation: bool,
    /// Keep the stated uncertainty of periods read from peaks (default: replace it by the
    /// identification uncertainty from the nominal model's half-power width and resolution).
    #[arg(long)]
    pub stated_peak_uncertainty: bool,
    /// Keep the priors at their stated σ when the data are overdispersed (default: when the
    /// selected model leaves χ²/(n − K) = ĉ > 1, select again with every prior counting ĉ times
    /// more, the quasi-likelihood posterior).
    #[arg(long)]
    pub plain_priors: bool,
    /// Greedy forward selection only: no pair stage when no single candidate passes, and no
    /// backward step after an acceptance (the behaviour before the twelfth session).
    #[arg(long)]
    pub greedy: bool,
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
    /// Append to the --markdown file instead of replacing it.
    #[arg(long)]
    pub append: bool,
    /// Summarise finished runs NAME=DIR/report.json (repeatable) into --markdown and exit.
    #[arg(long, value_name = "NAME=FILE")]
    pub summarize: Vec<String>,
    /// Convert the paper's tables in DIR (validation/paper) into the measured-data format in --out
    /// and exit.
    #[arg(long, value_name = "DIR")]
    pub convert_paper_data: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "outputs/calibrate")]
    pub out: PathBuf,
}

fn setup(args: &Args) -> Result<Setup> {
    let model_path = args.model.model.clone().unwrap_or_else(super::default_model);
    let seastates =
        SeaStates::load(args.seastates.clone().unwrap_or_else(floatbridge::analysis::paper_seastates_path))?;
    Ok(Setup { model_path, overrides: args.model.set.clone(), seastates, n_modes: args.n_modes })
}

fn run_convert(args: &Args, dir: &Path) -> Result<()> {
    let files = convert::convert_paper_data(dir, &setup(args)?)?;
    for f in files {
        let path = args.out.join(&f.file_name);
        write_text_atomic(&path, &measured::to_csv(&f.observations, &f.comments))?;
        println!("wrote {} ({} observations)", path.display(), f.observations.len());
    }
    Ok(())
}

pub fn run(args: &Args) -> Result<()> {
    floatbridge::model::args::output_dir(&args.out)?;
    floatbridge::model::limits::usage_count(
        args.fit_n_omega,
        floatbridge::model::limits::MAX_N_OMEGA,
        "--fit-n-omega",
    )?;
    floatbridge::model::limits::usage_count(args.n_modes, floatbridge::model::limits::MAX_MODES, "--n-modes")?;
    if !args.summarize.is_empty() {
        return run_summary(args);
    }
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
    input.holdout = args.holdout.iter().map(|h| Filter::parse(h)).collect::<Result<_>>().map_err(name_flags)?;
    input.select.max_effects = args.max_effects;
    input.select.overdispersion = !args.plain_ebic;
    input.select.cross_validate = !args.no_cross_validation;
    if args.greedy {
        input.select.pair_fits = 0;
        input.select.backward = false;
    }
    input.offset_correction = !args.no_confirmation;
    input.confirm = !args.no_confirmation;
    input.peak_identification = !args.stated_peak_uncertainty;
    input.quasi_prior = !args.plain_priors;
    input.comparisons =
        args.compare.iter().map(|c| calibrate::parse_comparison(c)).collect::<Result<_>>().map_err(name_flags)?;
    for r in &args.reference {
        let (name, file) =
            r.split_once('=').ok_or_else(|| Error::Usage(format!("--reference `{r}`: expected NAME=FILE.csv")))?;
        input.references.push((name.trim().to_string(), measured::read(Path::new(file.trim()))?));
    }
    input.select.progress = true;
    let report = calibrate::calibrate(&input).map_err(name_flags)?;
    report.write(&args.out, &input)?;
    if let Some(md) = &args.markdown {
        write_markdown(md, &report.markdown(&args.title), args.append)?;
    }
    if args.title != "Calibration report" {
        write_text_atomic(&args.out.join("report.md"), &report.markdown(&args.title))?;
    }
    print!("{}", report.console_summary());
    println!(
        "wrote {}/report.json, report.md, errors.svg, calibrated.toml ({:.0} s)",
        args.out.display(),
        report.run.seconds
    );
    Ok(())
}

/// The library names the option it refuses (`effects list`, `holdout filter`, `comparison
/// model`); on the command line these are the `--effects`, `--holdout` and `--compare` flags, so
/// usage errors name the flag.
fn name_flags(e: Error) -> Error {
    match e {
        Error::Usage(m) => {
            let flags =
                [("effects list", "--effects"), ("holdout filter", "--holdout"), ("comparison model", "--compare")];
            let m = flags
                .iter()
                .find_map(|(field, flag)| m.strip_prefix(field).map(|rest| format!("{flag}{rest}")))
                .unwrap_or(m);
            Error::Usage(m)
        }
        other => other,
    }
}

fn run_summary(args: &Args) -> Result<()> {
    let mut runs = Vec::new();
    for spec in &args.summarize {
        let (name, file) = spec
            .split_once('=')
            .ok_or_else(|| Error::Usage(format!("--summarize `{spec}`: expected NAME=DIR/report.json")))?;
        runs.push((name.trim().to_string(), report::read_run(Path::new(file.trim()))?));
    }
    let md = report::summary(&runs);
    match &args.markdown {
        Some(path) => {
            write_markdown(path, &md, args.append)?;
            println!("wrote {}", path.display());
        }
        None => print!("{md}"),
    }
    Ok(())
}

/// Writes `md` to `path`, after the file's text with `append`.
fn write_markdown(path: &Path, md: &str, append: bool) -> Result<()> {
    let mut text = if append { std::fs::read_to_string(path).unwrap_or_default() } else { String::new() };
    text.push_str(md);
    write_text_atomic(path, &text)
}
