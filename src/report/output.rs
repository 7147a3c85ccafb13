//! Result files: atomic writes, CSV tables and number formatting.
//!
//! Every output goes through [`write_atomic`] (defined in [`crate::io::atomic`], below every
//! stage, and re-exported here): the bytes are written to a uniquely named temporary file in the
//! target's directory, flushed to disk and renamed over the target. A run that fails half-way
//! therefore leaves either the previous file or no file, never a truncated one that looks
//! complete.
//!
//! Large tables are streamed into an [`AtomicFile`] (see [`crate::report::table`]); small
//! in-memory ones use [`CsvTable`]. Both write through `csv::Writer`. Numbers are written with
//! [`fmt_f64`] (Ryū, as `csv::Writer` does), which is compact and round-trips exactly through
//! `str::parse::<f64>`. Complex values are written as two columns, either Cartesian
//! ([`fmt_c64`], headers from [`c64_header`]) or modulus and phase in degrees ([`fmt_c64_polar`],
//! headers from [`c64_polar_header`]).

use std::fmt;
use std::io::Write;
use std::path::Path;

use crate::C64;
use crate::error::{Error, Result};
pub use crate::io::atomic::{AtomicFile, write_atomic, write_text_atomic};

/// An in-memory CSV table with a fixed header; every row has exactly one cell per column.
///
/// Cells are strings so that a table can mix labels and numbers; format numbers with
/// [`fmt_f64`], [`fmt_c64`] or [`fmt_c64_polar`]. Output follows RFC 4180 (see the `Display` impl).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CsvTable {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl CsvTable {
    /// An empty table with the given column names.
    pub fn new<I, S>(header: I) -> Self
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        CsvTable { header: header.into_iter().map(Into::into).collect(), rows: Vec::new() }
    }

    /// Appends a row.
    ///
    /// # Panics
    /// If the row does not have one cell per header column (a programming error, not a data error).
    pub fn push_row<I, S>(&mut self, cells: I)
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        let row: Vec<String> = cells.into_iter().map(Into::into).collect();
        assert_eq!(
            row.len(),
            self.header.len(),
            "CSV row has {} cells but the header has {} columns",
            row.len(),
            self.header.len()
        );
        self.rows.push(row);
    }

    /// Column names.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// Data rows (without the header).
    pub fn rows(&self) -> &[Vec<String>] {
        &self.rows
    }

    /// Writes the table to `path` atomically through `csv::Writer` (see [`AtomicFile`]).
    pub fn write(&self, path: &Path) -> Result<()> {
        let mut w = csv_writer(AtomicFile::create(path)?);
        for record in std::iter::once(&self.header).chain(&self.rows) {
            w.write_record(record).map_err(|e| Error::io(path, e.into()))?;
        }
        w.into_inner().map_err(|e| Error::io(path, e.into_error()))?.commit()
    }
}

impl fmt::Display for CsvTable {
    /// RFC 4180 CSV as written by `csv::Writer`: header line first, `\n` line endings, a cell is
    /// quoted (with `"` doubled) when it contains a comma, a quote or a line break.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut w = csv_writer(Vec::new());
        for record in std::iter::once(&self.header).chain(&self.rows) {
            w.write_record(record).map_err(|_| fmt::Error)?;
        }
        let bytes = w.into_inner().map_err(|_| fmt::Error)?;
        f.write_str(std::str::from_utf8(&bytes).map_err(|_| fmt::Error)?)
    }
}

/// The CSV dialect of every result table: comma-separated, `\n` line endings, quotes only where
/// needed.
pub fn csv_writer<W: Write>(inner: W) -> csv::Writer<W> {
    csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(inner)
}

/// Formats `x` in the shortest form that parses back to exactly the same `f64` (the Ryū
/// algorithm, as `csv::Writer` formats floats).
///
/// Plain decimal for 1e-5 ≤ |x| < 1e16 and for zero (`0.25`, `-3.0`, `1500.0`), exponent form
/// otherwise (`1e-7`, `6.02214076e23`). Non-finite values are `NaN`, `inf` and `-inf`, which
/// `str::parse::<f64>` also accepts.
pub fn fmt_f64(x: f64) -> String {
    ryu::Buffer::new().format(x).to_string()
}

/// Real and imaginary parts of `z`, each formatted with [`fmt_f64`].
pub fn fmt_c64(z: C64) -> [String; 2] {
    [fmt_f64(z.re), fmt_f64(z.im)]
}

/// Modulus and phase of `z` (phase in degrees, in (−180°, 180°], with the e^{+iωt} convention
/// a positive phase means the quantity leads), each formatted with [`fmt_f64`].
pub fn fmt_c64_polar(z: C64) -> [String; 2] {
    [fmt_f64(z.norm()), fmt_f64(z.arg().to_degrees())]
}

/// Column names `<name>_re`, `<name>_im` matching [`fmt_c64`].
pub fn c64_header(name: &str) -> [String; 2] {
    [format!("{name}_re"), format!("{name}_im")]
}

/// Column names `<name>_abs`, `<name>_phase_deg` matching [`fmt_c64_polar`].
pub fn c64_polar_header(name: &str) -> [String; 2] {
    [format!("{name}_abs"), format!("{name}_phase_deg")]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmt_f64_round_trips_and_is_compact() {
        let values = [
            0.0,
            -0.0,
            1.0,
            -3.0,
            0.1,
            1.0 / 3.0,
            1e-4,
            9.99e-5,
            1e-300,
            5e-324,
            1e15,
            123456.789,
            f64::MAX,
            f64::MIN_POSITIVE,
            -2.5e-9,
            std::f64::consts::PI,
        ];
        for &v in &values {
            let s = fmt_f64(v);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v} -> {s}");
        }
        assert_eq!(fmt_f64(0.25), "0.25");
        assert_eq!(fmt_f64(1500.0), "1500.0");
        assert_eq!(fmt_f64(1e-7), "1e-7");
        assert_eq!(fmt_f64(6.02214076e23), "6.02214076e23");
        assert_eq!(fmt_f64(f64::NAN), "NaN");
        assert_eq!(fmt_f64(f64::NEG_INFINITY).parse::<f64>().unwrap(), f64::NEG_INFINITY);
    }

    #[test]
    fn polar_phase_in_degrees() {
        let [m, p] = fmt_c64_polar(C64::new(0.0, -2.0));
        assert_eq!(m, "2.0");
        assert_eq!(p, "-90.0");
    }
}
