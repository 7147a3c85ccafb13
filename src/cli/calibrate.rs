//! `floatbridge calibrate`: trace residuals against measured data to missing effects, refit,
//! and report before/after.

use super::ModelArgs;
use super::stats::default_seastates;
use floatbridge::calibrate::{self, Filter, Input, Setup, convert, measured};
use floatbridge::report::output::write_text_atomic;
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
    #[arg(long, value_name = "FILE.csv", required_unless_present_any = ["convert_paper_data", "summarize"])]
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
    let seastates = SeaStates::load(args.seastates.clone().unwrap_or_else(default_seastates))?;
    Ok(Setup { model_path, overrides: args.model.set.clone(), seastates, n_modes: args.n_modes })
}

fn parse_compare(spec: &str) -> Result<(String, Vec<String>)> {
    let (name, rest) = spec
        .split_once(':')
        .ok_or_else(|| Error::Usage(format!("--compare `{spec}`: expected NAME:KEY=VALUE;KEY=VALUE")))?;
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
    input.offset_correction = !args.no_confirmation;
    input.confirm = !args.no_confirmation;
    input.peak_identification = !args.stated_peak_uncertainty;
    input.quasi_prior = !args.plain_priors;
    input.comparisons = args.compare.iter().map(|c| parse_compare(c)).collect::<Result<_>>()?;
    for r in &args.reference {
        let (name, file) =
            r.split_once('=').ok_or_else(|| Error::Usage(format!("--reference `{r}`: expected NAME=FILE.csv")))?;
        input.references.push((name.trim().to_string(), measured::read(std::path::Path::new(file.trim()))?));
    }
    input.select.progress = true;
    let report = calibrate::calibrate(&input).map_err(name_flags)?;
    report.write(&args.out, &input)?;
    if let Some(md) = &args.markdown {
        let mut text = if args.append { std::fs::read_to_string(md).unwrap_or_default() } else { String::new() };
        text.push_str(&report.markdown(&args.title));
        write_text_atomic(md, &text)?;
    }
    if args.title != "Calibration report" {
        write_text_atomic(&args.out.join("report.md"), &report.markdown(&args.title))?;
    }
    let (b, a, hb, ha) = (&report.error_before, &report.error_after, &report.holdout_before, &report.holdout_after);
    println!(
        "calibration: rms log error {:.3} -> {:.3} (n = {}), held out: {:.3} -> {:.3} (n = {})",
        b.rms_log, a.rms_log, b.n, hb.rms_log, ha.rms_log, hb.n
    );
    for e in &report.effects {
        let p: Vec<String> = e
            .parameters
            .iter()
            .map(|(k, v)| format!("{k} = {v}{}", e.uncertainty.get(k).map_or(String::new(), |u| format!(" ± {u:.3}"))))
            .collect();
        println!("  effect {}: {}", e.name, p.join(", "));
    }
    if report.effects.is_empty() {
        println!("  no effect added");
    }
    println!("{}", report.verdict);
    println!(
        "wrote {}/report.json, report.md, errors.svg, calibrated.toml ({:.0} s)",
        args.out.display(),
        report.run.seconds
    );
    Ok(())
}

