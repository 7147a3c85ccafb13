//! The report as Markdown (`report.md`) and the section on periods read from peaks.

use super::*;

impl Report {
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
                if e.added_with.is_empty() {
                    e.name.clone()
                } else {
                    format!(
                        "{} (added as a pair with {}; Δχ² and ΔEBIC are the pair's)",
                        e.name,
                        e.added_with.join(", ")
                    )
                },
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
            md_pairs(s, &r.pairs);
            for m in &r.removed {
                let _ = writeln!(s, "Backward step: {m}.\n");
            }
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

/// The Markdown section "Periods read from peaks" for `peaks` (empty without peaks): the table
/// of measured and model peak periods with the derived identification uncertainty, and one line
/// per mode. Used by `report.md` and by `floatbridge reproduce` for `validation/modes.md`.
pub fn peaks_markdown(peaks: &[crate::calibrate::peaks::PeakReport]) -> String {
    let mut s = String::new();
    peaks_markdown_into(peaks, &mut s);
    s
}

fn peaks_markdown_into(peaks: &[crate::calibrate::peaks::PeakReport], s: &mut String) {
    if peaks.is_empty() {
        return;
    }
    let _ = writeln!(s, "## Periods read from peaks\n");
    let _ = writeln!(
        s,
        "Model: the peak of the same quantity in the same test (RAO S_r/S_η of ZG, RXG or response spectrum of YG, summed over Pos1–Pos5), nearest the labelled mode, in the part of the sum with the mode's own mirror symmetry (symmetric: (r_s + r_−s)/√2 and r_0; antisymmetric: (r_s − r_−s)/√2; `src/calibrate/peaks.rs`). σ: identification uncertainty from the nominal model's half-power width and the spectral resolution (replacing the stated value).\n"
    );
    let _ = writeln!(
        s,
        "| mode | test | read from | measured [s] | stated σ [s] | derived σ [s] | nominal model peak [s] | half-power width [rad/s] | peak separated | (model − measured)/σ |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    for p in peaks {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.3} | {} | {:+.1} |",
            p.label,
            p.case,
            p.parity.part(),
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
                "- {}: the nominal model shows no peak within this mode's band in the {} of test {} (its pole at {:.2} s, half-power width {:.3} rad/s; the band is 1 + max(2ζ, 5 %) of the pole, so a broad mode shows only a shoulder and a maximum farther away is another mode's; a part the sea does not excite shows none); the measured peak at {:.2} s is {:+.1} % and {:+.1} σ from the pole, so as a peak reading it carries σ = {:.2} s ({:.0} % of the period).",
                p.label,
                p.parity.part(),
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

/// The pair stage of a round, when no single candidate passed.
fn md_pairs(s: &mut String, pairs: &[PairReport]) {
    if pairs.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "No single candidate passed, so pairs that explain more together than their members apart were examined (fitted jointly, two effects' penalty, the same guards; a fitted pair must gain more than its members' single Δχ² summed):\n"
    );
    let _ =
        writeln!(s, "| pair | single Δχ² of each | linearised Δχ² | evaluated Δχ² | fitted Δχ² | ΔEBIC | accepted |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    let opt = |v: Option<f64>| v.map_or("–".into(), |f| format!("{f:.2}"));
    for pe in pairs {
        let _ = writeln!(
            s,
            "| {} + {} | {:.2}, {:.2} | {:.2} | {} | {} | {} | {} |",
            pe.effects[0],
            pe.effects[1],
            pe.singles[0],
            pe.singles[1],
            pe.predicted_delta_chi2,
            opt(pe.evaluated_delta_chi2),
            opt(pe.fitted_delta_chi2),
            pe.delta_ebic.map_or("–".into(), |d| format!("{d:+.1}")),
            if pe.accepted { "yes" } else { "no" }
        );
    }
    s.push('\n');
}
