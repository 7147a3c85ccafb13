//! Every result file of one time-domain check in one call: the records, the comparison tables
//! and `compare.svg`, in the destination's format; each function returns the paths it wrote, as
//! the writers report them (each table's name is written once, by its writer).

use super::{regular_wave_figure, sea_state_figure, write_compare_figure, write_records};
use super::{write_decay, write_regular_comparison, write_sea_comparison};
use crate::error::Result;
use crate::report::table::TableOut;
use crate::timedomain::verify::{DecayComparison, Drag, RegularComparison, SeaStateComparison};
use std::path::PathBuf;

/// The files of a sea-state check of `case` simulated with `drag`: `series` (the responses
/// `series`, indices into `c.responses`, with the wave elevation), `stats`, `spectra` (Welch,
/// segments of about `welch_segment` \[s\]), `compare` and `compare.svg`, in `out`'s directory.
/// Returns their paths in that order.
pub fn write_sea_state(
    out: &TableOut,
    case: &str,
    drag: Drag,
    c: &SeaStateComparison,
    series: &[usize],
    welch_segment: f64,
) -> Result<Vec<PathBuf>> {
    let (td_spectra, records) = write_records(out, case, &c.responses, &c.simulation, &c.stats, series, welch_segment)?;
    let compare = write_sea_comparison(out, case, c)?;
    let svg = out.dir.join("compare.svg");
    write_compare_figure(&svg, &sea_state_figure(case, drag, c, &td_spectra))?;
    Ok(records.into_iter().chain([compare, svg]).collect())
}

/// The files of a regular-wave check of period `period` \[s\] (labelled `T{period}` in the
/// tables): `regular` (amplitudes and phases), `series`, `stats`, `spectra` (as for
/// [`write_sea_state`]), `compare` (as stds: amplitude/√2) and `compare.svg`, in `out`'s
/// directory. Returns their paths in that order.
pub fn write_regular_wave(
    out: &TableOut,
    period: f64,
    c: &RegularComparison,
    series: &[usize],
    welch_segment: f64,
) -> Result<Vec<PathBuf>> {
    let label = format!("T{period}");
    let (td_spectra, records) =
        write_records(out, &label, &c.responses, &c.simulation, &c.stats, series, welch_segment)?;
    let [regular, compare] = write_regular_comparison(out, &label, period, c)?;
    let svg = out.dir.join("compare.svg");
    write_compare_figure(&svg, &regular_wave_figure(period, c, &td_spectra))?;
    Ok([regular].into_iter().chain(records).chain([compare, svg]).collect())
}

/// The files of a decay check: `decay` (the record) and `decay_summary`, in `out`'s directory.
/// Returns their paths in that order.
pub fn write_decay_check(out: &TableOut, c: &DecayComparison) -> Result<Vec<PathBuf>> {
    Ok(write_decay(out, c)?.into())
}
