//! The calibration report: `report.json` (schema of issue 7 plus extra keys), `report.md`,
//! `errors.svg` and `calibrated.toml` (the input model with the chosen effects written in).
//!
//! This module holds the schema (the types serialised to `report.json`) and the writer; the
//! report is assembled from a calibration run in [`build`](fn@build) (module `build`), written as
//! Markdown in `markdown` ([`Report::markdown`], [`peaks_markdown`]), drawn in `figure`
//! ([`Report::errors_figure`]) and turned into a model file, with its database paths re-based,
//! in `toml` ([`calibrated_model`]); several finished runs are summarised from their
//! `report.json` in `summary` ([`summary()`], [`read_run`]); what the CLI prints after a run
//! is in `console` ([`Report::console_summary`]).

mod build;
mod console;
mod figure;
mod markdown;
mod summary;
mod toml;

pub use build::build;
pub use markdown::peaks_markdown;
pub use summary::{read_run, summary};
pub use toml::calibrated_model;

use super::Input;
use super::effects::Effect;
use super::groups::{self, ParameterGroups};
use super::measured::Observation;
use super::residual::{self, ErrorSummary, chi2_upper_tail};
use super::select::Selection;
use crate::error::{Error, Result};
use crate::report::output::write_text_atomic;
use crate::report::plot::{Figure, Legend, Panel, Series};
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Component, Path, PathBuf};

/// An accepted effect.
#[derive(Debug, Clone, Serialize)]
pub struct EffectReport {
    /// Unique effect name as in the candidate library (e.g. `girder_bending_stiffness`).
    pub name: String,
    /// One-line description of the effect from the library.
    pub description: String,
    /// Physical parameter values (a switch: `enabled`).
    pub parameters: BTreeMap<String, Value>,
    /// One-σ uncertainties of the parameters (posterior, inflated by the Birge factor).
    pub uncertainty: BTreeMap<String, f64>,
    /// Fraction of the nominal weighted residual sum of squares χ² removed when it was added.
    pub weighted_error_reduction: f64,
    /// Reduction of the weighted residual sum of squares χ² when it was added (after the joint refit).
    pub delta_chi2: f64,
    /// EBIC change on the fit model when it was added (negative: accepted by the criterion).
    pub delta_ebic: f64,
    /// EBIC change on the reporting model when it was added (the confirmation; `None` when the
    /// fit and reporting models are the same).
    pub delta_ebic_reporting: Option<f64>,
    /// Model-file overrides written into calibrated.toml.
    pub overrides: Vec<String>,
    /// Parameters that ended on a bound (no uncertainty is given for them).
    pub at_bound: Vec<String>,
    /// The other member when it was added as a pair (Δχ² and ΔEBIC are then the pair's).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub added_with: Vec<String>,
}

/// A rejected candidate.
#[derive(Debug, Clone, Serialize)]
pub struct RejectedReport {
    /// Effect name as in the candidate library.
    pub name: String,
    /// χ² reduction of its best fit on top of the final model (last round).
    pub best_fit_improvement: f64,
    /// The same as a fraction of the nominal χ².
    pub weighted_error_reduction: f64,
    /// Physical parameter values of its best fit or linearised optimum (a switch: `enabled`);
    /// empty when none was computed.
    pub parameters: BTreeMap<String, Value>,
    /// `fitted` (joint bounded least squares), `exact` (switch toggled), `one step` (evaluated at
    /// the linearised optimum or the best scan value) or `linearised` (from the nominal sensitivities).
    pub method: String,
    /// Why it was not accepted (no observation depends on it, not expressible in a model file, no
    /// χ² improvement, or an improvement too small for the criterion).
    pub reason: String,
}

