//! Result tables of the frequency-domain irregular-sea analysis
//! ([`crate::statistics::sea_response`]): `stats` (standard deviation, zero-crossing period,
//! expected maximum and mean per response), `spectra` (response spectra) and the direction
//! sweep `sweep`. Units: responses in their own units (m, rad, kN, kN·m, in the `unit` column),
//! periods in s, ω in rad/s, spectral densities in unit²·s/rad, directions in degrees.

use crate::error::Result;
use crate::frequency::response::Response;
use crate::report::output::{CsvTable, fmt_f64};
use crate::report::table::{Column, TableMeta, TableOut, TableWriter, Value};
use crate::report::timedomain::STATS_HEADER;
use crate::statistics::sea_response::SeaResponse;
use std::path::PathBuf;

/// An empty `stats` table (columns [`STATS_HEADER`]); fill it with [`stats_rows`].
pub fn stats_table() -> CsvTable {
    CsvTable::new(STATS_HEADER)
}

/// Appends one row per response of `r` to a [`stats_table`]: case, response, position, unit,
/// std, zero-crossing period tz_s \[s\], expected maximum and mean (in the response's unit).
pub fn stats_rows(t: &mut CsvTable, r: &SeaResponse) {
    for ((resp, st), mean) in r.responses.iter().zip(&r.stats).zip(&r.mean) {
        t.push_row([
            r.case.clone(),
            resp.quantity.name().to_string(),
            resp.position.clone(),
            resp.unit().to_string(),
            fmt_f64(st.std),
            fmt_f64(st.tz_s),
            fmt_f64(st.expected_max),
            fmt_f64(*mean),
        ]);
    }
}

/// An empty `spectra` table (case, response, position, omega_rad_s, density); fill it with
/// [`spectra_rows`].
pub fn spectra_table() -> CsvTable {
    CsvTable::new(["case", "response", "position", "omega_rad_s", "density"])
}

/// Appends the response spectra of `r` to a [`spectra_table`], labelled `case`: one row per
/// response and ω \[rad/s\], the one-sided density in unit²·s/rad.
pub fn spectra_rows(t: &mut CsvTable, case: &str, r: &SeaResponse) {
    for (resp, s) in r.responses.iter().zip(&r.spectra) {
        for (w, d) in r.omegas.iter().zip(s) {
            t.push_row([
                case.to_string(),
                resp.quantity.name().to_string(),
                resp.position.clone(),
                fmt_f64(*w),
                fmt_f64(*d),
            ]);
        }
    }
}

/// Streams the direction sweep of test `case` to `sweep` in `out`'s directory and format: one
/// row per main wave direction of `dirs_deg` \[deg\] and response of `responses`, with the
/// standard deviation `stds[direction][response]` in the response's unit. Returns its path.
pub fn write_sweep(
    out: &TableOut,
    case: &str,
    dirs_deg: &[f64],
    responses: &[Response],
    stds: &[Vec<f64>],
) -> Result<PathBuf> {
    let path = out.path("sweep");
    let columns = vec![
        Column::text("case"),
        Column::float("direction_deg", "deg"),
        Column::text("response"),
        Column::text("position"),
        Column::text("unit"),
        Column::float("std", "(unit)"),
    ];
    let conventions = vec![
        ("direction".to_string(), "main wave direction, travelling towards, deg counter-clockwise from X".to_string()),
        ("std".to_string(), "standard deviation of the response in the irregular sea, in the row's unit".to_string()),
    ];
    let meta = TableMeta { table: "sweep".into(), conventions, provenance: out.provenance.clone() };
    let mut t = TableWriter::create(&path, out.format, columns, &meta)?;
    for (d, row) in dirs_deg.iter().zip(stds) {
        for (resp, s) in responses.iter().zip(row) {
            t.write_row(&[
                Value::Text(case),
                Value::Float(*d),
                Value::Text(resp.quantity.name()),
                Value::Text(&resp.position),
                Value::Text(resp.unit()),
                Value::Float(*s),
            ])?;
        }
    }
    t.finish()?;
    Ok(path)
}
