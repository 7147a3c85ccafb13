//! Calibration against measured data: residual → missing effect → refit → before/after report.
//!
//! Pipeline: measured observations ([`measured`], one flat CSV format) are reproduced by the
//! model the way they were measured ([`evaluate`]); weighted residuals ([`residual`]) are traced
//! to the effects of a library of model extensions ([`effects`], each a real change of the
//! physics written as model-file overrides, off in the nominal model) by finite-difference
//! sensitivities; effects are added greedily by bounded least squares and an information
//! criterion ([`select`], [`fit`]); the result is reported on the calibration observations and
//! on held-out ones, and the calibrated model is written as a model file ([`report`]).
//!
//! Fit grid and reporting grid: the selection runs on a coarser analysis (fewer frequencies, a
//! looser drag tolerance) than the reported values. The nominal model's reporting-minus-fit
//! offset is subtracted from every fit evaluation, and every accepted effect must also lower the
//! criterion when evaluated on the reporting model; otherwise a grid's discretisation bias, not
//! the data, could select an effect.

pub mod convert;
pub mod effects;
pub mod evaluate;
pub mod fit;
pub mod groups;
pub mod layout;
pub mod measured;
pub mod peaks;
pub mod report;
pub mod residual;
pub mod select;

pub use evaluate::{Grid, Setup, State};
pub use measured::{Filter, Kind, Observation};
pub use report::Report;
pub use select::SelectOptions;

use crate::error::{Error, Result};
use crate::hydro::PontoonHydro;
use crate::statistics::sea_response::DragOptions;
use crate::structure::Bridge;
use effects::Effect;
use evaluate::Evaluator;
use fit::Problem;

/// Everything a calibration run needs.
#[derive(Debug, Clone)]
pub struct Input {
    /// The input model, user overrides and sea states the analyses run on.
    pub setup: Setup,
    /// The measured observations, calibration and holdout alike.
    pub observations: Vec<Observation>,
    /// Measured files read (for the report).
    pub sources: Vec<String>,
    /// Effect names (groups allowed); empty: [`effects::DEFAULT_EFFECTS`].
    pub effects: Vec<String>,
    /// Holdout filters; empty: [`measured::default_holdout`]; `[Filter::none()]`: nothing held
    /// out (the final fit on every observation).
    pub holdout: Vec<Filter>,
    /// Analysis settings while fitting (e.g. `analysis.n_omega=120`, drag tolerance 2e-2).
    pub fit_grid: Grid,
    /// Settings of the reported before/after values (the model's own grid); `None`: as fitted.
    pub report_grid: Option<Grid>,
    /// Forward-selection settings (criterion, stopping rules).
    pub select: SelectOptions,
    /// Named extra models to report on all observations: (name, overrides).
    pub comparisons: Vec<(String, Vec<String>)>,
    /// Named reference model values (same format as the measured data), e.g. the paper's own.
    pub references: Vec<(String, Vec<Observation>)>,
    /// Subtract the nominal reporting-minus-fit-grid offset from every fit evaluation
    /// ([`Evaluator::set_reference`]); only with a `report_grid`.
    pub offset_correction: bool,
    /// Confirm every accepted effect on the reporting model: it must lower the criterion there
    /// too ([`select::select_confirmed`]); only with a `report_grid`.
    pub confirm: bool,
    /// Replace the stated uncertainty of periods read from peaks by the identification
    /// uncertainty of the nominal model's peak ([`peaks::with_identification`]).
    pub peak_identification: bool,
    /// Quasi-likelihood priors: when the model selected with the stated priors leaves
    /// χ²/(n − K) = ĉ₁ > 1 (and `select.overdispersion`), the selection runs again with every
    /// prior counting ĉ₁ times more against the data (prior σ ÷ √ĉ₁, the mass-balance prior
    /// × √ĉ₁), consistent with the criterion's χ²/ĉ.
    pub quasi_prior: bool,
}

impl Input {
    /// Default settings for `setup` and `observations`: all default effects, default holdout,
    /// fit on `n_omega` frequencies with drag tolerance 2e-2 (stds within 1e-4 of the converged ones), report on the model's own grid.
    pub fn new(setup: Setup, observations: Vec<Observation>, fit_n_omega: Option<usize>) -> Input {
        let fit_drag = DragOptions { tol: 2e-2, ..Default::default() };
        let fit_grid = Grid {
            overrides: fit_n_omega.map(|n| vec![format!("analysis.n_omega={n}")]).unwrap_or_default(),
            drag: fit_drag,
        };
        Input {
            setup,
            observations,
            sources: Vec::new(),
            effects: Vec::new(),
            holdout: Vec::new(),
            fit_grid,
            report_grid: Some(Grid { overrides: Vec::new(), drag: DragOptions::default() }),
            select: SelectOptions::default(),
            comparisons: Vec::new(),
            references: Vec::new(),
            offset_correction: true,
            confirm: true,
            peak_identification: false,
            quasi_prior: true,
        }
    }
}

