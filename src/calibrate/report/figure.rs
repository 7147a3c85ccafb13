//! The figure of the report (`errors.svg`).

use super::*;

impl Report {
    /// Grouped bar chart of the log errors before/after, calibration and held-out observations
    /// (the second panel only when the run held some out).
    pub fn errors_figure(&self) -> Figure {
        let sets: &[bool] = if self.observations.iter().any(|o| o.holdout) { &[false, true] } else { &[false] };
        let mut fig =
            Figure::new("Log error ln(model/measured) per observation, before and after calibration", sets.len(), 1);
        let n_max = self.observations.len().max(1);
        fig.panel_size = ((20 * n_max as u32).clamp(640, 2400), 340);
        fig.legend = Legend::Shared;
        for (row, &hold) in sets.iter().enumerate() {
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
}
