//! The calibration report: `report.json` (schema of issue 7 plus extra keys), `report.md`,
//! `errors.svg` and `calibrated.toml` (the input model with the chosen effects written in).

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
    /// `pontoon_layout` was a candidate ([`super::layout::report_section`]).
    pub layout: Option<super::layout::LayoutReport>,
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

/// Assembles the report.
pub fn build(c: &Context) -> Result<Report> {
    let obs = &c.input.observations;
    let sel = c.selection;
    let cal: Vec<bool> = c.holdout.iter().map(|h| !h).collect();
    let chi2_nom = sel.nominal.chi2().max(1e-300);
    let mut effects = Vec::new();
    for ch in &sel.chosen {
        let e = &c.effects[ch.effect];
        let p = sel.state[ch.effect].clone().unwrap_or_default();
        let mut unc = BTreeMap::new();
        let mut at_bound = Vec::new();
        for (k, par) in e.params.iter().enumerate() {
            let (lo, hi) = par.internal_bounds();
            let xk = par.transform.to_internal(p[k]);
            if (xk - lo).abs() < 1e-9 * (1.0 + lo.abs()) || (xk - hi).abs() < 1e-9 * (1.0 + hi.abs()) {
                at_bound.push(par.name.clone());
                continue;
            }
            let idx = sel.free.iter().position(|f| f.effect == ch.effect && f.param == k);
            if let (Some(i), Some(cov)) = (idx, &sel.covariance) {
                let x = par.transform.to_internal(p[k]);
                unc.insert(par.name.clone(), cov[(i, i)].max(0.0).sqrt() * par.transform.derivative(x).abs());
            }
        }
        effects.push(EffectReport {
            name: e.name.clone(),
            description: e.description.clone(),
            parameters: param_map(e, &p),
            uncertainty: unc,
            weighted_error_reduction: ch.delta_chi2 / chi2_nom,
            delta_chi2: ch.delta_chi2,
            delta_ebic: ch.delta_ebic,
            delta_ebic_reporting: ch.confirmed_delta_ebic,
            overrides: e.overrides(&p),
            at_bound,
        });
    }
    let rejected = sel
        .rejected
        .iter()
        .map(|r| {
            let e = &c.effects[r.effect];
            RejectedReport {
                name: e.name.clone(),
                best_fit_improvement: r.delta_chi2,
                weighted_error_reduction: r.delta_chi2 / chi2_nom,
                parameters: if r.params.is_empty() && !e.is_switch() {
                    BTreeMap::new()
                } else {
                    param_map(e, &r.params)
                },
                method: r.method.into(),
                reason: r.reason.clone(),
            }
        })
        .collect();
    let observations: Vec<ObservationReport> = obs
        .iter()
        .enumerate()
        .map(|(i, o)| ObservationReport {
            kind: o.kind.name().into(),
            case: o.case.clone(),
            response: o.response.map_or(String::new(), |q| q.name().into()),
            position: o.position.clone(),
            label: o.label.clone(),
            unit: o.unit.clone(),
            measured: o.value,
            uncertainty: o.uncertainty,
            before: c.before[i],
            after: c.after[i],
            r_before: residual::weighted(o, c.before[i]),
            r_after: residual::weighted(o, c.after[i]),
            e_before: residual::log_error(o, c.before[i]),
            e_after: residual::log_error(o, c.after[i]),
            holdout: c.holdout[i],
            source: o.source.clone(),
        })
        .collect();
    let error_before = ErrorSummary::of(obs, c.before, &cal);
    let error_after = ErrorSummary::of(obs, c.after, &cal);
    let k: usize = sel.chosen.iter().map(|ch| c.effects[ch.effect].dof()).sum();
    let dof = error_after.n.saturating_sub(k).max(1);
    let p_value = chi2_upper_tail(error_after.chi2, dof);
    let residual_remains = p_value < 0.01;
    let verdict = verdict(c, &error_after, p_value, residual_remains, dof);
    let mut correlations = Vec::new();
    if let Some(cov) = &sel.covariance {
        let name = |i: usize| {
            format!(
                "{}.{}",
                c.effects[sel.free[i].effect].name, c.effects[sel.free[i].effect].params[sel.free[i].param].name
            )
        };
        for i in 0..sel.free.len() {
            for j in i + 1..sel.free.len() {
                let rho = cov[(i, j)] / (cov[(i, i)] * cov[(j, j)]).sqrt();
                correlations.push(Correlation { a: name(i), b: name(j), rho });
            }
        }
    }
    let sname = |i: usize| {
        let s = &sel.sensitivity[i];
        format!("{}.{}", c.effects[s.effect].name, param_name(&c.effects[s.effect], s.param))
    };
    let aliases = sel.aliases.iter().map(|(a, b, r)| Correlation { a: sname(*a), b: sname(*b), rho: *r }).collect();
    let r0 = &sel.nominal.r;
    let sensitivity = sel
        .sensitivity
        .iter()
        .map(|s| {
            let e = &c.effects[s.effect];
            let explain = if s.param.is_none() {
                r0.iter().map(|a| a * a).sum::<f64>()
                    - r0.iter().zip(&s.column).map(|(a, d)| (a + d).powi(2)).sum::<f64>()
            } else {
                let num: f64 = r0.iter().zip(&s.column).map(|(a, d)| a * d).sum();
                let den: f64 = s.column.iter().map(|d| d * d).sum::<f64>()
                    + s.param.map_or(0.0, |p| 1.0 / e.params[p].prior_sigma.powi(2));
                if den > 0.0 { num * num / den } else { 0.0 }
            };
            SensitivityReport {
                effect: e.name.clone(),
                parameter: param_name(e, s.param),
                explainable_delta_chi2: explain,
                per_prior_sigma: s.per_prior_sigma.clone(),
            }
        })
        .collect();
    let rounds = sel
        .rounds
        .iter()
        .map(|r| RoundReport {
            chi2_before: r.chi2_before,
            candidates: r
                .entries
                .iter()
                .map(|en| RoundEntryReport {
                    effect: c.effects[en.effect].name.clone(),
                    predicted_delta_chi2: en.predicted,
                    evaluated_delta_chi2: en.evaluated,
                    fitted_delta_chi2: en.fitted,
                    parameters: if en.params.is_empty() && !c.effects[en.effect].is_switch() {
                        BTreeMap::new()
                    } else {
                        param_map(&c.effects[en.effect], &en.params)
                    },
                })
                .collect(),
            winner: r.winner.map(|w| c.effects[w.0].name.clone()),
            delta_ebic: r.winner.map(|w| w.1),
            accepted: r.winner.is_some_and(|w| w.2),
        })
        .collect();
    let comparisons = c
        .comparisons
        .iter()
        .map(|(name, ov, vals)| ComparisonReport {
            name: name.clone(),
            overrides: ov.clone(),
            calibration: ErrorSummary::of(obs, vals, &cal),
            holdout: ErrorSummary::of(obs, vals, c.holdout),
            values: vals.clone(),
        })
        .collect();
    let references = c
        .input
        .references
        .iter()
        .map(|(name, refs)| {
            let vals: Vec<f64> =
                obs.iter().map(|o| refs.iter().find(|r| same_observable(o, r)).map_or(f64::NAN, |r| r.value)).collect();
            let have: Vec<bool> = vals.iter().map(|v| v.is_finite()).collect();
            let m_cal: Vec<bool> = cal.iter().zip(&have).map(|(a, b)| *a && *b).collect();
            let m_hold: Vec<bool> = c.holdout.iter().zip(&have).map(|(a, b)| *a && *b).collect();
            ComparisonReport {
                name: name.clone(),
                overrides: Vec::new(),
                calibration: ErrorSummary::of(obs, &vals, &m_cal),
                holdout: ErrorSummary::of(obs, &vals, &m_hold),
                values: vals,
            }
        })
        .collect();
    let calibrated_overrides = effects.iter().flat_map(|e| e.overrides.clone()).collect();
    let run = RunInfo {
        model: display_path(&c.input.setup.model_path),
        model_overrides: c.input.setup.overrides.clone(),
        measured: c.input.sources.clone(),
        fit_grid: c.input.fit_grid.overrides.clone(),
        candidates: c.effects.iter().map(|e| e.name.clone()).collect(),
        analyses_run_while_fitting: c.fit_runs,
        seconds: c.seconds,
    };
    Ok(Report {
        effects,
        rejected,
        error_before,
        error_after,
        holdout_before: ErrorSummary::of(obs, c.before, c.holdout),
        holdout_after: ErrorSummary::of(obs, c.after, c.holdout),
        observations,
        criterion: if c.input.select.overdispersion {
            "extended BIC (Chen & Chen 2008, gamma = 1), EBIC = chi2 + K ln n + 2 ln C(p, m), with chi2 changes divided by the overdispersion c = max(1, chi2/(n - K)) of the larger model; an effect is added only if it lowers it".into()
        } else {
            "extended BIC (Chen & Chen 2008, gamma = 1), EBIC = chi2 + K ln n + 2 ln C(p, m); an effect is added only if it lowers it".into()
        },
        holdout: c.holdout_text.clone(),
        residual_remains,
        chi2_p_value: p_value,
        verdict,
        birge_factor: sel.birge,
        correlations,
        aliases,
        sensitivity,
        group_fits: groups::analyse(c.effects, obs, &cal, sel),
        peak_periods: c.peaks.clone(),
        rounds,
        comparisons,
        references,
        calibrated_overrides,
        notes: c.notes.clone(),
        run,
        layout: super::layout::report_section(c)?,
    })
}