/// Parses a comparison model `NAME:KEY=VALUE;KEY=VALUE` for [`Input::comparisons`]: its name and
/// model-file overrides (blanks around each trimmed, empty entries skipped). A usage error,
/// starting `comparison model`, when the `:` is missing, no override is given or one has no `=`.
pub fn parse_comparison(spec: &str) -> Result<(String, Vec<String>)> {
    let (name, rest) = spec
        .split_once(':')
        .ok_or_else(|| Error::Usage(format!("comparison model `{spec}`: expected NAME:KEY=VALUE;KEY=VALUE")))?;
    let ov: Vec<String> = rest.split(';').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    if ov.is_empty() || ov.iter().any(|o| !o.contains('=')) {
        return Err(Error::Usage(format!("comparison model `{spec}`: every override needs KEY=VALUE")));
    }
    Ok((name.trim().to_string(), ov))
}

/// Frequency range of the hydrodynamics with the interaction model on (if the model names its
/// far-field file).
fn coupled_range(setup: &Setup) -> Option<(f64, f64)> {
    let file = setup.load(&["hydrodynamics.interaction=scattering".into()]).ok()?;
    let bridge = Bridge::build(&file).ok()?;
    PontoonHydro::load(&bridge).ok().map(|h| h.omega_range())
}

/// The candidate effects of a run.
pub fn candidates(input: &Input) -> Result<Vec<Effect>> {
    let file = input.setup.load(&[])?;
    let lib =
        effects::library(&file, file.model.hydrodynamics.farfield.as_ref().and_then(|_| coupled_range(&input.setup)));
    let names: Vec<String> = if input.effects.is_empty() {
        // The defaults that this model offers (e.g. no interaction without far-field data).
        let available = |n: &&&str| lib.iter().any(|e| e.name == **n || e.name.starts_with(&format!("{n}.")));
        effects::DEFAULT_EFFECTS.iter().filter(available).map(|s| s.to_string()).collect()
    } else {
        input.effects.clone()
    };
    effects::choose(&lib, &names)
}

/// The effects with every prior σ divided by √ĉ: the posterior of a quasi-likelihood whose data
/// term is χ²/ĉ (ĉ the selected model's overdispersion, 1 for data within their stated
/// uncertainties), written as a stronger prior on the usual χ².
fn quasi_priors(mut effects: Vec<Effect>, c0: f64) -> Vec<Effect> {
    let s = c0.max(1.0).sqrt();
    for p in effects.iter_mut().flat_map(|e| e.params.iter_mut()) {
        p.prior_sigma /= s;
    }
    effects
}

/// Holdout mask (true = held out) and its description.
pub fn holdout_mask(input: &Input) -> (Vec<bool>, String) {
    if input.holdout.is_empty() {
        return measured::default_holdout(&input.observations);
    }
    let mask: Vec<bool> = input.observations.iter().map(|o| input.holdout.iter().any(|f| f.matches(o))).collect();
    if input.holdout.iter().all(Filter::is_none) {
        return (mask, "none (every observation calibrates the model; the splits that hold data out estimate the error on unseen data)".into());
    }
    (mask, input.holdout.iter().map(Filter::spec).collect::<Vec<_>>().join(" or "))
}

