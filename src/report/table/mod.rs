//! Result tables streamed to disk: one typed schema, two formats (CSV and Apache Parquet).
//!
//! A [`TableWriter`] takes rows one at a time and writes them as they come, so the memory a
//! command needs does not grow with the size of its result. Both formats go through
//! [`crate::report::output::AtomicFile`]: the rows land in a hidden temporary file that is
//! renamed over the final name only by [`TableWriter::finish`]; a run that fails or is killed
//! mid-write leaves no partial file under the final name.
//!
//! * **CSV** (the default for small results): `csv::Writer`, floats in the shortest form that
//!   round-trips exactly (Ryū), a missing value is an empty field. CSV has no place for metadata,
//!   so units and conventions are in the column names and the command's docs.
//! * **Parquet** (large results; [`FormatChoice::Auto`] picks it above [`AUTO_PARQUET_ROWS`]
//!   rows): typed columns (UTF-8 text, `DOUBLE`, `INT64`), row groups of [`ROW_GROUP_ROWS`] rows,
//!   dictionary encoding where values repeat, Snappy pages. The file's key-value metadata carries
//!   the units of every column, the conventions and the provenance (see [`TableMeta`]). Why
//!   Parquet and why these crate features: see [`parquet_file`].
//!
//! Every float written must be finite: a NaN or infinity is an error naming the column, never a
//! value in a result file.

mod csv_file;
pub mod parquet_file;

use std::path::{Path, PathBuf};
use std::str::FromStr;

use sha2::Digest;

use crate::error::{Error, Result};
use crate::report::output::CsvTable;

/// Rows per Parquet row group: bounds the writer's buffers (≈ 15 MB for the transfer-function
/// table) while keeping groups large enough for good compression and fast scans.
pub const ROW_GROUP_ROWS: usize = 1 << 17;

/// Above this many rows [`FormatChoice::Auto`] writes Parquet instead of CSV.
pub const AUTO_PARQUET_ROWS: usize = 1_000_000;

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnType {
    /// UTF-8 text (labels, units).
    Text,
    /// A finite 64-bit float.
    Float,
    /// A 64-bit integer.
    Int,
}

/// One column: name, type, unit ("" if none), whether a value may be missing, and whether its
/// values repeat (Parquet dictionary-encodes those; values that rarely repeat, like computed
/// amplitudes, are stored plain, which is faster to write and no larger).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// Column name (the CSV header).
    pub name: String,
    /// What the column holds.
    pub kind: ColumnType,
    /// Unit of the values ("" if none).
    pub unit: String,
    /// Whether a value may be missing.
    pub nullable: bool,
    /// Whether values repeat often (dictionary-encoded in Parquet).
    pub repeats: bool,
}

impl Column {
    /// A text column.
    pub fn text(name: &str) -> Self {
        Column { name: name.into(), kind: ColumnType::Text, unit: String::new(), nullable: false, repeats: true }
    }

    /// A float column in `unit` (e.g. "s", "deg", or "see column unit").
    pub fn float(name: &str, unit: &str) -> Self {
        Column { name: name.into(), kind: ColumnType::Float, unit: unit.into(), nullable: false, repeats: true }
    }

    /// An integer column.
    pub fn int(name: &str) -> Self {
        Column { name: name.into(), kind: ColumnType::Int, unit: String::new(), nullable: false, repeats: true }
    }

    /// The same column, allowing [`Value::Missing`].
    pub fn nullable(self) -> Self {
        Column { nullable: true, ..self }
    }

    /// The same column, marked as holding mostly distinct values (no dictionary encoding).
    pub fn distinct(self) -> Self {
        Column { repeats: false, ..self }
    }
}

/// One cell of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value<'a> {
    /// A text cell.
    Text(&'a str),
    /// A finite float.
    Float(f64),
    /// An integer.
    Int(i64),
    /// No value (only in a nullable column).
    Missing,
}

/// The file format of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated text.
    Csv,
    /// Apache Parquet.
    Parquet,
}

impl Format {
    /// File extension without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::Parquet => "parquet",
        }
    }

    /// The format a file name asks for (`.csv`, `.parquet`/`.pq`), if any.
    pub fn from_path(path: &Path) -> Option<Format> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "csv" => Some(Format::Csv),
            "parquet" | "pq" => Some(Format::Parquet),
            _ => None,
        }
    }
}

/// The `--format` option: a format, or `auto` (CSV for small results, Parquet for large).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FormatChoice {
    /// CSV up to [`AUTO_PARQUET_ROWS`] rows, Parquet beyond.
    #[default]
    Auto,
    /// Always CSV.
    Csv,
    /// Always Parquet.
    Parquet,
}

