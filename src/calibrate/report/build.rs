//! Assembling the [`Report`] from a calibration run.

use super::*;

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
            added_with: ch.with.iter().map(|&o| c.effects[o].name.clone()).collect(),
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
            pairs: r
                .pairs
                .iter()
                .map(|pe| PairReport {
                    effects: pe.effects.map(|e| c.effects[e].name.clone()),
                    singles: pe.singles,
                    predicted_delta_chi2: pe.predicted,
                    evaluated_delta_chi2: pe.evaluated,
                    fitted_delta_chi2: pe.fitted,
                    delta_ebic: pe.d_ebic,
                    accepted: pe.accepted,
                })
                .collect(),
            removed: r.removed.clone(),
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
        layout: crate::calibrate::layout::report_section(c)?,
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
