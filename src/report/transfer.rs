//! The result model of complex transfer functions (RAOs): one tidy table, one row per
//! (response, position, direction, period).
//!
//! Columns (the layout of `rao.csv`): `response`, `position`, `direction_deg` (direction the waves
//! travel towards, degrees counter-clockwise from global X, the model's `direction_offset`
//! included), `period_s`, `omega_rad_s`, `amplitude` (modulus per metre of wave amplitude, in the
//! row's `unit` per m), `phase_deg` (argument in degrees, (−180°, 180°], with x(t) = Re\[X e^{+iωt}\]
//! a positive phase leads the incident crest at the global origin), `unit`.
//!
//! Rows are grouped by direction, then response, then period ascending (ω descending). Grouping
//! by direction is what lets a command solve a few directions at a time and write them straight
//! away ([`write_rows`] per chunk): the file is the same whether it was written in one go from the
//! whole result or chunk by chunk.

use std::path::Path;

use crate::error::Result;
use crate::frequency::response::Response;
use crate::frequency::solve::DirectionalTransfer;
use crate::report::table::{Column, Format, Provenance, TableMeta, TableWriter, Value};

/// The columns of the transfer-function table.
pub fn columns() -> Vec<Column> {
    vec![
        Column::text("response"),
        Column::text("position"),
        Column::float("direction_deg", "deg"),
        Column::float("period_s", "s"),
        Column::float("omega_rad_s", "rad/s"),
        Column::float("amplitude", "(unit)/m").distinct(),
        Column::float("phase_deg", "deg").distinct(),
        Column::text("unit"),
    ]
}

/// Table metadata: the conventions of [`columns`] and the run's provenance.
pub fn meta(table: &str, provenance: Provenance) -> TableMeta {
    let conventions = [
        ("time_dependence", "x(t) = Re[X exp(+i omega t)]; phase_deg = arg X, positive leads"),
        ("phase_reference", "incident wave crest at the global origin"),
        ("direction", "direction the waves travel towards, deg counter-clockwise from global X"),
        ("angles", "degrees (rotations in the unit column, directions and phases in deg)"),
        ("amplitude", "modulus per metre of wave amplitude, in the row's unit per m"),
        ("row_order", "direction, then response, then period ascending"),
    ];
    TableMeta {
        table: table.into(),
        conventions: conventions.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect(),
        provenance,
    }
}

/// Number of rows of a table of these dimensions.
pub fn row_count(n_responses: usize, n_directions: usize, n_omegas: usize) -> usize {
    n_responses * n_directions * n_omegas
}

/// Writes the rows of `rao` (any subset of directions) in the table's order.
pub fn write_rows(w: &mut TableWriter, responses: &[Response], rao: &DirectionalTransfer) -> Result<()> {
    for (j, th) in rao.directions.iter().enumerate() {
        let deg = th.to_degrees();
        for (r, resp) in responses.iter().enumerate() {
            let (name, unit) = (resp.quantity.name(), resp.unit());
            for (w_rad, vals) in rao.omegas.iter().zip(&rao.values).rev() {
                let h = vals[(r, j)];
                w.write_row(&[
                    Value::Text(name),
                    Value::Text(&resp.position),
                    Value::Float(deg),
                    Value::Float(2.0 * std::f64::consts::PI / w_rad),
                    Value::Float(*w_rad),
                    Value::Float(h.norm()),
                    Value::Float(h.arg().to_degrees()),
                    Value::Text(unit),
                ])?;
            }
        }
    }
    Ok(())
}

/// A whole in-memory result as a table (the in-memory path; commands stream with [`write_rows`]).
pub struct TransferTable<'a> {
    /// The responses (rows of each matrix of `rao`).
    pub responses: &'a [Response],
    /// The transfer functions.
    pub rao: &'a DirectionalTransfer,
    /// What the file says about itself (Parquet metadata).
    pub meta: TableMeta,
}

impl TransferTable<'_> {
    /// Writes the table atomically in the format the extension names (CSV unless `.parquet`).
    pub fn write(&self, path: &Path) -> Result<u64> {
        let format = Format::from_path(path).unwrap_or(Format::Csv);
        let mut w = TableWriter::create(path, format, columns(), &self.meta)?;
        write_rows(&mut w, self.responses, self.rao)?;
        w.finish()
    }
}
