//! Result files: atomic writes, CSV tables and number formatting.
//!
//! Every output goes through [`write_atomic`]: the bytes are written to a uniquely named temporary
//! file in the target's directory, flushed to disk and renamed over the target. A run that fails
//! half-way therefore leaves either the previous file or no file, never a truncated one that looks
//! complete.
//!
//! Numbers are written with [`fmt_f64`], which is compact and round-trips exactly through
//! `str::parse::<f64>`. Complex values are written as two columns, either Cartesian
//! ([`fmt_c64`], headers from [`c64_header`]) or modulus and phase in degrees ([`fmt_c64_polar`],
//! headers from [`c64_polar_header`]).

use std::fmt;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::C64;
use crate::error::{Error, Result};

/// Writes `bytes` to `path` atomically, creating missing parent directories.
///
/// The data goes to a temporary file `.<name>.<pid>.<n>.tmp` in the same directory, is synced to
/// disk and then renamed over `path`, so readers see either the old content or the complete new
/// content. On any failure the temporary file is removed and the error names `path`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let file_name = path
        .file_name()
        .ok_or_else(|| Error::io(path, io::Error::new(io::ErrorKind::InvalidInput, "path has no file name")))?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;

    let (tmp_path, file) = create_temp(dir, &file_name.to_string_lossy())?;
    let registration = crate::report::interrupt::register(&tmp_path);
    let result = fill_and_rename(file, &tmp_path, path, bytes);
    if result.is_err() {
        // Best effort: the original error is what the caller needs to see.
        let _ = fs::remove_file(&tmp_path);
    }
    drop(registration);
    result.map_err(|e| Error::io(path, e))?;
    sync_dir(dir);
    Ok(())
}

/// Writes a UTF-8 string to `path` atomically (see [`write_atomic`]).
pub fn write_text_atomic(path: &Path, text: &str) -> Result<()> {
    write_atomic(path, text.as_bytes())
}

/// Creates a new, uniquely named temporary file in `dir` (never reusing an existing name).
fn create_temp(dir: &Path, name: &str) -> Result<(PathBuf, File)> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let pid = std::process::id();
    loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let tmp = dir.join(format!(".{name}.{pid}.{n}.tmp"));
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(file) => return Ok((tmp, file)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(Error::io(&tmp, e)),
        }
    }
}

/// Writes, syncs and closes the temporary file, then renames it over `target`.
fn fill_and_rename(mut file: File, tmp: &Path, target: &Path, bytes: &[u8]) -> io::Result<()> {
    file.write_all(bytes)?;
    file.sync_all()?;
    drop(file);
    fs::rename(tmp, target)
}

/// Makes the rename durable by syncing the directory entry (Unix only; best effort).
fn sync_dir(dir: &Path) {
    #[cfg(unix)]
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}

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

    /// Writes the table to `path` atomically (see [`write_atomic`]).
    pub fn write(&self, path: &Path) -> Result<()> {
        write_text_atomic(path, &self.to_string())
    }
}

impl fmt::Display for CsvTable {
    /// RFC 4180 CSV: header line first, `\n` line endings, a cell is quoted (with `"` doubled)
    /// when it contains a comma, a quote or a line break.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for record in std::iter::once(&self.header).chain(&self.rows) {
            for (i, cell) in record.iter().enumerate() {
                if i > 0 {
                    f.write_str(",")?;
                }
                if cell.contains([',', '"', '\n', '\r']) {
                    write!(f, "\"{}\"", cell.replace('"', "\"\""))?;
                } else {
                    f.write_str(cell)?;
                }
            }
            f.write_str("\n")?;
        }
        Ok(())
    }
}

/// Formats `x` in the shortest form that parses back to exactly the same `f64`.
///
/// Plain decimal for 1e-4 ≤ |x| < 1e15 and for zero (`0.25`, `-3`, `1500`), exponent form
/// otherwise (`1e-7`, `6.02214076e23`). Non-finite values are `NaN`, `inf` and `-inf`, which
/// `str::parse::<f64>` also accepts.
pub fn fmt_f64(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&a) { format!("{x}") } else { format!("{x:e}") }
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
        assert_eq!(fmt_f64(1500.0), "1500");
        assert_eq!(fmt_f64(1e-7), "1e-7");
        assert_eq!(fmt_f64(6.02214076e23), "6.02214076e23");
        assert_eq!(fmt_f64(f64::NAN), "NaN");
        assert_eq!(fmt_f64(f64::NEG_INFINITY).parse::<f64>().unwrap(), f64::NEG_INFINITY);
    }

    #[test]
    fn polar_phase_in_degrees() {
        let [m, p] = fmt_c64_polar(C64::new(0.0, -2.0));
        assert_eq!(m, "2");
        assert_eq!(p, "-90");
    }
}
