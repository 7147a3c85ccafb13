//! `floatbridge time`: time-domain verification of a frequency-domain case (Cummins equation,
//! Newmark-β, fitted radiation memory, nonlinear Morison drag), a regular wave, or a numerical
//! decay test.

mod args;
mod options;
mod progress;

pub use args::Args;

use floatbridge::analysis::TimeCheck;
use floatbridge::frequency::response;
use floatbridge::report::table::TableOut;
use floatbridge::report::timedomain as out;
use floatbridge::timedomain::bridge::driver::RunConfig;
use floatbridge::{Error, Result};
use options::{check_of, name_flags, options_of};
use std::path::PathBuf;
use std::time::Instant;

pub fn run(args: &Args) -> Result<()> {
    let check = check_of(args)?;
    let mut opts = options_of(args, &check);
    opts.validate(&check, args.duration, args.welch_segment).map_err(name_flags)?;
    floatbridge::model::args::output_dir(&args.out)?;
    let t0 = Instant::now();
    // The sea-state file is read only for a sea state (and then its case looked up at once).
    let analysis = args.model.analysis(args.seastates.as_deref().filter(|_| args.case.is_some()))?;
    let sea = args.case.as_deref().map(|c| analysis.sea_state(c)).transpose()?;
    let series = response::select(&args.series, &response::standard_set(analysis.bridge()))
        .map_err(|e| Error::Usage(format!("--series: {e}")))?;
    if sea.is_some() {
        opts.check_sea_record(analysis.bridge())?;
    }
    let (pb, progress) = progress::bar();
    opts.progress = Some(progress);
    let td = analysis.time_domain(&opts)?;
    print!("{}", out::model_summary(td.model(), t0.elapsed().as_secs_f64()));
    let cfg = opts.run;
    let files = match (sea, &check, &args.decay) {
        (Some(sea), ..) => {
            let c = td.sea_state(&sea.id);
            pb.finish_and_clear();
            let c = c?;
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
            let c = td.regular_wave(wave);
            pb.finish_and_clear();
            let c = c?;
            print!("{}", out::regular_wave_summary(&c, wave));
            out::write_regular_wave(&tables(args, &cfg, &series)?, wave.period, &c, &series, args.welch_segment)?
        }
        (None, _, Some(key)) => {
            let c = td.decay(key).map_err(|e| match e {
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
