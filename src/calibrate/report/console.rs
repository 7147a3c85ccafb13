//! What `floatbridge calibrate` prints after a run.

use super::Report;
use std::fmt::Write as _;

impl Report {
    /// The run in a few lines: rms log errors before → after on the calibration and held-out
    /// observations (with their counts), each accepted effect with its parameters (± 1σ where
    /// known, `no effect added` if none) and the verdict.
    pub fn console_summary(&self) -> String {
        let mut out = String::new();
        let (b, a, hb, ha) = (&self.error_before, &self.error_after, &self.holdout_before, &self.holdout_after);
        let held = if hb.n == 0 {
            "none".to_string()
        } else {
            format!("{:.3} -> {:.3} (n = {})", hb.rms_log, ha.rms_log, hb.n)
        };
        let _ = writeln!(
            out,
            "calibration: rms log error {:.3} -> {:.3} (n = {}), held out: {held}",
            b.rms_log, a.rms_log, b.n
        );
        for e in &self.effects {
            let p: Vec<String> = e
                .parameters
                .iter()
                .map(|(k, v)| {
                    format!("{k} = {v}{}", e.uncertainty.get(k).map_or(String::new(), |u| format!(" ± {u:.3}")))
                })
                .collect();
            let _ = writeln!(out, "  effect {}: {}", e.name, p.join(", "));
        }
        if self.effects.is_empty() {
            let _ = writeln!(out, "  no effect added");
        }
        let _ = writeln!(out, "{}", self.verdict);
        out
    }
}
