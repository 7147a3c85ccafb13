//! `floatbridge time`: time-domain verification of a frequency-domain case (Cummins equation,
//! Newmark-β, fitted radiation memory, nonlinear Morison drag), a regular wave, or a numerical
//! decay test.

mod args;
mod options;

pub use args::Args;

use floatbridge::analysis::TimeCheck;
use floatbridge::frequency::response;
use floatbridge::hydro::PontoonHydro;
use floatbridge::report::table::TableOut;
use floatbridge::report::timedomain as out;
use floatbridge::timedomain::bridge::driver::RunConfig;
use floatbridge::timedomain::bridge::reduced::ReducedBridge;
use floatbridge::timedomain::verify::{self, Models};
use floatbridge::waves::SeaStates;
use floatbridge::{Error, Result};
use options::{check_of, name_flags, options_of};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

pub fn run(args: &Args) -> Result<()> {
    let check = check_of(args)?;
    let opts = options_of(args, &check);
    opts.validate(&check, args.duration, args.welch_segment).map_err(name_flags)?;
    floatbridge::model::args::output_dir(&args.out)?;
    let seas = match &args.case {
        Some(_) => {
            Some(SeaStates::load(args.seastates.clone().unwrap_or_else(floatbridge::analysis::paper_seastates_path))?)
        }
        None => None,
    };
    let sea = match (&seas, &args.case) {
        (Some(s), Some(c)) => Some(s.case(c)?),
        _ => None,
    };
    let t0 = Instant::now();
    let bridge = args.model.bridge()?;
    let full = response::standard_set(&bridge);
    let series = response::select(&args.series, &full).map_err(|e| Error::Usage(format!("--series: {e}")))?;
    if sea.is_some() {
        opts.check_sea_record(&bridge)?;
    }
    let hydro = PontoonHydro::load(&bridge)?;
    let model = ReducedBridge::build(&bridge, &hydro, &opts.reduction)?;
    print!("{}", out::model_summary(&model, t0.elapsed().as_secs_f64()));
    let models = Models { bridge: &bridge, hydro: &hydro, reduced: &model };
    let cfg = opts.run;
    let files = match (sea, &check, &args.decay) {
        (Some(sea), ..) => {
            let c = with_progress(|p| verify::sea_state(models, &full, sea, &opts.sea, &cfg, Some(p)))?;
            print!("{}", out::sea_state_summary(&c, sea, &cfg, opts.sea.drag));
            out::write_sea_state(
                &tables(args, &cfg, &series)?,
                &sea.id,
                opts.sea.drag,
                &c,
                &series,
                args.welch_segment,
            )?
        }
        (None, TimeCheck::Regular(wave), _) => {
            let c = with_progress(|p| verify::regular_wave(models, &full, wave, &cfg, Some(p)))?;
            print!("{}", out::regular_wave_summary(&c, wave));
            out::write_regular_wave(&tables(args, &cfg, &series)?, wave.period, &c, &series, args.welch_segment)?
        }
        (None, _, Some(key)) => {
            let c = verify::decay(models, key, args.duration, args.dt).map_err(|e| match e {
                Error::Input { message, .. } => Error::Usage(format!("--decay: {message}")),
                e => e,
            })?;
            print!("{}", out::decay_summary(&c));
            let files = out::write_decay_check(&tables(args, &cfg, &series)?, &c)?;
            println!("wrote {}/{}", args.out.display(), names(&files).join(" and "));
            return Ok(());
        }
        _ => return Err(Error::Usage("give exactly one of --case, --regular-period and --decay".into())),
    };
    println!("wrote {}/{}", args.out.display(), names(&files).join(", "));
    Ok(())
}

/// Where the tables go; the format for `auto` is judged by the samples of the series table.
fn tables(args: &Args, cfg: &RunConfig, series: &[usize]) -> Result<TableOut> {
    let samples = (cfg.duration / cfg.output_dt) as usize * (series.len() + 2);
    let format = args.format.resolve(samples);
    Ok(TableOut { dir: args.out.clone(), format, provenance: args.model.provenance()? })
}

/// The file names of `files`.
fn names(files: &[PathBuf]) -> Vec<String> {
    files.iter().map(|f| f.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned())).collect()
}

/// Runs `simulate` with a terminal progress bar (hidden when stdout is not a terminal).
fn with_progress<T>(simulate: impl FnOnce(&mut dyn FnMut(usize, usize)) -> Result<T>) -> Result<T> {
    let pb =
        if std::io::stdout().is_terminal() { indicatif::ProgressBar::new(1) } else { indicatif::ProgressBar::hidden() };
    if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% {elapsed}/{duration}") {
        pb.set_style(style.progress_chars("=> "));
    }
    pb.set_message("simulating");
    let mut progress = |done: usize, total: usize| {
        pb.set_length(total as u64);
        pb.set_position(done as u64);
    };
    let r = simulate(&mut progress);
    pb.finish_and_clear();
    r
}