/// One observation before and after.
#[derive(Debug, Clone, Serialize)]
pub struct ObservationReport {
    /// Observation kind: `std`, `rao`, `period` or `static`.
    pub kind: String,
    /// Test number, static load spec, or empty (decay periods).
    pub case: String,
    /// Response quantity name (std, rao, static; empty for periods).
    pub response: String,
    /// Position name (`Pos1`..`Pos5`, `End1`, `End2`).
    pub position: String,
    /// Mode label (period).
    pub label: String,
    /// Unit of `measured`, `uncertainty`, `before` and `after` (e.g. `s`, `m`, `deg/m`, `kN`).
    pub unit: String,
    /// Measured value, in `unit`.
    pub measured: f64,
    /// One-σ uncertainty of the measured value, in `unit`.
    pub uncertainty: f64,
    /// Nominal (uncalibrated) model value, in `unit`.
    pub before: f64,
    /// Calibrated model value, in `unit`.
    pub after: f64,
    /// Weighted residuals (see [`super::residual`]).
    pub r_before: f64,
    /// Weighted residual of the calibrated model.
    pub r_after: f64,
    /// Log errors ln(model/measured) (see [`super::residual::log_error`]).
    pub e_before: f64,
    /// Log error ln(model/measured) of the calibrated model.
    pub e_after: f64,
    /// `true` when held out of the fit (validation only).
    pub holdout: bool,
    /// File and line it was read from.
    pub source: String,
}

/// Correlation between two fitted parameters.
#[derive(Debug, Clone, Serialize)]
pub struct Correlation {
    /// First parameter, `effect.parameter`.
    pub a: String,
    /// Second parameter, `effect.parameter`.
    pub b: String,
    /// Correlation coefficient (for aliases: cosine of the sensitivity patterns), in \[-1, 1\].
    pub rho: f64,
}

/// Sensitivity of the calibration residuals to one candidate parameter at the nominal model.
#[derive(Debug, Clone, Serialize)]
pub struct SensitivityReport {
    /// Effect name.
    pub effect: String,
    /// Parameter name, or `switch` for a switch effect.
    pub parameter: String,
    /// Linearised Δχ² it could explain alone at the nominal model.
    pub explainable_delta_chi2: f64,
    /// Change of every calibration residual for one prior σ (switch: the toggle), in the order of
    /// the calibration observations in `observations`.
    pub per_prior_sigma: Vec<f64>,
}

/// One candidate in one selection round.
#[derive(Debug, Clone, Serialize)]
pub struct RoundEntryReport {
    /// Candidate effect name.
    pub effect: String,
    /// Δχ² predicted from the nominal sensitivities (linearised), relative to the round's starting model.
    pub predicted_delta_chi2: f64,
    /// Best Δχ² of the real evaluations (linearised optimum, scan values, toggle), if any were run.
    pub evaluated_delta_chi2: Option<f64>,
    /// Δχ² of the joint fit with the effects already chosen, if it was fitted.
    pub fitted_delta_chi2: Option<f64>,
    /// Physical parameter values of the best known point (a switch: `enabled`); empty when none.
    pub parameters: BTreeMap<String, Value>,
}

/// A selection round.
#[derive(Debug, Clone, Serialize)]
pub struct RoundReport {
    /// Weighted residual sum of squares χ² of the model at the start of the round.
    pub chi2_before: f64,
    /// Standing of every remaining candidate in this round.
    pub candidates: Vec<RoundEntryReport>,
    /// Name of the best candidate, `None` when no candidate improves χ².
    pub winner: Option<String>,
    /// EBIC change of the winner.
    pub delta_ebic: Option<f64>,
    /// Whether the winner was accepted by the criterion.
    pub accepted: bool,
    /// Pairs examined because no single candidate passed (empty otherwise).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pairs: Vec<PairReport>,
    /// Earlier effects the backward step removed after this round's acceptance, each with why.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub removed: Vec<String>,
}

/// A pair of candidates examined jointly in a round where no single one passed.
#[derive(Debug, Clone, Serialize)]
pub struct PairReport {
    /// The two effect names.
    pub effects: [String; 2],
    /// Best single Δχ² of each member in the round.
    pub singles: [f64; 2],
    /// Linearised Δχ² of the pair.
    pub predicted_delta_chi2: f64,
    /// Δχ² evaluated at the linearised optimum.
    pub evaluated_delta_chi2: Option<f64>,
    /// Δχ² of the joint fit with the effects already chosen.
    pub fitted_delta_chi2: Option<f64>,
    /// Criterion change of the fitted pair (two effects' penalty).
    pub delta_ebic: Option<f64>,
    /// Whether the pair was accepted.
    pub accepted: bool,
}

