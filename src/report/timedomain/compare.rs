//! The comparison tables of the time-domain checks with the frequency domain: `compare`,
//! `regular`, `decay` and `decay_summary`.

use super::TIME_CONVENTIONS;
use crate::error::Result;
use crate::report::output::{CsvTable, fmt_f64};
use crate::report::table::{Column, TableOut};
use crate::timedomain::verify::{DecayComparison, RegularComparison, SeaStateComparison};
use std::f64::consts::SQRT_2;
use std::path::PathBuf;

const COMPARE_HEADER: [&str; 14] = [
    "case",
    "response",
    "position",
    "unit",
    "fd_std",
    "fd_std_full",
    "td_std",
    "ratio",
    "sampling_error",
    "z",
    "fd_mean",
    "td_mean",
    "fd_tz_s",
    "td_tz_s",
];

/// `compare.csv` (or `.parquet`, see [`TableOut`]) of a sea-state check; returns its path.
pub fn write_sea_comparison(out: &TableOut, case: &str, c: &SeaStateComparison) -> Result<PathBuf> {
    let mut cmp = CsvTable::new(COMPARE_HEADER);
    for (resp, row) in c.responses.iter().zip(&c.rows) {
        cmp.push_row([
            case.to_string(),
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(row.fd_std),
            fmt_f64(row.fd_std_full),
            fmt_f64(row.td_std),
            fmt_f64(row.ratio()),
            fmt_f64(row.sampling_error),
            fmt_f64(row.z()),
            fmt_f64(row.fd_mean),
            fmt_f64(row.td_mean),
            fmt_f64(row.fd_tz_s),
            fmt_f64(row.td_tz_s),
        ]);
    }
    out.write("compare", &cmp, compare_columns(), &TIME_CONVENTIONS)
}

/// `regular.csv` (amplitudes and phases) and `compare.csv` (as stds: amplitude/√2) (or
/// `.parquet`, see [`TableOut`]) of a regular-wave check labelled `label`; returns their paths
/// in that order.
pub fn write_regular_comparison(
    out: &TableOut,
    label: &str,
    period: f64,
    c: &RegularComparison,
) -> Result<[PathBuf; 2]> {
    let mut reg = CsvTable::new([
        "response",
        "position",
        "unit",
        "fd_amplitude",
        "td_amplitude",
        "ratio",
        "fd_phase_deg",
        "td_phase_deg",
    ]);
    let mut cmp = CsvTable::new(COMPARE_HEADER);
    for ((resp, row), st) in c.responses.iter().zip(&c.rows).zip(&c.stats) {
        reg.push_row([
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(row.fd.norm()),
            fmt_f64(row.td.norm()),
            fmt_f64(row.ratio()),
            fmt_f64(row.fd.arg().to_degrees()),
            fmt_f64(row.td.arg().to_degrees()),
        ]);
        cmp.push_row([
            label.to_string(),
            resp.quantity.name().into(),
            resp.position.clone(),
            resp.unit().into(),
            fmt_f64(row.fd.norm() / SQRT_2),
            fmt_f64(row.fd_full.norm() / SQRT_2),
            fmt_f64(st.std),
            fmt_f64(st.std * SQRT_2 / row.fd.norm()),
            "0".into(),
            "NaN".into(),
            "0".into(),
            fmt_f64(st.mean),
            fmt_f64(period),
            fmt_f64(st.tz_s),
        ]);
    }
    let regular_columns = vec![
        Column::text("response"),
        Column::text("position"),
        Column::text("unit"),
        Column::float("fd_amplitude", "(unit)"),
        Column::float("td_amplitude", "(unit)"),
        Column::float("ratio", ""),
        Column::float("fd_phase_deg", "deg"),
        Column::float("td_phase_deg", "deg"),
    ];
    let regular = out.write("regular", &reg, regular_columns, &TIME_CONVENTIONS)?;
    Ok([regular, out.write("compare", &cmp, compare_columns(), &TIME_CONVENTIONS)?])
}

/// `decay.csv` (the record) and `decay_summary.csv` (or `.parquet`, see [`TableOut`]) of a decay
/// check; returns their paths in that order.
pub fn write_decay(out: &TableOut, c: &DecayComparison) -> Result<[PathBuf; 2]> {
    let mut rec = CsvTable::new(["time_s", "amplitude"]);
    for (s, t) in c.record.time.iter().enumerate() {
        rec.push_row([fmt_f64(*t), fmt_f64(c.record.responses[(s, 0)])]);
    }
    let record_columns = vec![Column::float("time_s", "s"), Column::float("amplitude", "(mode)").distinct()];
    let record = out.write("decay", &rec, record_columns, &TIME_CONVENTIONS)?;
    let mut sum = CsvTable::new([
        "label",
        "modal_period_s",
        "modal_damped_period_s",
        "td_period_s",
        "modal_damping_ratio",
        "td_damping_ratio",
        "cycles",
    ]);
    let (m, e) = (&c.mode, &c.estimate);
    sum.push_row([
        m.label.clone(),
        fmt_f64(m.period),
        fmt_f64(m.damped_period),
        fmt_f64(e.period),
        fmt_f64(m.damping_ratio),
        fmt_f64(e.damping_ratio),
        e.cycles.to_string(),
    ]);
    let summary_columns = vec![
        Column::text("label"),
        Column::float("modal_period_s", "s"),
        Column::float("modal_damped_period_s", "s"),
        Column::float("td_period_s", "s"),
        Column::float("modal_damping_ratio", ""),
        Column::float("td_damping_ratio", ""),
        Column::int("cycles"),
    ];
    Ok([record, out.write("decay_summary", &sum, summary_columns, &TIME_CONVENTIONS)?])
}

/// The columns of `compare.csv` (`z` is missing in Parquet, `NaN` in CSV, for a regular wave).
fn compare_columns() -> Vec<Column> {
    let mut c = vec![Column::text("case"), Column::text("response"), Column::text("position"), Column::text("unit")];
    c.extend(["fd_std", "fd_std_full", "td_std"].map(|n| Column::float(n, "(unit)")));
    c.extend([Column::float("ratio", ""), Column::float("sampling_error", ""), Column::float("z", "").nullable()]);
    c.extend(["fd_mean", "td_mean"].map(|n| Column::float(n, "(unit)")));
    c.extend(["fd_tz_s", "td_tz_s"].map(|n| Column::float(n, "s")));
    c
}