impl FormatChoice {
    /// The format for a table of about `rows` rows.
    pub fn resolve(self, rows: usize) -> Format {
        match self {
            FormatChoice::Csv => Format::Csv,
            FormatChoice::Parquet => Format::Parquet,
            FormatChoice::Auto if rows > AUTO_PARQUET_ROWS => Format::Parquet,
            FormatChoice::Auto => Format::Csv,
        }
    }

    /// `dir/<stem>.<ext>` for a table of about `rows` rows.
    pub fn path_in(self, dir: &Path, stem: &str, rows: usize) -> (PathBuf, Format) {
        let f = self.resolve(rows);
        (dir.join(format!("{stem}.{}", f.extension())), f)
    }
}

impl FromStr for FormatChoice {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "auto" => Ok(FormatChoice::Auto),
            "csv" => Ok(FormatChoice::Csv),
            "parquet" | "pq" => Ok(FormatChoice::Parquet),
            _ => Err(format!("`{s}`: expected csv, parquet or auto")),
        }
    }
}

impl Format {
    /// `dir/<stem>.<ext>`.
    pub fn path_in(self, dir: &Path, stem: &str) -> PathBuf {
        dir.join(format!("{stem}.{}", self.extension()))
    }
}

/// Writes a small table held as text cells in `format`: CSV byte for byte as
/// [`CsvTable::write`], Parquet through [`TableWriter`] with `columns` (one per header column, same
/// names), each cell read by its column's type (a float cell, written by
/// [`crate::report::output::fmt_f64`], parses back to the same bits; an empty cell, and `NaN` in
/// a nullable float column, is [`Value::Missing`]).
pub fn write_text_table(
    table: &CsvTable,
    columns: Vec<Column>,
    path: &Path,
    format: Format,
    meta: &TableMeta,
) -> Result<()> {
    let names: Vec<String> = columns.iter().map(|c| c.name.clone()).collect();
    assert_eq!(names, table.header(), "the typed columns must be the table's header");
    if format == Format::Csv {
        return table.write(path);
    }
    let kinds: Vec<ColumnType> = columns.iter().map(|c| c.kind).collect();
    let nullable: Vec<bool> = columns.iter().map(|c| c.nullable).collect();
    let mut w = TableWriter::create(path, format, columns, meta)?;
    let mut row: Vec<Value> = Vec::with_capacity(kinds.len());
    for (i, cells) in table.rows().iter().enumerate() {
        row.clear();
        for ((cell, kind), name) in cells.iter().zip(&kinds).zip(&names) {
            let bad = || {
                Error::Numerical(format!(
                    "{}: row {}, column {name}: `{cell}` is not a {kind:?}",
                    path.display(),
                    i + 1
                ))
            };
            row.push(match kind {
                _ if cell.is_empty() && *kind != ColumnType::Text => Value::Missing,
                ColumnType::Float if cell == "NaN" && nullable[row.len()] => Value::Missing,
                ColumnType::Text => Value::Text(cell),
                ColumnType::Float => Value::Float(cell.parse().map_err(|_| bad())?),
                ColumnType::Int => Value::Int(cell.parse().map_err(|_| bad())?),
            });
        }
        w.write_row(&row)?;
    }
    w.finish().map(|_| ())
}

/// Where the tables of one command go: the output directory, the format and the provenance
/// written into every Parquet file.
#[derive(Debug, Clone)]
pub struct TableOut {
    /// Output directory.
    pub dir: PathBuf,
    /// File format of every table.
    pub format: Format,
    /// Where the results came from.
    pub provenance: Provenance,
}

impl TableOut {
    /// CSV tables in `dir` without provenance (the form of `floatbridge reproduce`'s outputs).
    pub fn csv(dir: &Path) -> Self {
        TableOut { dir: dir.to_path_buf(), format: Format::Csv, provenance: Provenance::default() }
    }

    /// `dir/<stem>.<ext>`.
    pub fn path(&self, stem: &str) -> PathBuf {
        self.format.path_in(&self.dir, stem)
    }

    /// Writes `table` as `dir/<stem>.<ext>` (see [`write_text_table`]), with `columns` and
    /// `conventions` in the Parquet metadata under the table name `stem`; returns the path.
    pub fn write(
        &self,
        stem: &str,
        table: &CsvTable,
        columns: Vec<Column>,
        conventions: &[(&str, &str)],
    ) -> Result<PathBuf> {
        let path = self.path(stem);
        let meta = TableMeta {
            table: stem.to_string(),
            conventions: conventions.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect(),
            provenance: self.provenance.clone(),
        };
        write_text_table(table, columns, &path, self.format, &meta)?;
        Ok(path)
    }
}

/// Where a result came from: program version, command line and the model file's SHA-256.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Provenance {
    /// `floatbridge <version>`.
    pub program: String,
    /// The command line, arguments separated by spaces.
    pub command_line: String,
    /// Model file path as given.
    pub model_file: String,
    /// SHA-256 of the model file's bytes (hex), empty if there is no model file.
    pub model_sha256: String,
}