/// Error summary of another model (comparison run or reference values).
#[derive(Debug, Clone, Serialize)]
pub struct ComparisonReport {
    /// Name of the comparison run or reference set.
    pub name: String,
    /// Model-file overrides of the comparison run (empty for references).
    pub overrides: Vec<String>,
    /// Error summary over the calibration observations.
    pub calibration: ErrorSummary,
    /// Error summary over the held-out observations.
    pub holdout: ErrorSummary,
    /// Model values (NaN where the reference has none), observation order.
    pub values: Vec<f64>,
}

/// Run information.
#[derive(Debug, Clone, Serialize)]
pub struct RunInfo {
    /// Model file path (relative to the current directory when below it).
    pub model: String,
    /// The user's own overrides (`--set`), applied before any effect.
    pub model_overrides: Vec<String>,
    /// Measured files read.
    pub measured: Vec<String>,
    /// Analysis-setting overrides used while fitting (e.g. `analysis.n_omega=120`).
    pub fit_grid: Vec<String>,
    /// Names of all candidate effects considered.
    pub candidates: Vec<String>,
    /// Number of model analyses run during selection and fitting.
    pub analyses_run_while_fitting: usize,
    /// Wall-clock time of the calibration, in s.
    pub seconds: f64,
}

/// The whole report.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Accepted effects, in the order they were added.
    pub effects: Vec<EffectReport>,
    /// Candidates that were not accepted.
    pub rejected: Vec<RejectedReport>,
    /// Error summary of the nominal model over the calibration observations.
    pub error_before: ErrorSummary,
    /// Error summary of the calibrated model over the calibration observations.
    pub error_after: ErrorSummary,
    /// Error summary of the nominal model over the held-out observations.
    pub holdout_before: ErrorSummary,
    /// Error summary of the calibrated model over the held-out observations.
    pub holdout_after: ErrorSummary,
    /// Every observation with its model values before and after, in input order.
    pub observations: Vec<ObservationReport>,
    /// Text of the selection criterion (extended BIC) used.
    pub criterion: String,
    /// Description of the held-out selection (`--holdout`).
    pub holdout: String,
    /// The calibrated model still leaves residuals the stated uncertainties cannot explain
    /// (χ² p-value < 1 %).
    pub residual_remains: bool,
    /// Upper-tail χ² probability of the calibrated model's χ² for n − K degrees of freedom.
    pub chi2_p_value: f64,
    /// One-paragraph verdict on whether the residual is explained.
    pub verdict: String,
    /// Birge factor sqrt(χ²/(n − K)), at least 1, by which parameter uncertainties are inflated.
    pub birge_factor: f64,
    /// Posterior correlations between all pairs of fitted parameters.
    pub correlations: Vec<Correlation>,
    /// Candidate parameters whose sensitivity patterns are nearly parallel (|cos| ≥ 0.9): the
    /// data cannot tell them apart.
    pub aliases: Vec<Correlation>,
    /// Sensitivities of the calibration residuals to every candidate parameter at the nominal model.
    pub sensitivity: Vec<SensitivityReport>,
    /// Per-group estimates of the fitted (and best rejected) parameters and the conflicts
    /// between groups ([`super::groups`]).
    pub group_fits: Vec<ParameterGroups>,
    /// Periods read from peaks: the nominal model's reading and the identification uncertainty.
    pub peak_periods: Vec<super::peaks::PeakReport>,
    /// Log of the selection rounds.
    pub rounds: Vec<RoundReport>,
    /// Error summaries of the comparison runs.
    pub comparisons: Vec<ComparisonReport>,
    /// Error summaries of the reference values (e.g. published model results).
    pub references: Vec<ComparisonReport>,
    /// All overrides of the accepted effects, as written into calibrated.toml.
    pub calibrated_overrides: Vec<String>,
    /// Notes from the analyses and the selection (warnings, fallbacks).
    pub notes: Vec<String>,
    /// Run information.
    pub run: RunInfo,
    /// The pontoon layout found (or the rejected candidate's best), with its mass balance, when
    /// `pontoon_layout` was a candidate ([`crate::calibrate::layout::report_section`]).
    pub layout: Option<crate::calibrate::layout::LayoutReport>,
}