/// Runs the calibration and assembles the report (nothing is written).
pub fn calibrate(input: &Input) -> Result<Report> {
    // A usage error before any analysis (the peak identification below runs the model).
    if input.holdout.len() > 1 && input.holdout.iter().any(Filter::is_none) {
        return Err(Error::Usage(
            "holdout filter `none` holds out nothing and cannot be combined with other filters".into(),
        ));
    }
    let t0 = std::time::Instant::now();
    let mut peak_reports = Vec::new();
    let adjusted;
    let input = if input.peak_identification {
        let g = input.report_grid.as_ref().unwrap_or(&input.fit_grid);
        let (obs, reports) = peaks::with_identification(&input.setup, &g.overrides, &input.observations, &g.drag)?;
        peak_reports = reports;
        adjusted = Input { observations: obs, ..input.clone() };
        &adjusted
    } else {
        input
    };
    let effects = candidates(input)?;
    let (held, holdout_text) = holdout_mask(input);
    let cal: Vec<bool> = held.iter().map(|h| !h).collect();
    if !cal.iter().any(|c| *c) {
        return Err(Error::Usage(format!("holdout filter {holdout_text}: no calibration observations left")));
    }
    let obs = &input.observations;
    let all_groups = |ev: &Evaluator| vec![true; ev.groups.len()];
    let off: State = vec![None; effects.len()];
    let mut fit_eval = Evaluator::new(&input.setup, &effects, obs, input.fit_grid.clone())?;
    let report_eval = match &input.report_grid {
        Some(g) => Some(Evaluator::new(&input.setup, &effects, obs, g.clone())?),
        None => None,
    };
    // The nominal model on the reporting grid (the "before" values), and the fit grid's
    // discretisation offset against it subtracted from every fit evaluation.
    let before_report = match &report_eval {
        Some(ev) => Some(ev.evaluate(&off, &all_groups(ev))?),
        None => None,
    };
    if let (Some(fine), true) = (&before_report, input.offset_correction) {
        let coarse = fit_eval.evaluate(&off, &all_groups(&fit_eval))?;
        fit_eval.set_reference(fine, &coarse);
    }
    let confirm_fn = |s: &State| -> Result<f64> {
        let ev = report_eval.as_ref().ok_or_else(|| Error::Numerical("no reporting model".into()))?;
        let needed = ev.needed(&cal);
        let vals = ev.evaluate(s, &needed)?;
        Ok(obs
            .iter()
            .zip(&vals)
            .zip(&cal)
            .filter(|(_, c)| **c)
            .map(|((o, v), _)| residual::weighted(o, *v).powi(2))
            .sum())
    };
    let confirm: Option<&select::Confirm> =
        if report_eval.is_some() && input.confirm { Some(&confirm_fn) } else { None };
    let plain =
        select::select_confirmed(&Problem::new(&fit_eval, &effects, obs, &cal), &effects, &input.select, confirm)?;
    // Quasi-likelihood priors: if the selected model leaves the data overdispersed by ĉ₁, the
    // data carry 1/ĉ₁ of their stated information, so every prior counts ĉ₁ times more against
    // them; the selection is run again with that weight (ĉ₁ from the plain pass, so that a
    // misfit the effects explain does not count as scatter).
    let n_cal = cal.iter().filter(|c| **c).count();
    let c1 = (plain.eval.chi2() / (n_cal as f64 - plain.free.len() as f64).max(1.0)).max(1.0);
    let quasi = input.quasi_prior && input.select.overdispersion && c1 > 1.0;
    let q_effects = if quasi { quasi_priors(effects.clone(), c1) } else { effects.clone() };
    let effects = &q_effects;
    let sel = if quasi {
        fit_eval.set_prior_weight(c1.sqrt());
        select::select_confirmed(&Problem::new(&fit_eval, effects, obs, &cal), effects, &input.select, confirm)?
    } else {
        plain
    };
    let mut sel_notes = sel.notes.clone();
    sel_notes.extend(groups::single_sea_note(obs, &cal));
    if quasi {
        sel_notes.push(format!(
            "quasi-likelihood priors: the model selected with the stated priors leaves χ²/(n − K) = ĉ₁ = {c1:.2}, so the data carry 1/ĉ₁ of their stated information and every prior (parameter priors, the mass balance) counts ĉ₁ times more against them; the selection was run again with the prior σ divided by √ĉ₁ = {:.2} (the listed prior σ are these effective ones)",
            c1.sqrt()
        ));
    }
    let fit_runs = fit_eval.runs();
    let (before, after, notes) = match (&report_eval, before_report) {
        (Some(ev), Some(b)) => {
            let a = ev.evaluate(&sel.state, &all_groups(ev))?;
            let mut n = fit_eval.notes();
            n.append(&mut sel_notes);
            n.extend(ev.notes());
            if let Some((c0, c1)) = sel.confirmed_chi2 {
                n.push(format!(
                    "fit evaluations carry the nominal reporting-minus-fit-grid offset{}; calibration χ² on the reporting model {c0:.1} → {c1:.1}, every accepted effect confirmed there",
                    if input.offset_correction { "" } else { " (switched off)" }
                ));
            }
            (b, a, n)
        }
        _ => {
            let mut n = fit_eval.notes();
            n.append(&mut sel_notes);
            let all = all_groups(&fit_eval);
            (fit_eval.evaluate(&off, &all)?, fit_eval.evaluate(&sel.state, &all)?, n)
        }
    };
    let mut comparisons = Vec::new();
    for (name, ov) in &input.comparisons {
        let mut g = input.report_grid.clone().unwrap_or_else(|| input.fit_grid.clone());
        g.overrides.extend(ov.iter().cloned());
        let ev = Evaluator::new(&input.setup, effects, obs, g)?;
        comparisons.push((name.clone(), ov.clone(), ev.evaluate(&off, &all_groups(&ev))?));
    }
    let ctx = report::Context {
        input,
        effects,
        selection: &sel,
        holdout: &held,
        holdout_text,
        before: &before,
        after: &after,
        comparisons: &comparisons,
        notes,
        fit_runs,
        seconds: t0.elapsed().as_secs_f64(),
        peaks: peak_reports,
    };
    report::build(&ctx)
}
