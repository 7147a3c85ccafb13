//! The Markdown summary of several finished calibration runs, built from their `report.json`
//! (`floatbridge calibrate --summarize`).

use crate::error::{Error, Result};
use serde_json::Value;
use std::fmt::Write as _;
use std::path::Path;

/// Reads the `report.json` of a finished run at `path` (written by [`super::Report::write`]) as
/// JSON, for [`summary`]; an I/O error or a parse error naming the line.
pub fn read_run(path: &Path) -> Result<Value> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| Error::Parse {
        file: path.display().to_string(),
        line: e.line(),
        message: e.to_string(),
    })
}

/// Text as a Markdown table cell: a `|` (as in a filter `case=530|533`) escaped, so that it does
/// not split the cell.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// Markdown summary of several finished calibration runs, each a name and the JSON of its
/// `report.json` ([`read_run`]): a table of the effects found (parameters ± 1σ), the rms log
/// errors and χ²/n before → after on the calibration and held-out observations and whether a
/// residual remains; then the natural periods \[s\] (measured, nominal, after each run, and
/// under the comparison and reference models of the first run). Missing keys show as empty,
/// `NaN`, `?` or `–`.
pub fn summary(runs: &[(String, Value)]) -> String {
    let mut s = String::from("## Summary of the runs\n\n");
    s.push_str("| run | held out | effects found (± 1σ) | calibration rms log error | calibration χ²/n | held-out rms log error | held-out χ²/n | residual remains |\n|---|---|---|---|---|---|---|---|\n");
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let ratio = |e: &Value| f(&e["chi2"]) / f(&e["n"]).max(1.0);
    // Before → after over the held-out observations; `–` when the run held out nothing.
    let held = |b: &Value, a: &Value, v: &dyn Fn(&Value) -> f64, digits: usize| {
        if b["n"].as_u64() == Some(0) { "–".to_string() } else { format!("{:.digits$} → {:.digits$}", v(b), v(a)) }
    };
    for (name, j) in runs {
        let effects: Vec<String> = j["effects"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|e| {
                        let p: Vec<String> = e["parameters"]
                            .as_object()
                            .map(|m| {
                                m.iter()
                                    .map(|(k, v)| match (v.as_f64(), e["uncertainty"][k].as_f64()) {
                                        (Some(x), Some(u)) => format!("{k} = {x:.3} ± {u:.3}"),
                                        (Some(x), None) => format!("{k} = {x:.3}"),
                                        _ => format!("{k} = {v}"),
                                    })
                                    .collect()
                            })
                            .unwrap_or_default();
                        format!("{} ({})", e["name"].as_str().unwrap_or(""), p.join(", "))
                    })
                    .collect()
            })
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3} → {:.3} | {:.1} → {:.1} | {} | {} | {} |",
            cell(name),
            cell(j["holdout"].as_str().unwrap_or("")),
            cell(&if effects.is_empty() { "none".into() } else { effects.join("; ") }),
            f(&j["error_before"]["rms_log"]),
            f(&j["error_after"]["rms_log"]),
            ratio(&j["error_before"]),
            ratio(&j["error_after"]),
            held(&j["holdout_before"], &j["holdout_after"], &|e: &Value| f(&e["rms_log"]), 3),
            held(&j["holdout_before"], &j["holdout_after"], &ratio, 1),
            j["residual_remains"].as_bool().map_or("?", |b| if b { "yes" } else { "no" }),
        );
    }
    let Some((_, first)) = runs.first() else { return s };
    let obs = first["observations"].as_array().cloned().unwrap_or_default();
    let extra: Vec<(String, Vec<Value>)> = ["comparisons", "references"]
        .iter()
        .flat_map(|k| first[*k].as_array().cloned().unwrap_or_default())
        .map(|c| (c["name"].as_str().unwrap_or("").to_string(), c["values"].as_array().cloned().unwrap_or_default()))
        .collect();
    s.push_str("\n### Natural periods [s]: measured, nominal, after each run, comparison models\n\n| mode | measured | nominal |");
    for (name, _) in runs {
        let _ = write!(s, " {name} |");
    }
    for (name, _) in &extra {
        let _ = write!(s, " {name} |");
    }
    let _ = writeln!(s, "\n|---|---|---|{}", "---|".repeat(runs.len() + extra.len()));
    for (i, o) in obs.iter().enumerate().filter(|(_, o)| o["kind"] == "period") {
        let _ =
            write!(s, "| {} | {:.2} | {:.2} |", o["label"].as_str().unwrap_or(""), f(&o["measured"]), f(&o["before"]));
        for (_, j) in runs {
            let a = j["observations"].as_array().and_then(|v| {
                v.iter().find(|x| x["kind"] == "period" && x["label"] == o["label"]).map(|x| f(&x["after"]))
            });
            let _ = write!(s, " {} |", a.map_or("–".into(), |v| format!("{v:.2}")));
        }
        for (_, vals) in &extra {
            let v = vals.get(i).map_or(f64::NAN, f);
            let _ = write!(s, " {} |", if v.is_finite() { format!("{v:.2}") } else { "–".into() });
        }
        s.push('\n');
    }
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A filter with alternatives (`case=530|533`) stays in its cell: the row keeps the header's
    /// eight columns.
    #[test]
    fn a_holdout_with_alternatives_keeps_the_columns() {
        let run = serde_json::json!({
            "holdout": "case=530|533",
            "effects": [{"name": "pontoon_layout", "parameters": {"s_P5": 62.9}, "uncertainty": {"s_P5": 3.0}}],
            "error_before": {"rms_log": 0.3, "chi2": 10.0, "n": 5},
            "error_after": {"rms_log": 0.2, "chi2": 5.0, "n": 5},
            "holdout_before": {"rms_log": 0.3, "chi2": 10.0, "n": 5},
            "holdout_after": {"rms_log": 0.4, "chi2": 20.0, "n": 5},
            "residual_remains": true,
        });
        let md = summary(&[("D: a|b".to_string(), run)]);
        let columns = |line: &str| line.replace("\\|", "").matches('|').count() - 1;
        let lines: Vec<&str> = md.lines().filter(|l| l.starts_with('|')).collect();
        assert_eq!(columns(lines[0]), 8, "{md}");
        assert_eq!(columns(lines[2]), 8, "{md}");
        assert!(lines[2].contains("case=530\\|533") && lines[2].contains("D: a\\|b"), "{md}");
    }
}
