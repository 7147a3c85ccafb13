//! Column schemas (names, types, units) of the result tables shared by several commands: the
//! response statistics of `stats` and `time` and the response spectra. A unit `(unit)` means the
//! unit in the row's `unit` column.

use crate::report::table::Column;

/// Conventions written into the Parquet metadata of the statistics and spectra tables.
pub const STATS_CONVENTIONS: [(&str, &str); 2] = [
    ("unit", "(unit) is the row's unit column: m, rad, kN or kN·m"),
    ("spectrum", "one-sided spectral density over angular frequency, (unit)^2 s/rad"),
];

/// `stats.csv`: case, response, position, unit, std, tz_s, expected_max, mean.
pub fn response_stats() -> Vec<Column> {
    vec![
        Column::text("case"),
        Column::text("response"),
        Column::text("position"),
        Column::text("unit"),
        Column::float("std", "(unit)"),
        Column::float("tz_s", "s"),
        Column::float("expected_max", "(unit)"),
        Column::float("mean", "(unit)"),
    ]
}

/// `spectra.csv`: case, response, position, omega_rad_s, density.
pub fn spectra() -> Vec<Column> {
    vec![
        Column::text("case"),
        Column::text("response"),
        Column::text("position"),
        Column::float("omega_rad_s", "rad/s"),
        Column::float("density", "(unit)^2 s/rad").distinct(),
    ]
}
