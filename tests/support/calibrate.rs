//! Helpers shared by the calibrate_* tests (included with `#[path]`; no tests of its own).

use floatbridge::calibrate::convert::{default_uncertainty, synthesize};
use floatbridge::calibrate::{self, Filter, Input, Kind, Observation, Report, Setup};
use floatbridge::frequency::response::Quantity;
use floatbridge::waves::SeaStates;
use std::path::PathBuf;

pub fn model_path() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/bridge.toml"))
}

/// The default model with `overrides` (a coarse frequency grid keeps the tests fast; data and
/// model use the same grid, so it does not bias the identification).
pub fn setup(overrides: &[&str]) -> Setup {
    let seastates =
        SeaStates::load(concat!(env!("CARGO_MANIFEST_DIR"), "/inputs/seastates.toml")).expect("sea states load");
    Setup {
        model_path: model_path(),
        overrides: overrides.iter().map(|s| s.to_string()).collect(),
        seastates,
        n_modes: 10,
    }
}

fn blank(
    kind: Kind,
    case: &str,
    response: Option<&str>,
    position: &str,
    label: &str,
    direction: Option<f64>,
) -> Observation {
    Observation {
        kind,
        case: case.into(),
        response: response.map(|r| Quantity::parse(r).expect("known response")),
        position: position.into(),
        label: label.into(),
        direction_deg: direction,
        period_s: None,
        value: 1.0,
        uncertainty: 1.0,
        unit: String::new(),
        source: "synthetic".into(),
    }
}

/// Std observations of test `case` at declared direction `dir` for (response, position) pairs.
pub fn stds(case: &str, dir: f64, list: &[(&str, &str)]) -> Vec<Observation> {
    list.iter().map(|(r, p)| blank(Kind::Std, case, Some(r), p, "", Some(dir))).collect()
}

/// Period observations: (label, decay test?).
pub fn periods(list: &[(&str, bool)]) -> Vec<Observation> {
    list.iter().map(|(l, decay)| blank(Kind::Period, if *decay { "" } else { "532" }, None, "", l, None)).collect()
}

/// Static observations: (load spec, response, position).
pub fn statics(list: &[(&str, &str, &str)]) -> Vec<Observation> {
    list.iter().map(|(c, r, p)| blank(Kind::Static, c, Some(r), p, "", None)).collect()
}

/// The paper's response set for one test (Table 6 subset).
pub const TABLE6: [(&str, &str); 17] = [
    ("YG", "Pos1"),
    ("YG", "Pos3"),
    ("YG", "Pos5"),
    ("ZG", "Pos1"),
    ("ZG", "Pos3"),
    ("ZG", "Pos5"),
    ("RXG", "Pos1"),
    ("RXG", "Pos5"),
    ("MZG", "Pos1"),
    ("MZG", "Pos3"),
    ("MZG", "Pos5"),
    ("MYG", "Pos1"),
    ("MYG", "Pos5"),
    ("QYG", "Pos1"),
    ("QYG", "Pos5"),
    ("QYG", "End1"),
    ("QYG", "End2"),
];

/// "Measured" data of `template` from the model variant `variant`, noise at the stated accuracy.
pub fn measured(setup: &Setup, template: &[Observation], variant: &[&str], seed: u64) -> Vec<Observation> {
    measured_with(setup, template, variant, seed, &default_uncertainty)
}

/// A calibration input on the setup's own grid with the given candidates and holdout.
pub fn input(setup: Setup, obs: Vec<Observation>, effects: &[&str], holdout: &[&str]) -> Input {
    let mut i = Input::new(setup, obs, None);
    i.report_grid = None;
    i.effects = effects.iter().map(|s| s.to_string()).collect();
    i.holdout = holdout.iter().map(|h| Filter::parse(h).expect("filter")).collect();
    i
}

pub fn run(input: &Input) -> Report {
    calibrate::calibrate(input).expect("calibration runs")
}

/// The value and uncertainty of a found effect's parameter.
pub fn found(report: &Report, effect: &str, param: &str) -> (f64, f64) {
    let e = report.effects.iter().find(|e| e.name == effect).unwrap_or_else(|| {
        panic!("{effect} not found; effects: {:?}", report.effects.iter().map(|e| &e.name).collect::<Vec<_>>())
    });
    let v = e.parameters[param].as_f64().expect("numeric parameter");
    (v, e.uncertainty.get(param).copied().unwrap_or(f64::NAN))
}

/// One line for a test's log: effects found, χ² before → after, held-out rms log error.
pub fn summary(r: &Report) -> String {
    format!(
        "effects {:?}; χ² {:.1} -> {:.1} (n = {}); held out rms {:.4} -> {:.4}",
        names(r),
        r.error_before.chi2,
        r.error_after.chi2,
        r.error_before.n,
        r.holdout_before.rms_log,
        r.holdout_after.rms_log
    )
}

/// The found effects explain the data: the calibration χ² falls to the noise's level (below 2n)
/// and below `chi2_fraction` of its nominal value, the held-out rms log error below
/// `holdout_fraction` of its nominal value, and no residual remains.
pub fn assert_explained(r: &Report, chi2_fraction: f64, holdout_fraction: f64) {
    let (before, after) = (&r.error_before, &r.error_after);
    assert!(after.chi2 < 2.0 * after.n as f64, "χ² {} for n = {}", after.chi2, after.n);
    assert!(after.chi2 < chi2_fraction * before.chi2, "χ² {} -> {}", before.chi2, after.chi2);
    assert!(
        r.holdout_after.rms_log < holdout_fraction * r.holdout_before.rms_log,
        "held out {:?} -> {:?}",
        r.holdout_before,
        r.holdout_after
    );
    assert!(!r.residual_remains, "{}", r.verdict);
}

pub fn names(report: &Report) -> Vec<String> {
    report.effects.iter().map(|e| e.name.clone()).collect()
}

/// As [`measured`] with the uncertainty `unc(observation, exact value)`.
pub fn measured_with(
    setup: &Setup,
    template: &[Observation],
    variant: &[&str],
    seed: u64,
    unc: &dyn Fn(&Observation, f64) -> f64,
) -> Vec<Observation> {
    let v: Vec<String> = variant.iter().map(|s| s.to_string()).collect();
    synthesize(setup, template, &v, seed, unc).expect("synthetic data")
}

/// As [`measured`] with the default uncertainties multiplied by `scale`.
pub fn measured_scaled(
    setup: &Setup,
    template: &[Observation],
    variant: &[&str],
    seed: u64,
    scale: f64,
) -> Vec<Observation> {
    measured_with(setup, template, variant, seed, &|o, x| scale * default_uncertainty(o, x))
}

/// As [`measured`] with the periods' uncertainty `period_fraction` of their value (the stds keep
/// the default).
pub fn measured_period_sigma(
    setup: &Setup,
    template: &[Observation],
    variant: &[&str],
    seed: u64,
    period_fraction: f64,
) -> Vec<Observation> {
    measured_with(setup, template, variant, seed, &|o, x| match o.kind {
        Kind::Period => period_fraction * x,
        _ => default_uncertainty(o, x),
    })
}
