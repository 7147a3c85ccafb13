//! The terminal progress bar of `floatbridge time` (hidden when stdout is not a terminal).

use floatbridge::analysis::ProgressCallback;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Once;

/// A progress bar and the callback that moves it, in time steps. The bar is styled, its clock
/// started and first drawn on the first report, so nothing shows (and no time counts) while the
/// reduced model is being built; clear it with [`ProgressBar::finish_and_clear`] once the
/// simulation returns.
pub fn bar() -> (ProgressBar, ProgressCallback) {
    let pb = if std::io::stdout().is_terminal() { ProgressBar::new(1) } else { ProgressBar::hidden() };
    let started = Once::new();
    let bar = pb.clone();
    let callback = ProgressCallback::new(move |done, total| {
        started.call_once(|| {
            if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% {elapsed}/{duration}") {
                bar.set_style(style.progress_chars("=> "));
            }
            // Elapsed time and estimate from the start of the simulation, not of the bar.
            bar.reset_elapsed();
            bar.set_message("simulating");
        });
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    });
    (pb, callback)
}