/// Markdown summary of several calibration runs (`NAME=DIR/report.json` each): effects found,
/// errors before/after, and the natural periods under every run and comparison model.
pub fn summary(runs: &[(String, serde_json::Value)]) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("## Summary of the runs\n\n");
    s.push_str("| run | held out | effects found (± 1σ) | calibration rms log error | calibration χ²/n | held-out rms log error | held-out χ²/n | residual remains |\n|---|---|---|---|---|---|---|---|\n");
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let ratio = |e: &serde_json::Value| f(&e["chi2"]) / f(&e["n"]).max(1.0);
    for (name, j) in runs {
        let effects: Vec<String> = j["effects"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|e| {
                        let p: Vec<String> = e["parameters"]
                            .as_object()
                            .map(|m| {
                                m.iter()
                                    .map(|(k, v)| match (v.as_f64(), e["uncertainty"][k].as_f64()) {
                                        (Some(x), Some(u)) => format!("{k} = {x:.3} ± {u:.3}"),
                                        (Some(x), None) => format!("{k} = {x:.3}"),
                                        _ => format!("{k} = {v}"),
                                    })
                                    .collect()
                            })
                            .unwrap_or_default();
                        format!("{} ({})", e["name"].as_str().unwrap_or(""), p.join(", "))
                    })
                    .collect()
            })
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {:.3} → {:.3} | {:.1} → {:.1} | {:.3} → {:.3} | {:.1} → {:.1} | {} |",
            j["holdout"].as_str().unwrap_or(""),
            if effects.is_empty() { "none".into() } else { effects.join("; ") },
            f(&j["error_before"]["rms_log"]),
            f(&j["error_after"]["rms_log"]),
            ratio(&j["error_before"]),
            ratio(&j["error_after"]),
            f(&j["holdout_before"]["rms_log"]),
            f(&j["holdout_after"]["rms_log"]),
            ratio(&j["holdout_before"]),
            ratio(&j["holdout_after"]),
            j["residual_remains"].as_bool().map_or("?", |b| if b { "yes" } else { "no" }),
        );
    }
    let Some((_, first)) = runs.first() else { return s };
    let obs = first["observations"].as_array().cloned().unwrap_or_default();
    let extra: Vec<(String, Vec<serde_json::Value>)> = ["comparisons", "references"]
        .iter()
        .flat_map(|k| first[*k].as_array().cloned().unwrap_or_default())
        .map(|c| (c["name"].as_str().unwrap_or("").to_string(), c["values"].as_array().cloned().unwrap_or_default()))
        .collect();
    s.push_str("\n### Natural periods [s]: measured, nominal, after each run, comparison models\n\n| mode | measured | nominal |");
    for (name, _) in runs {
        let _ = write!(s, " {name} |");
    }
    for (name, _) in &extra {
        let _ = write!(s, " {name} |");
    }
    let _ = writeln!(s, "\n|---|---|---|{}", "---|".repeat(runs.len() + extra.len()));
    for (i, o) in obs.iter().enumerate().filter(|(_, o)| o["kind"] == "period") {
        let _ =
            write!(s, "| {} | {:.2} | {:.2} |", o["label"].as_str().unwrap_or(""), f(&o["measured"]), f(&o["before"]));
        for (_, j) in runs {
            let a = j["observations"].as_array().and_then(|v| {
                v.iter().find(|x| x["kind"] == "period" && x["label"] == o["label"]).map(|x| f(&x["after"]))
            });
            let _ = write!(s, " {} |", a.map_or("–".into(), |v| format!("{v:.2}")));
        }
        for (_, vals) in &extra {
            let v = vals.get(i).map_or(f64::NAN, f);
            let _ = write!(s, " {} |", if v.is_finite() { format!("{v:.2}") } else { "–".into() });
        }
        s.push('\n');
    }
    s.push('\n');
    s
}

/// The library names the option it refuses (`effects list`, `holdout filter`); on the command
/// line these are the `--effects` and `--holdout` flags, so usage errors name the flag.
fn name_flags(e: Error) -> Error {
    match e {
        Error::Usage(m) => {
            let m = match (m.strip_prefix("effects list"), m.strip_prefix("holdout filter")) {
                (Some(rest), _) => format!("--effects{rest}"),
                (_, Some(rest)) => format!("--holdout{rest}"),
                _ => m,
            };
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
        let text = std::fs::read_to_string(file.trim()).map_err(|e| Error::io(file.trim(), e))?;
        let j: serde_json::Value = serde_json::from_str(&text).map_err(|e| Error::Parse {
            file: file.trim().into(),
            line: e.line(),
            message: e.to_string(),
        })?;
        runs.push((name.trim().to_string(), j));
    }
    let md = summary(&runs);
    match &args.markdown {
        Some(path) => {
            let mut text = if args.append { std::fs::read_to_string(path).unwrap_or_default() } else { String::new() };
            text.push_str(&md);
            write_text_atomic(path, &text)?;
            println!("wrote {}", path.display());
        }
        None => print!("{md}"),
    }
    Ok(())
}