/// Two observations of the same quantity (for reference values).
fn same_observable(a: &Observation, b: &Observation) -> bool {
    a.kind == b.kind
        && a.case == b.case
        && a.response == b.response
        && a.position == b.position
        && a.label == b.label
        && a.period_s == b.period_s
}

fn verdict(c: &Context, after: &ErrorSummary, p: f64, remains: bool, dof: usize) -> String {
    if !remains {
        return format!(
            "The calibration observations are explained within their uncertainties after calibration (χ² = {:.1} for {} degrees of freedom, p = {:.2}).",
            after.chi2, dof, p
        );
    }
    let mut worst: Vec<(f64, usize)> = c
        .input
        .observations
        .iter()
        .enumerate()
        .filter(|(i, _)| !c.holdout[*i])
        .map(|(i, o)| (residual::weighted(o, c.after[i]), i))
        .collect();
    worst.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
    let list: Vec<String> =
        worst.iter().take(5).map(|(r, i)| format!("{} (r = {:+.1})", c.input.observations[*i].id(), r)).collect();
    format!(
        "The residual remains: after calibration χ² = {:.1} for {} degrees of freedom (p = {:.1e}); the effects of the library do not explain the data within their stated uncertainties, so the parameter uncertainties are inflated by the Birge factor {:.2} and the fitted values are effective, not proven. Largest remaining residuals: {}.",
        after.chi2,
        dof,
        p,
        c.selection.birge,
        list.join(", ")
    )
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

    fn toml_header(&self) -> String {
        let mut h = String::from(
            "# Calibrated model written by `floatbridge calibrate`: the input model with the chosen effects\n",
        );
        let _ = writeln!(
            h,
            "# written in (and hydrodynamic database paths re-based to this directory). Input: {}",
            self.run.model
        );
        for e in &self.effects {
            let p: Vec<String> = e.parameters.iter().map(|(k, v)| param_text(e, k, v)).collect();
            let _ = writeln!(h, "# effect {}: {} -> {}", e.name, p.join(", "), e.overrides.join("; "));
        }
        if self.effects.is_empty() {
            h.push_str("# No effect was added: the model is the input model.\n");
        }
        h
    }

    /// Grouped bar chart of the log errors before/after, calibration and held-out observations.
    pub fn errors_figure(&self) -> Figure {
        let mut fig = Figure::new("Log error ln(model/measured) per observation, before and after calibration", 2, 1);
        let n_max = self.observations.len().max(1);
        fig.panel_size = ((20 * n_max as u32).clamp(640, 2400), 340);
        fig.legend = Legend::Shared;
        for (row, hold) in [false, true].into_iter().enumerate() {
            let sel: Vec<&ObservationReport> = self.observations.iter().filter(|o| o.holdout == hold).collect();
            let cats: Vec<String> = sel.iter().map(|o| short_id(o)).collect();
            let b: Vec<f64> = sel.iter().map(|o| o.e_before).collect();
            let a: Vec<f64> = sel.iter().map(|o| o.e_after).collect();
            let title =
                if hold { format!("held out ({})", self.holdout) } else { "calibration observations".to_string() };
            fig.panels[row] = Panel::bars(title, cats, "ln(model/measured)")
                .with_series(Series::bars("before", &b).with_color(0))
                .with_series(Series::bars("after", &a).with_color(1));
        }
        fig
    }

    /// The report as Markdown with the given title.
    pub fn markdown(&self, title: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# {title}\n");
        let _ = writeln!(
            s,
            "Model `{}`{}; measured data: {}.",
            self.run.model,
            if self.run.model_overrides.is_empty() {
                String::new()
            } else {
                format!(" with {}", self.run.model_overrides.join(", "))
            },
            self.run.measured.join(", ")
        );
        let _ = writeln!(
            s,
            "Held out: {}. Criterion: {}. Fit grid overrides: {}. {} analyses while fitting, {:.0} s.\n",
            self.holdout,
            self.criterion,
            if self.run.fit_grid.is_empty() { "none".into() } else { self.run.fit_grid.join(", ") },
            self.run.analyses_run_while_fitting,
            self.run.seconds
        );
        self.md_summary(&mut s);
        let _ = writeln!(s, "**Verdict.** {}\n", self.verdict);
        self.md_effects(&mut s);
        if let Some(l) = &self.layout {
            s.push_str(&l.markdown());
        }
        self.md_rejected(&mut s);
        self.md_groups(&mut s);
        self.md_peaks(&mut s);
        self.md_tables(&mut s);
        self.md_trace(&mut s);
        self.md_rounds(&mut s);
        self.md_sensitivity(&mut s);
        if !self.notes.is_empty() {
            let _ = writeln!(s, "## Notes\n");
            for n in &self.notes {
                let _ = writeln!(s, "- {n}");
            }
            s.push('\n');
        }
        s
    }

    fn md_summary(&self, s: &mut String) {
        let _ = writeln!(s, "## Error before and after\n");
        let _ = writeln!(
            s,
            "Log error e = ln(model/measured) (with the instrument floor for shear and rotation, see the residual definition); χ² = Σ r², r = e/(σ/measured).\n"
        );
        let _ = writeln!(s, "| model | observations | n | rms e | median abs e | within 10 % | χ²/n |");
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        let row = |s: &mut String, name: &str, set: &str, e: &ErrorSummary| {
            if e.n > 0 {
                let _ = writeln!(
                    s,
                    "| {name} | {set} | {} | {:.3} | {:.3} | {:.0} % | {:.2} |",
                    e.n,
                    e.rms_log,
                    e.median_abs_log,
                    100.0 * e.within_10pct,
                    e.chi2 / e.n as f64
                );
            }
        };
        row(s, "nominal (before)", "calibration", &self.error_before);
        row(s, "calibrated (after)", "calibration", &self.error_after);
        row(s, "nominal (before)", "held out", &self.holdout_before);
        row(s, "calibrated (after)", "held out", &self.holdout_after);
        for c in self.comparisons.iter().chain(&self.references) {
            row(s, &c.name, "calibration", &c.calibration);
            row(s, &c.name, "held out", &c.holdout);
        }
        for c in &self.comparisons {
            let _ = writeln!(s, "\n`{}`: {}", c.name, c.overrides.join("; "));
        }
        s.push('\n');
    }

    fn md_effects(&self, s: &mut String) {
        let _ = writeln!(s, "## Effects found\n");
        if self.effects.is_empty() {
            let _ = writeln!(s, "None: no candidate lowered the criterion.\n");
            return;
        }
        let _ = writeln!(
            s,
            "| effect | parameters (± 1σ) | Δχ² | share of nominal χ² | ΔEBIC (fit model) | ΔEBIC (reporting model) | overrides |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for e in &self.effects {
            let p: Vec<String> = e.parameters.iter().map(|(k, v)| param_text(e, k, v)).collect();
            let _ = writeln!(
                s,
                "| {} | {} | {:.1} | {:.1} % | {:.1} | {} | `{}` |",
                e.name,
                p.join(", "),
                e.delta_chi2,
                100.0 * e.weighted_error_reduction,
                e.delta_ebic,
                e.delta_ebic_reporting.map_or("–".to_string(), |d| format!("{d:.1}")),
                e.overrides.join("; ")
            );
        }
        let bound: Vec<String> =
            self.effects.iter().flat_map(|e| e.at_bound.iter().map(move |k| format!("{}.{k}", e.name))).collect();
        if !bound.is_empty() {
            let _ = writeln!(
                s,
                "\nAt a bound (no uncertainty given; the data want more than the bound allows): {}.",
                bound.join(", ")
            );
        }
        let _ = writeln!(
            s,
            "\nUncertainties: posterior (J^T W J + prior)^-1 at the optimum, times the Birge factor {:.2}.",
            self.birge_factor
        );
        let strong: Vec<&Correlation> = self.correlations.iter().filter(|c| c.rho.abs() > 0.5).collect();
        if !self.correlations.is_empty() {
            let _ = writeln!(
                s,
                "Parameter correlations: {}.",
                self.correlations
                    .iter()
                    .map(|c| format!("{} / {}: {:+.2}", c.a, c.b, c.rho))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        if !strong.is_empty() {
            let _ = writeln!(s, "Strongly correlated (|ρ| > 0.5): the data separate these effects poorly.");
        }
        s.push('\n');
    }

    fn md_peaks(&self, s: &mut String) {
        s.push_str(&peaks_markdown(&self.peak_periods));
    }

    fn md_groups(&self, s: &mut String) {
        if self.group_fits.is_empty() {
            return;
        }
        let _ = writeln!(s, "## Do the groups of observations agree?\n");
        let _ = writeln!(
            s,
            "Each group of calibration observations alone (linearised at the joint optimum, the other parameters held; rejected candidates at the nominal model), ± 1σ inflated by the group's own Birge factor. A group conflicts when it differs from the weighted mean of the rest of its partition by more than {} combined σ.\n",
            groups::CONFLICT_Z
        );
        let conflicts: Vec<String> = self
            .group_fits
            .iter()
            .flat_map(|p| {
                p.conflicts.iter().map(move |c| {
                    format!(
                        "**{}.{}** ({}): `{}` wants {} ± {}, the rest of the {} partition ({}) {} ± {} (z = {:.1})",
                        p.effect,
                        p.parameter,
                        p.status,
                        c.group,
                        fmt3(c.value),
                        sig(c.sigma),
                        c.partition,
                        c.others,
                        fmt3(c.others_value),
                        sig(c.others_sigma),
                        c.z
                    )
                })
            })
            .collect();
        if conflicts.is_empty() {
            let _ = writeln!(s, "No conflict: every group's estimate agrees with the rest of its partition.\n");
        } else {
            let _ = writeln!(s, "The data disagree:\n");
            for c in &conflicts {
                let _ = writeln!(s, "- {c}");
            }
            s.push('\n');
        }
        let _ = writeln!(s, "| parameter | status | joint | per group (n): value ± 1σ |");
        let _ = writeln!(s, "|---|---|---|---|");
        for p in &self.group_fits {
            let g: Vec<String> = p
                .estimates
                .iter()
                .map(|e| format!("{} ({}): {} ± {}", e.group, e.n, fmt3(e.value), sig(e.sigma)))
                .collect();
            let _ =
                writeln!(s, "| {}.{} | {} | {} | {} |", p.effect, p.parameter, p.status, fmt3(p.joint), g.join("; "));
        }
        s.push('\n');
    }

    fn md_rejected(&self, s: &mut String) {
        let _ = writeln!(s, "## Rejected effects\n");
        let _ = writeln!(s, "| effect | best-fit Δχ² | share | best parameters | how | reason |");
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for r in &self.rejected {
            let p: Vec<String> = r.parameters.iter().map(|(k, v)| format!("{k} = {}", fmt_value(v))).collect();
            let _ = writeln!(
                s,
                "| {} | {:.2} | {:.1} % | {} | {} | {} |",
                r.name,
                r.best_fit_improvement,
                100.0 * r.weighted_error_reduction,
                p.join(", "),
                r.method,
                r.reason
            );
        }
        if !self.aliases.is_empty() {
            let more = if self.aliases.len() > 8 {
                format!(" and {} more pairs (report.json)", self.aliases.len() - 8)
            } else {
                String::new()
            };
            let _ = writeln!(
                s,
                "\nEffects the data cannot tell apart at the nominal model (|cos| of their residual patterns ≥ 0.9): {}{more}.",
                self.aliases
                    .iter()
                    .take(8)
                    .map(|a| format!("{} ~ {} ({:+.3})", a.a, a.b, a.rho))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        s.push('\n');
    }

    fn md_tables(&self, s: &mut String) {
        let _ = writeln!(s, "## Residuals per response type and position\n");
        let periods: Vec<&ObservationReport> = self.observations.iter().filter(|o| o.kind == "period").collect();
        if !periods.is_empty() {
            let _ = writeln!(s, "Natural periods (model: damped pole period of the labelled mode).\n");
            let mut cols = vec!["measured [s]".to_string(), "before".into(), "after".into()];
            cols.extend(self.comparisons.iter().chain(&self.references).map(|c| c.name.clone()));
            let _ = writeln!(s, "| mode | source | {} | r before | r after |", cols.join(" | "));
            let _ = writeln!(s, "|---|---|{}---|---|", "---|".repeat(cols.len()));
            for o in periods {
                let i = self.index_of(o);
                let extra: Vec<String> =
                    self.comparisons.iter().chain(&self.references).map(|c| fmt3(c.values[i])).collect();
                let _ = writeln!(
                    s,
                    "| {}{} | {} | {} ± {} | {} | {} | {}{} {:+.1} | {:+.1} |",
                    o.label,
                    hold_mark(o),
                    if o.case.is_empty() { "decay".into() } else { format!("peak, test {}", o.case) },
                    fmt3(o.measured),
                    sig(o.uncertainty),
                    fmt3(o.before),
                    fmt3(o.after),
                    extra.join(" | "),
                    if extra.is_empty() { "" } else { " |" },
                    o.r_before,
                    o.r_after
                );
            }
            s.push('\n');
        }
        self.md_factor_table(s);
        let other: Vec<&ObservationReport> =
            self.observations.iter().filter(|o| o.kind == "rao" || o.kind == "static").collect();
        if !other.is_empty() {
            let _ = writeln!(s, "RAO and static observations.\n");
            let _ = writeln!(s, "| observation | measured | before | after | r before | r after |");
            let _ = writeln!(s, "|---|---|---|---|---|---|");
            for o in other {
                let _ = writeln!(
                    s,
                    "| {}{} | {} ± {} {} | {} | {} | {:+.1} | {:+.1} |",
                    short_id(o),
                    hold_mark(o),
                    sig(o.measured),
                    sig(o.uncertainty),
                    o.unit,
                    sig(o.before),
                    sig(o.after),
                    o.r_before,
                    o.r_after
                );
            }
            s.push('\n');
        }
    }

    fn index_of(&self, o: &ObservationReport) -> usize {
        self.observations.iter().position(|x| std::ptr::eq(x, o)).unwrap_or(0)
    }

    /// The paper's "factor" tables: model/measured per response and position, per test.
    fn md_factor_table(&self, s: &mut String) {
        let stds: Vec<&ObservationReport> = self.observations.iter().filter(|o| o.kind == "std").collect();
        if stds.is_empty() {
            return;
        }
        let mut cases: Vec<String> = stds.iter().map(|o| o.case.clone()).collect();
        cases.sort();
        cases.dedup();
        let mut rows: Vec<(String, String)> = Vec::new();
        for o in &stds {
            let k = (o.response.clone(), o.position.clone());
            if !rows.contains(&k) {
                rows.push(k);
            }
        }
        let _ = writeln!(
            s,
            "Standard deviations: factor model/measured, before → after (\\* held out). Average |r| per response type below.\n"
        );
        let _ = writeln!(
            s,
            "| response | position | {} |",
            cases.iter().map(|c| format!("test {c}")).collect::<Vec<_>>().join(" | ")
        );
        let _ = writeln!(s, "|---|---|{}", "---|".repeat(cases.len()));
        for (q, p) in &rows {
            let cells: Vec<String> = cases
                .iter()
                .map(|c| match stds.iter().find(|o| &o.case == c && &o.response == q && &o.position == p) {
                    Some(o) => format!("{:.2} → {:.2}{}", o.before / o.measured, o.after / o.measured, hold_mark(o)),
                    None => String::new(),
                })
                .collect();
            let _ = writeln!(s, "| {q} | {p} | {} |", cells.join(" | "));
        }
        let mut types: Vec<String> = stds.iter().map(|o| o.response.clone()).collect();
        types.sort();
        types.dedup();
        let _ = writeln!(
            s,
            "\n| response type | n | mean factor before | mean factor after | mean abs r before | mean abs r after |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for t in types {
            let v: Vec<&&ObservationReport> = stds.iter().filter(|o| o.response == t).collect();
            let n = v.len() as f64;
            let mean = |f: &dyn Fn(&ObservationReport) -> f64| v.iter().map(|o| f(o)).sum::<f64>() / n;
            let _ = writeln!(
                s,
                "| {t} | {} | {:.2} | {:.2} | {:.1} | {:.1} |",
                v.len(),
                mean(&|o| o.before / o.measured),
                mean(&|o| o.after / o.measured),
                mean(&|o| o.r_before.abs()),
                mean(&|o| o.r_after.abs())
            );
        }
        s.push('\n');
    }

    /// The largest residuals of the nominal model and what each candidate does to them.
    fn md_trace(&self, s: &mut String) {
        let cal: Vec<(usize, &ObservationReport)> =
            self.observations.iter().filter(|o| !o.holdout).enumerate().collect();
        let mut worst: Vec<(usize, &ObservationReport)> = cal.clone();
        worst.sort_by(|a, b| b.1.r_before.abs().total_cmp(&a.1.r_before.abs()));
        worst.truncate(6);
        if worst.is_empty() || self.sensitivity.is_empty() {
            return;
        }
        let _ = writeln!(s, "## Trace of the largest residuals\n");
        let _ = writeln!(
            s,
            "Weighted residual r of the nominal model, and its change for one prior σ of each candidate (switch: toggled), from the finite-difference sensitivities; a candidate explains a residual when its change has the opposite sign and a comparable size.\n"
        );
        let _ = writeln!(
            s,
            "| candidate | {} |",
            worst
                .iter()
                .map(|(_, o)| format!("{} (r = {:+.1})", short_id(o), o.r_before))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        let _ = writeln!(s, "|---|{}", "---|".repeat(worst.len()));
        for v in &self.sensitivity {
            let cells: Vec<String> = worst.iter().map(|(k, _)| format!("{:+.2}", v.per_prior_sigma[*k])).collect();
            let _ = writeln!(s, "| {}.{} | {} |", v.effect, v.parameter, cells.join(" | "));
        }
        s.push('\n');
    }

    fn md_rounds(&self, s: &mut String) {
        let _ = writeln!(s, "## Tracing: selection rounds\n");
        for (k, r) in self.rounds.iter().enumerate() {
            let _ = writeln!(
                s,
                "Round {} (χ² = {:.1}): {}.\n",
                k + 1,
                r.chi2_before,
                match (&r.winner, r.delta_ebic) {
                    (Some(w), Some(d)) =>
                        format!("best `{w}`, ΔEBIC = {d:+.1}, {}", if r.accepted { "accepted" } else { "rejected" }),
                    _ => "no candidate improves".into(),
                }
            );
            let _ = writeln!(s, "| candidate | linearised Δχ² | evaluated Δχ² | fitted Δχ² | parameters |");
            let _ = writeln!(s, "|---|---|---|---|---|");
            for c in &r.candidates {
                let p: Vec<String> = c.parameters.iter().map(|(k, v)| format!("{k} = {}", fmt_value(v))).collect();
                let _ = writeln!(
                    s,
                    "| {} | {:.2} | {} | {} | {} |",
                    c.effect,
                    c.predicted_delta_chi2,
                    c.evaluated_delta_chi2.map_or("–".into(), |f| format!("{f:.2}")),
                    c.fitted_delta_chi2.map_or("–".into(), |f| format!("{f:.2}")),
                    p.join(", ")
                );
            }
            s.push('\n');
        }
    }

    fn md_sensitivity(&self, s: &mut String) {
        let cal: Vec<&ObservationReport> = self.observations.iter().filter(|o| !o.holdout).collect();
        let _ = writeln!(s, "## Sensitivity at the nominal model\n");
        let _ = writeln!(
            s,
            "Change of the weighted residual for one prior σ of each parameter (switch: toggled); the three most affected calibration observations.\n"
        );
        let _ = writeln!(s, "| effect | parameter | explainable Δχ² (linear) | most affected |");
        let _ = writeln!(s, "|---|---|---|---|");
        for v in &self.sensitivity {
            let mut idx: Vec<usize> = (0..v.per_prior_sigma.len()).collect();
            idx.sort_by(|a, b| v.per_prior_sigma[*b].abs().total_cmp(&v.per_prior_sigma[*a].abs()));
            let top: Vec<String> = idx
                .iter()
                .take(3)
                .filter(|&&i| v.per_prior_sigma[i].abs() > 1e-6)
                .map(|&i| format!("{} {:+.2}", short_id(cal[i]), v.per_prior_sigma[i]))
                .collect();
            let _ = writeln!(
                s,
                "| {} | {} | {:.2} | {} |",
                v.effect,
                v.parameter,
                v.explainable_delta_chi2,
                if top.is_empty() { "none".into() } else { top.join(", ") }
            );
        }
        s.push('\n');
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

/// The input model with `overrides` applied, hydrodynamic database paths re-based so that the
/// file can live in `out_dir`, validated by loading it back.
pub fn calibrated_model(input: &Input, overrides: &[String], out_dir: &Path, header: &str) -> Result<String> {
    let path = &input.setup.model_path;
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let file = path.display().to_string();
    let mut table: toml::Table =
        text.parse().map_err(|e: toml::de::Error| Error::input(&file, "(syntax)", e.to_string()))?;
    for ov in input.setup.overrides.iter().chain(overrides) {
        crate::model::apply_override(&mut table, ov).map_err(|m| Error::input(&file, ov, m))?;
    }
    let model_dir = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io(out_dir, e))?;
    let rebase = |v: &mut toml::Value| -> Result<()> {
        if let toml::Value::String(s) = v {
            *s = rebased(model_dir, s, out_dir)?;
        }
        Ok(())
    };
    for (section, key) in [("pontoon_type", "hydro"), ("hydrodynamics", "coupled")] {
        if let Some(v) = table.get_mut(section).and_then(|t| t.as_table_mut()).and_then(|t| t.get_mut(key)) {
            rebase(v)?;
        }
    }
    if let Some(toml::Value::Array(a)) = table.get_mut("pontoons") {
        for p in a.iter_mut() {
            if let Some(v) = p.as_table_mut().and_then(|t| t.get_mut("hydro")) {
                rebase(v)?;
            }
        }
    }
    let body = toml::to_string_pretty(&table)
        .map_err(|e| Error::Numerical(format!("serialising the calibrated model: {e}")))?;
    Ok(format!("{header}\n{body}"))
}

/// `rel` (relative to `from_dir`, or absolute) expressed relative to `to_dir`.
fn rebased(from_dir: &Path, rel: &str, to_dir: &Path) -> Result<String> {
    let p = Path::new(rel);
    if p.is_absolute() {
        return Ok(rel.to_string());
    }
    let target = from_dir.join(p);
    let parent = target.parent().unwrap_or(Path::new("."));
    let parent = parent.canonicalize().map_err(|e| Error::io(parent, e))?;
    let name = target.file_name().map(PathBuf::from).unwrap_or_default();
    let to = to_dir.canonicalize().map_err(|e| Error::io(to_dir, e))?;
    let a: Vec<Component> = to.components().collect();
    let b: Vec<Component> = parent.components().collect();
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut out = PathBuf::new();
    for _ in common..a.len() {
        out.push("..");
    }
    for c in &b[common..] {
        out.push(c.as_os_str());
    }
    out.push(name);
    Ok(out.display().to_string())
}

/// A path relative to the current directory when it lies below it.
fn display_path(p: &Path) -> String {
    let cwd = std::env::current_dir().unwrap_or_default();
    p.strip_prefix(&cwd).unwrap_or(p).display().to_string()
}

/// The Markdown section "Periods read from peaks" for `peaks` (empty without peaks): the table
/// of measured and model peak periods with the derived identification uncertainty, and one line
/// per mode. Used by `report.md` and by `floatbridge reproduce` for `validation/modes.md`.
pub fn peaks_markdown(peaks: &[super::peaks::PeakReport]) -> String {
    let mut s = String::new();
    peaks_markdown_into(peaks, &mut s);
    s
}

fn peaks_markdown_into(peaks: &[super::peaks::PeakReport], s: &mut String) {
    if peaks.is_empty() {
        return;
    }
    let _ = writeln!(s, "## Periods read from peaks\n");
    let _ = writeln!(
        s,
        "Model: the peak of the same quantity in the same test (RAO S_r/S_η of ZG, RXG or response spectrum of YG, summed over Pos1–Pos5), nearest the labelled mode. σ: identification uncertainty from the nominal model's half-power width and the spectral resolution (replacing the stated value).\n"
    );
    let _ = writeln!(
        s,
        "| mode | test | measured [s] | stated σ [s] | derived σ [s] | nominal model peak [s] | half-power width [rad/s] | peak separated | (model − measured)/σ |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    for p in peaks {
        let _ = writeln!(
            s,
            "| {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.3} | {} | {:+.1} |",
            p.label,
            p.case,
            p.measured,
            p.stated_sigma,
            p.sigma,
            p.model_peak,
            p.half_power_width,
            if !p.visible {
                "no peak in the model: pole used"
            } else if p.resolved {
                "yes"
            } else {
                "no (valley)"
            },
            (p.model_peak - p.measured) / p.sigma
        );
    }
    s.push('\n');
    let mut agree = Vec::new();
    for p in peaks {
        let z = (p.model_peak - p.measured) / p.sigma;
        let pct = 100.0 * (p.model_peak / p.measured - 1.0);
        if !p.visible {
            let _ = writeln!(
                s,
                "- {}: the nominal model shows no peak near this mode in test {} (its pole, {:.2} s, is heavily damped: half-power width {:.3} rad/s); the measured peak at {:.2} s is {:+.1} % and {:+.1} σ from the pole, so as a peak reading it carries σ = {:.2} s ({:.0} % of the period).",
                p.label,
                p.case,
                p.model_peak,
                p.half_power_width,
                p.measured,
                -pct,
                -z,
                p.sigma,
                100.0 * p.sigma / p.measured
            );
        } else {
            let _ = writeln!(
                s,
                "- {}: model peak {:.2} s against the measured {:.2} s ({:+.1} %, {:+.1} σ with σ = {:.2} s).",
                p.label, p.model_peak, p.measured, pct, z, p.sigma
            );
        }
        if z.abs() <= 2.0 {
            agree.push(p.label.clone());
        }
    }
    let _ = writeln!(
        s,
        "\nWithin 2 σ of the nominal model's reading: {}.\n",
        if agree.is_empty() { "none".to_string() } else { agree.join(", ") }
    );
}
