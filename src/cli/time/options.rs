//! From the flags of `floatbridge time` to the library's option structs, and back from the
//! library's field names to the flags in usage errors.

use super::args::{AInfArg, Args, DragArg};
use floatbridge::analysis::{TimeCheck, TimeDomainOptions};
use floatbridge::timedomain::bridge::driver::RunConfig;
use floatbridge::timedomain::bridge::fitdata::{AInfSource, FitDataOptions};
use floatbridge::timedomain::bridge::reduced::ReductionOptions;
use floatbridge::timedomain::verify::{Drag, RegularWave, SeaStateRun};
use floatbridge::timedomain::{FitOptions, MatrixFitOptions, NewmarkParams};
use floatbridge::{Error, Result};

/// The library names the option it refuses (`run.dt`, `regular.period`, ...); on the command
/// line these are flags.
const FLAGS: [(&str, &str); 17] = [
    ("`run.dt`", "--dt"),
    ("`run.output_dt`", "--output-dt"),
    ("`run.duration`", "--duration"),
    ("`run.lead_in`", "--lead-in"),
    ("`run.ramp`", "--ramp"),
    ("`reduction.omega_max`", "--omega-max"),
    ("`reduction.fit.target_error`", "--fit-error"),
    ("`reduction.fit.skip_tolerance`", "--fit-skip"),
    ("`reduction.fit.max_order`", "--fit-order"),
    ("`reduction.matrix_fit.pole_pairs`", "--fit-poles"),
    ("`reduction.n_modes`", "--modes"),
    ("`welch_segment`", "--welch-segment"),
    ("`regular.period`", "--regular-period"),
    ("`regular.amplitude`", "--regular-amplitude"),
    ("`regular.direction_deg`", "--dir"),
    ("`regular.drag`", "--drag"),
    ("`sea.drag`", "--drag"),
];

pub fn name_flags(e: Error) -> Error {
    match e {
        Error::Usage(m) => Error::Usage(FLAGS.iter().fold(m, |m, (field, flag)| m.replace(field, flag))),
        e => e,
    }
}

/// The check selected by `--case`, `--regular-period` or `--decay` (exactly one).
pub fn check_of(args: &Args) -> Result<TimeCheck> {
    match (&args.case, args.regular_period, &args.decay) {
        (Some(_), None, None) => Ok(TimeCheck::SeaState),
        (None, Some(period), None) => Ok(TimeCheck::Regular(RegularWave {
            period,
            amplitude: args.regular_amplitude,
            direction_deg: args.dir,
            drag: drag_of(args.drag.unwrap_or(DragArg::None)),
        })),
        (None, None, Some(_)) => Ok(TimeCheck::Decay),
        _ => Err(Error::Usage("give exactly one of --case, --regular-period and --decay".into())),
    }
}

/// The library's options from the flags (no progress report: [`super::progress::bar`] adds one).
pub fn options_of(args: &Args, check: &TimeCheck) -> TimeDomainOptions {
    let duration = args.duration.unwrap_or_else(|| check.default_duration());
    TimeDomainOptions {
        reduction: reduction_options(args),
        run: run_config(args, duration),
        duration: args.duration,
        sea: SeaStateRun {
            seed: args.seed,
            rayleigh: args.rayleigh,
            direction_offset_deg: args.dir_offset,
            drag: drag_of(args.drag.unwrap_or(DragArg::Nonlinear)),
        },
        progress: None,
    }
}

fn reduction_options(args: &Args) -> ReductionOptions {
    ReductionOptions {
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
    }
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

fn drag_of(arg: DragArg) -> Drag {
    match arg {
        DragArg::Nonlinear => Drag::Nonlinear,
        DragArg::Linearised => Drag::Linearised,
        DragArg::None => Drag::None,
    }
}
