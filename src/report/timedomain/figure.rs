//! `compare.svg` of the sea-state and regular-wave checks.

use super::Spectrum;
use crate::error::Result;
use crate::frequency::response::{self, Quantity, Response};
use crate::report::plot::{Figure, Panel, Series};
use crate::timedomain::core::signal::SeriesStats;
use crate::timedomain::verify::{Drag, RegularComparison, SeaStateComparison};
use std::path::Path;

/// What `compare.svg` shows: per response the frequency-domain std, the relative sampling error
/// (0 for a regular wave), the time-domain statistics, and both spectra (the frequency-domain
/// one may be empty).
pub struct CompareFigure<'a> {
    /// Figure title.
    pub title: String,
    /// The compared responses.
    pub responses: &'a [Response],
    /// Frequency-domain std per response.
    pub fd_std: Vec<f64>,
    /// Relative sampling error of the std per response.
    pub sampling_error: Vec<f64>,
    /// Time-domain statistics per response.
    pub td: &'a [SeriesStats],
    /// Frequency-domain spectra per response (empty vectors: none).
    pub fd_spectra: Vec<Spectrum>,
    /// Time-domain Welch spectra per response.
    pub td_spectra: &'a [Spectrum],
}

/// `compare.svg`: TD/FD std ratio per response with the ±2σ sampling band, and the spectra of
/// YG, ZG, MZG at Pos3. Responses whose FD std is negligible (zero by symmetry) are left out of
/// the ratio panel.
pub fn write_compare_figure(path: &Path, f: &CompareFigure) -> Result<()> {
    let mut fig = Figure::new(&f.title, 2, 2);
    fig.panels[0] = ratio_panel(f);
    let picks: Vec<usize> = [(Quantity::YG, "Pos3"), (Quantity::ZG, "Pos3"), (Quantity::MZG, "Pos3")]
        .iter()
        .filter_map(|(q, p)| response::find(f.responses, *q, p).map(|x| x.0))
        .collect();
    for (k, &r) in picks.iter().enumerate() {
        let pairs = |s: &Spectrum| s.0.iter().copied().zip(s.1.iter().copied()).collect::<Vec<_>>();
        fig.panels[k + 1] = Panel::xy(
            format!("{} {} spectrum", f.responses[r].quantity.name(), f.responses[r].position),
            "ω [rad/s]",
            format!("S [{}²·s/rad]", f.responses[r].unit()),
        )
        .with_series(Series::line("frequency domain", pairs(&f.fd_spectra[r])))
        .with_series(Series::line("time domain (Welch)", pairs(&f.td_spectra[r])));
    }
    fig.write_svg(path)
}

fn ratio_panel(f: &CompareFigure) -> Panel {
    let big = f.fd_std.iter().copied().fold(0.0, f64::max);
    let shown: Vec<usize> = (0..f.responses.len()).filter(|&r| f.fd_std[r] > 1e-9 * big).collect();
    let pts: Vec<(f64, f64)> = shown.iter().map(|&r| (r as f64, f.td[r].std / f.fd_std[r])).collect();
    let n = f.responses.len() as f64;
    let mut panel = Panel::xy("std ratio time / frequency domain", "response index (stats.csv order)", "ratio [-]");
    if shown.iter().any(|&r| f.sampling_error[r] > 0.0) {
        let upper = shown.iter().map(|&r| (r as f64, 1.0 + 2.0 * f.sampling_error[r])).collect();
        let lower = shown.iter().map(|&r| (r as f64, 1.0 - 2.0 * f.sampling_error[r])).collect();
        panel = panel.with_series(Series::band("±2σ sampling", upper, lower));
    }
    panel.with_series(Series::line("1", vec![(0.0, 1.0), (n, 1.0)])).with_series(Series::markers("TD/FD", pts))
}

/// The `compare.svg` of a sea-state check of `case` with `drag`.
pub fn sea_state_figure<'a>(
    case: &str,
    drag: Drag,
    c: &'a SeaStateComparison,
    td_spectra: &'a [Spectrum],
) -> CompareFigure<'a> {
    let n_r = c.responses.len();
    let fd = &c.frequency_domain;
    CompareFigure {
        title: format!("case {case}: time domain ({drag:?} drag) vs frequency domain"),
        responses: &c.responses,
        fd_std: c.rows.iter().map(|r| r.fd_std).collect(),
        sampling_error: c.rows.iter().map(|r| r.sampling_error).collect(),
        td: &c.stats,
        fd_spectra: fd.spectra[..n_r].iter().map(|s| (fd.omegas.clone(), s.clone())).collect(),
        td_spectra,
    }
}

/// The `compare.svg` of a regular-wave check of period `period` \[s\].
pub fn regular_wave_figure<'a>(period: f64, c: &'a RegularComparison, td_spectra: &'a [Spectrum]) -> CompareFigure<'a> {
    let n_r = c.responses.len();
    CompareFigure {
        title: format!("regular wave T = {period} s"),
        responses: &c.responses,
        fd_std: c.rows.iter().map(|r| r.fd.norm() / std::f64::consts::SQRT_2).collect(),
        sampling_error: vec![0.0; n_r],
        td: &c.stats,
        fd_spectra: vec![(Vec::new(), Vec::new()); n_r],
        td_spectra,
    }
}