impl Provenance {
    /// Provenance of this process reading `model` (hashes the file).
    pub fn of_run(model: Option<&Path>) -> Result<Self> {
        let (model_file, model_sha256) = match model {
            Some(p) => {
                let bytes = std::fs::read(p).map_err(|e| Error::io(p, e))?;
                (p.display().to_string(), hex(&sha2::Sha256::digest(&bytes)))
            }
            None => (String::new(), String::new()),
        };
        Ok(Provenance {
            program: format!("floatbridge {}", env!("CARGO_PKG_VERSION")),
            command_line: std::env::args().collect::<Vec<_>>().join(" "),
            model_file,
            model_sha256,
        })
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// What a table file says about itself (Parquet key-value metadata, keys `floatbridge.*`).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct TableMeta {
    /// Table name, e.g. `rao`.
    pub table: String,
    /// Conventions as (key, text), e.g. ("time_dependence", "e^{+iωt} …").
    pub conventions: Vec<(String, String)>,
    /// Where the result came from.
    pub provenance: Provenance,
}

impl TableMeta {
    /// The key-value pairs: table, units (a JSON object column → unit), conventions, provenance.
    pub fn key_values(&self, columns: &[Column]) -> Vec<(String, String)> {
        let units: serde_json::Map<String, serde_json::Value> =
            columns.iter().map(|c| (c.name.clone(), serde_json::Value::String(c.unit.clone()))).collect();
        let p = &self.provenance;
        let mut kv = vec![
            ("floatbridge.table".to_string(), self.table.clone()),
            ("floatbridge.units".to_string(), serde_json::Value::Object(units).to_string()),
        ];
        kv.extend(self.conventions.iter().map(|(k, v)| (format!("floatbridge.convention.{k}"), v.clone())));
        kv.extend([
            ("floatbridge.program".to_string(), p.program.clone()),
            ("floatbridge.command_line".to_string(), p.command_line.clone()),
            ("floatbridge.model_file".to_string(), p.model_file.clone()),
            ("floatbridge.model_sha256".to_string(), p.model_sha256.clone()),
        ]);
        kv
    }
}

/// A table being written row by row; nothing appears under the final name before
/// [`TableWriter::finish`].
pub struct TableWriter {
    sink: Sink,
    columns: Vec<Column>,
    path: PathBuf,
    rows: u64,
}

enum Sink {
    Csv(Box<csv_file::CsvSink>),
    Parquet(Box<parquet_file::ParquetSink>),
}

impl TableWriter {
    /// Starts a table at `path` in `format` with these columns.
    pub fn create(path: &Path, format: Format, columns: Vec<Column>, meta: &TableMeta) -> Result<Self> {
        let sink = match format {
            Format::Csv => Sink::Csv(Box::new(csv_file::CsvSink::create(path, &columns)?)),
            Format::Parquet => Sink::Parquet(Box::new(parquet_file::ParquetSink::create(path, &columns, meta)?)),
        };
        Ok(TableWriter { sink, columns, path: path.to_path_buf(), rows: 0 })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends one row: one value per column, of the column's type.
    pub fn write_row(&mut self, row: &[Value]) -> Result<()> {
        self.check(row)?;
        match &mut self.sink {
            Sink::Csv(s) => s.write_row(row),
            Sink::Parquet(s) => s.write_row(row),
        }?;
        self.rows += 1;
        Ok(())
    }

    /// Writes the rest, syncs and renames the file to its final name; returns the row count.
    pub fn finish(self) -> Result<u64> {
        match self.sink {
            Sink::Csv(s) => s.finish(),
            Sink::Parquet(s) => s.finish(),
        }?;
        Ok(self.rows)
    }

    fn check(&self, row: &[Value]) -> Result<()> {
        let file = || self.path.display().to_string();
        if row.len() != self.columns.len() {
            let msg = format!("row {} has {} values for {} columns", self.rows + 1, row.len(), self.columns.len());
            return Err(Error::input(file(), "(row)", msg));
        }
        for (c, v) in self.columns.iter().zip(row) {
            let ok = match (c.kind, v) {
                (_, Value::Missing) => c.nullable,
                (ColumnType::Float, Value::Float(x)) => {
                    if !x.is_finite() {
                        let msg = format!("row {}: non-finite value {x}", self.rows + 1);
                        return Err(Error::Numerical(format!("{}: column {}: {msg}", file(), c.name)));
                    }
                    true
                }
                (ColumnType::Text, Value::Text(_)) | (ColumnType::Int, Value::Int(_)) => true,
                _ => false,
            };
            if !ok {
                let msg = format!("row {}: {v:?} does not fit a {:?} column", self.rows + 1, c.kind);
                return Err(Error::input(file(), c.name.clone(), msg));
            }
        }
        Ok(())
    }
}