/// Everything [`build`] needs.
pub struct Context<'a> {
    /// The calibration input (model, observations, settings).
    pub input: &'a Input,
    /// The candidate effects.
    pub effects: &'a [Effect],
    /// Outcome of tracing and selection.
    pub selection: &'a Selection,
    /// Held-out mask, observation order (`true`: held out).
    pub holdout: &'a [bool],
    /// Description of the held-out selection.
    pub holdout_text: String,
    /// Nominal model values, observation order, in each observation's unit.
    pub before: &'a [f64],
    /// Calibrated model values, observation order, in each observation's unit.
    pub after: &'a [f64],
    /// Comparison runs: name, overrides and model values (observation order).
    pub comparisons: &'a [(String, Vec<String>, Vec<f64>)],
    /// Notes to carry into the report.
    pub notes: Vec<String>,
    /// Number of model analyses run while fitting.
    pub fit_runs: usize,
    /// Wall-clock time of the calibration, in s.
    pub seconds: f64,
    /// Periods read from peaks with their derived identification uncertainty.
    pub peaks: Vec<super::peaks::PeakReport>,
}

fn param_map(e: &Effect, p: &[f64]) -> BTreeMap<String, Value> {
    match e.switch_state() {
        Some(on) => BTreeMap::from([("enabled".to_string(), Value::Bool(on))]),
        None => e.params.iter().zip(p).map(|(d, v)| (d.name.clone(), serde_json::json!(v))).collect(),
    }
}

fn param_name(e: &Effect, p: Option<usize>) -> String {
    p.map_or("switch".into(), |i| e.params[i].name.clone())
}

impl Report {
    /// Writes report.json, report.md, errors.svg and calibrated.toml into `dir`.
    pub fn write(&self, dir: &Path, input: &Input) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let json =
            serde_json::to_string_pretty(self).map_err(|e| Error::Numerical(format!("serialising the report: {e}")))?;
        write_text_atomic(&dir.join("report.json"), &json)?;
        write_text_atomic(&dir.join("report.md"), &self.markdown("Calibration report"))?;
        self.errors_figure().write_svg(&dir.join("errors.svg"))?;
        let toml = calibrated_model(input, &self.calibrated_overrides, dir, &self.toml_header())?;
        write_text_atomic(&dir.join("calibrated.toml"), &toml)
    }
}

fn hold_mark(o: &ObservationReport) -> &'static str {
    if o.holdout { "\\*" } else { "" }
}

fn short_id(o: &ObservationReport) -> String {
    match o.kind.as_str() {
        "period" => format!("T {}", o.label),
        "static" => format!("{} {} {}", o.case, o.response, o.position),
        _ => format!("{} {} {}", o.case, o.response, o.position),
    }
}

/// `name = value ± σ`, or `name = value (at its bound)`.
fn param_text(e: &EffectReport, k: &str, v: &Value) -> String {
    let tail = match e.uncertainty.get(k) {
        Some(u) => format!(" ± {}", sig(*u)),
        None if e.at_bound.iter().any(|b| b == k) => " (at its bound)".to_string(),
        None => String::new(),
    };
    format!("{k} = {}{tail}", fmt_value(v))
}

fn fmt_value(v: &Value) -> String {
    match v {
        Value::Number(n) => n.as_f64().map_or(n.to_string(), sig),
        other => other.to_string(),
    }
}

/// Four significant digits.
fn sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let e = v.abs().log10().floor() as i32;
    if (-3..5).contains(&e) { format!("{:.*}", (3 - e).max(0) as usize, v) } else { format!("{v:.3e}") }
}

fn fmt3(v: f64) -> String {
    if v.is_finite() { format!("{v:.3}") } else { "–".into() }
}

/// A path relative to the current directory when it lies below it.
fn display_path(p: &Path) -> String {
    let cwd = std::env::current_dir().unwrap_or_default();
    p.strip_prefix(&cwd).unwrap_or(p).display().to_string()
}
