//! Result files of the time-domain checks ([`crate::timedomain::verify`]): sampled series, their
//! statistics and Welch spectra, the comparison tables with the frequency domain, the decay
//! record and the `compare.svg` figure. Units: responses in their own units (m, rad, kN, kN·m),
//! times in s, ω in rad/s, spectral densities in unit²·s/rad.
//!
//! One job per file: the sampled records (`records`), the comparison tables (`compare`), the
//! figure (`figure`), the printed summaries (`summary`) and every file of one check in one call
//! ([`write_sea_state`], [`write_regular_wave`], [`write_decay_check`], in `files`).

mod compare;
mod figure;
mod files;
mod records;
mod summary;

pub use compare::{write_decay, write_regular_comparison, write_sea_comparison};
pub use figure::{CompareFigure, regular_wave_figure, sea_state_figure, write_compare_figure};
pub use files::{write_decay_check, write_regular_wave, write_sea_state};
pub use records::{STATS_HEADER, write_records};
pub use summary::{decay_summary, model_summary, regular_wave_summary, sea_state_summary};

use crate::report::schemas;

/// A one-sided spectrum: ω [rad/s] and density.
pub type Spectrum = (Vec<f64>, Vec<f64>);

/// Conventions in the Parquet metadata of the `time` tables.
const TIME_CONVENTIONS: [(&str, &str); 3] = [
    schemas::STATS_CONVENTIONS[0],
    schemas::STATS_CONVENTIONS[1],
    ("time", "time from the start of the analysed window, s; e^{+i omega t} for the frequency-domain values"),
];
