//! `Analysis::time_domain` refuses an oversized sea-state wave record up front, before it builds
//! the reduced model, with the same input error as `floatbridge time --case` (both go through
//! `TimeDomainOptions::check_sea_record`).

use floatbridge::Error;
use floatbridge::analysis::{Analysis, TimeDomainOptions, paper_model_path};

/// The error of `Analysis::time_domain`; panics if the model was built.
fn refused(a: &Analysis, opts: &TimeDomainOptions) -> Error {
    match a.time_domain(opts) {
        Ok(_) => panic!("the oversized record was accepted and the reduced model built"),
        Err(e) => e,
    }
}

#[test]
fn an_oversized_duration_is_refused_before_the_reduced_model_is_built() {
    let a = Analysis::paper_bridge().unwrap();
    let mut opts = TimeDomainOptions::default();
    opts.run.duration = 1e9;
    let e = refused(&a, &opts);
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
