//! `Analysis::time_domain(..).sea_state(..)` refuses an oversized sea-state wave record before
//! it simulates, with the same input error as `floatbridge time --case` (both go through
//! `TimeDomainOptions::check_sea_record`); the decay and regular-wave checks do not look at it.

use floatbridge::Error;
use floatbridge::analysis::{Analysis, TimeDomainOptions, paper_model_path};

/// The error of the sea-state check of test 532; panics if it ran.
fn refused(a: &Analysis, opts: &TimeDomainOptions) -> Error {
    match a.time_domain(opts).and_then(|td| td.sea_state("532")) {
        Ok(_) => panic!("the oversized record was accepted and simulated"),
        Err(e) => e,
    }
}

#[test]
fn an_oversized_duration_is_refused_before_the_sea_state_is_simulated() {
    let a = Analysis::paper_bridge().unwrap();
    let mut opts = TimeDomainOptions::default();
    // Within the step and sample limits of `validate_run`, but a 5e7-sample wave record.
    (opts.run.dt, opts.run.output_dt, opts.run.duration) = (1.0, 10.0, 5e6);
    opts.validate_run(&floatbridge::analysis::TimeCheck::SeaState, Some(opts.run.duration)).unwrap();
    // The reduced model is built: only the sea-state check needs the wave record.
    let td = a.time_domain(&opts).expect("the decay and regular-wave checks need no wave record");
    let e = td.sea_state("532").expect_err("the oversized record was accepted");
    assert!(e.is_user_error(), "{e}");
    assert!(
        matches!(&e, Error::Input { file, field, .. } if file == "wave synthesis" && field == "length/sample_dt"),
        "{e}"
    );
    let m = e.to_string();
    assert!(m.contains("more than the limit of 20000000"), "{m}");
    assert_eq!(m, opts.check_sea_record(a.bridge()).unwrap_err().to_string());
}

#[test]
fn a_duration_past_the_step_limit_is_refused_naming_the_field() {
    let a = Analysis::paper_bridge().unwrap();
    let mut opts = TimeDomainOptions::default();
    opts.run.duration = 1e9;
    let e = refused(&a, &opts);
    assert!(matches!(&e, Error::Usage(m) if m.contains("`run.duration`") && m.contains("limit")), "{e}");
}

#[test]
fn a_bad_time_step_is_refused_before_the_reduced_model_is_built() {
    let a = Analysis::paper_bridge().unwrap();
    let mut opts = TimeDomainOptions::default();
    opts.run.dt = -0.01;
    let e = a.time_domain(&opts).err().expect("a negative time step was accepted");
    assert!(matches!(&e, Error::Usage(m) if m.contains("`run.dt`")), "{e}");
}

#[test]
fn a_record_too_wide_for_its_drag_strips_is_refused_naming_the_cells() {
    let overrides =
        ["pontoon_type.drag.distribution=\"strips\"".to_string(), "pontoon_type.drag.cells=[64, 64]".into()];
    let a = Analysis::open(&paper_model_path(), &overrides).unwrap();
    let opts = TimeDomainOptions::default();
    let e = refused(&a, &opts);
    assert!(e.is_user_error(), "{e}");
    let m = e.to_string();
    assert!(m.contains("pontoon_type.drag.cells") && m.contains("channels"), "{m}");
    // The CLI's message for the same model (tests/reliability/cli_inputs.rs) names the same field.
    assert_eq!(m, opts.check_sea_record(a.bridge()).unwrap_err().to_string());
}
