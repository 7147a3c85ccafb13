//! The sampled records of a time-domain check: `stats`, `spectra` (Welch) and `series`.

use super::{Spectrum, TIME_CONVENTIONS};
use crate::error::Result;
use crate::frequency::response::Response;
use crate::report::output::{CsvTable, fmt_f64};
use crate::report::schemas;
use crate::report::table::{Column, TableOut};
use crate::timedomain::bridge::driver::Simulation;
use crate::timedomain::core::signal::{SeriesStats, welch};
use std::f64::consts::PI;
use std::path::PathBuf;

/// Header of the statistics tables (`stats.csv`), shared with `floatbridge stats`.
pub const STATS_HEADER: [&str; 8] = ["case", "response", "position", "unit", "std", "tz_s", "expected_max", "mean"];

/// Writes, in `out`'s directory and format (`.csv` or `.parquet`), `stats`, `spectra` (Welch, segments of about `welch_segment` s) and
/// `series` (the responses `series` of `resp`, indices into it, with the wave elevation);
/// returns the Welch spectra per response and the paths of `series`, `stats` and `spectra` in
/// that order.
pub fn write_records(
    out: &TableOut,
    case: &str,
    resp: &[Response],
    sim: &Simulation,
    stats: &[SeriesStats],
    series: &[usize],
    welch_segment: f64,
) -> Result<(Vec<Spectrum>, [PathBuf; 3])> {
    let mut st = CsvTable::new(STATS_HEADER);
    for (r, s) in resp.iter().zip(stats) {
        st.push_row([
            case.to_string(),
            r.quantity.name().into(),
            r.position.clone(),
            r.unit().into(),
            fmt_f64(s.std),
            fmt_f64(s.tz_s),
            fmt_f64(s.max_abs_dev),
            fmt_f64(s.mean),
        ]);
    }
    let stats_path = out.write("stats", &st, schemas::response_stats(), &TIME_CONVENTIONS)?;
    let (spectra, spectra_path) = write_spectra(out, case, resp, sim, welch_segment)?;
    let series_path = write_series(out, series, resp, sim)?;
    Ok((spectra, [series_path, stats_path, spectra_path]))
}

/// Power-of-two Welch segment nearest `welch_segment` [s] that fits in the record.
fn segment_samples(sim: &Simulation, welch_segment: f64) -> usize {
    let n = sim.time.len();
    let want = ((welch_segment / sim.sample_dt).round() as usize).max(8);
    let mut segment = want.next_power_of_two();
    if segment > want * 3 / 2 {
        segment /= 2;
    }
    while segment > n {
        segment /= 2;
    }
    segment
}

fn write_spectra(
    out: &TableOut,
    case: &str,
    resp: &[Response],
    sim: &Simulation,
    welch_segment: f64,
) -> Result<(Vec<Spectrum>, PathBuf)> {
    let segment = segment_samples(sim, welch_segment);
    let omega_max = 3.0f64.min(PI / sim.sample_dt);
    let mut sp = CsvTable::new(["case", "response", "position", "omega_rad_s", "density"]);
    let mut spectra = Vec::with_capacity(resp.len());
    for (r, rr) in resp.iter().enumerate() {
        let w = welch(sim.values.column(r).as_slice(), sim.sample_dt, segment, omega_max)?;
        for (o, d) in w.omega.iter().zip(&w.density) {
            sp.push_row([case.to_string(), rr.quantity.name().into(), rr.position.clone(), fmt_f64(*o), fmt_f64(*d)]);
        }
        spectra.push((w.omega, w.density));
    }
    Ok((spectra, out.write("spectra", &sp, schemas::spectra(), &TIME_CONVENTIONS)?))
}

fn write_series(out: &TableOut, sel: &[usize], resp: &[Response], sim: &Simulation) -> Result<PathBuf> {
    let header = ["time_s".to_string(), "eta_m".to_string()]
        .into_iter()
        .chain(sel.iter().map(|&i| format!("{}_{}_{}", resp[i].quantity.name(), resp[i].position, resp[i].unit())));
    let mut t = CsvTable::new(header);
    for (s, time) in sim.time.iter().enumerate() {
        t.push_row(
            [fmt_f64(*time), fmt_f64(sim.elevation[s])]
                .into_iter()
                .chain(sel.iter().map(|&i| fmt_f64(sim.values[(s, i)]))),
        );
    }
    let columns = [Column::float("time_s", "s"), Column::float("eta_m", "m").distinct()]
        .into_iter()
        .chain(
            sel.iter().zip(t.header().iter().skip(2)).map(|(&i, name)| Column::float(name, resp[i].unit()).distinct()),
        )
        .collect();
    out.write("series", &t, columns, &TIME_CONVENTIONS)
}
