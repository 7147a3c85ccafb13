//! The Parquet side of [`super::TableWriter`], and why Parquet.
//!
//! **Why Parquet.** The large results are flat tables (the 181-direction RAO table has 5.3 M
//! rows). Parquet stores them typed and column by column, so the repeated labels, directions and
//! periods cost almost nothing (dictionary + run-length encoding) and the doubles are stored as
//! their 8 bytes, exact. pandas, polars, DuckDB, Spark and Arrow read it directly. NetCDF/HDF5
//! (as Capytaine writes) would suit an n-dimensional array better, but needs the C HDF5 library
//! at build time and is read by fewer tabular tools.
//!
//! **Why these crate features.** `parquet` with `default-features = false` and only `snap`: the
//! low-level column-writer API (`SerializedFileWriter` → row group → typed column writer) needs
//! neither `arrow` (≈ 20 crates, the largest part of the default build), nor async/object-store,
//! nor the C-built codecs (zstd, lz4, brotli compile C or large Rust code). Snappy is pure Rust,
//! fast, and what most Parquet writers use by default. The whole addition is 19 small crates.
//!
//! Layout: columns are buffered for one row group of [`super::ROW_GROUP_ROWS`] rows and then
//! written; min/max statistics per column chunk (not per page: fewer to compute, and a reader
//! skips row groups with them all the same); columns marked [`super::Column::distinct`] are stored
//! plain instead of trying a dictionary first; a nullable column carries definition levels (0 = missing). Text values are shared
//! with the previous row's buffer when equal (the tables repeat labels row after row), so the
//! buffers hold one allocation per distinct run, not one per cell.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use parquet::basic::{Compression, LogicalType, Repetition, Type as PhysicalType};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::schema::types::ColumnPath;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;

use super::{Column, ColumnType, ROW_GROUP_ROWS, TableMeta, Value};
use crate::error::{Error, Result};
use crate::report::output::AtomicFile;

/// One column's values for the current row group.
enum Buffer {
    Text(Vec<ByteArray>),
    Float(Vec<f64>),
    Int(Vec<i64>),
}

struct ColumnBuffer {
    values: Buffer,
    /// Definition levels (nullable columns only).
    def: Option<Vec<i16>>,
    /// Address and length of the last text value pushed: the same `&str` again (a label taken
    /// from the same response row after row) is recognised without comparing bytes.
    last_text: (usize, usize),
}

pub(super) struct ParquetSink {
    writer: SerializedFileWriter<AtomicFile>,
    columns: Vec<ColumnBuffer>,
    rows: usize,
    path: PathBuf,
}

fn pq_err(path: &Path, e: parquet::errors::ParquetError) -> Error {
    Error::io(path, std::io::Error::other(e.to_string()))
}

/// The Parquet schema of `columns`: UTF-8 byte arrays, doubles, 64-bit integers.
fn schema(columns: &[Column]) -> parquet::errors::Result<Type> {
    let fields = columns
        .iter()
        .map(|c| {
            let (physical, logical) = match c.kind {
                ColumnType::Text => (PhysicalType::BYTE_ARRAY, Some(LogicalType::String)),
                ColumnType::Float => (PhysicalType::DOUBLE, None),
                ColumnType::Int => (PhysicalType::INT64, None),
            };
            let rep = if c.nullable { Repetition::OPTIONAL } else { Repetition::REQUIRED };
            Type::primitive_type_builder(&c.name, physical)
                .with_logical_type(logical)
                .with_repetition(rep)
                .build()
                .map(Arc::new)
        })
        .collect::<parquet::errors::Result<Vec<_>>>()?;
    Type::group_type_builder("floatbridge").with_fields(fields).build()
}

impl ParquetSink {
    pub(super) fn create(path: &Path, columns: &[Column], meta: &TableMeta) -> Result<Self> {
        let kv = meta.key_values(columns).into_iter().map(|(k, v)| KeyValue::new(k, v)).collect();
        let mut props = WriterProperties::builder()
            .set_compression(Compression::SNAPPY)
            .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
            .set_statistics_enabled(EnabledStatistics::Chunk)
            .set_key_value_metadata(Some(kv));
        for c in columns.iter().filter(|c| !c.repeats) {
            let path = ColumnPath::from(c.name.as_str());
            props = props
                .set_column_dictionary_enabled(path.clone(), false)
                .set_column_statistics_enabled(path, EnabledStatistics::None);
        }
        let props = props.build();
        let schema = schema(columns).map_err(|e| pq_err(path, e))?;
        let file = AtomicFile::create(path)?;
        let writer = SerializedFileWriter::new(file, Arc::new(schema), Arc::new(props)).map_err(|e| pq_err(path, e))?;
        let columns = columns
            .iter()
            .map(|c| ColumnBuffer {
                values: match c.kind {
                    ColumnType::Text => Buffer::Text(Vec::new()),
                    ColumnType::Float => Buffer::Float(Vec::new()),
                    ColumnType::Int => Buffer::Int(Vec::new()),
                },
                def: c.nullable.then(Vec::new),
                last_text: (0, 0),
            })
            .collect();
        Ok(ParquetSink { writer, columns, rows: 0, path: path.to_path_buf() })
    }

    /// Buffers a row (already checked against the schema) and writes a full row group.
    pub(super) fn write_row(&mut self, row: &[Value]) -> Result<()> {
        for (col, v) in self.columns.iter_mut().zip(row) {
            if let Some(def) = &mut col.def {
                def.push(i16::from(*v != Value::Missing));
            }
            match (&mut col.values, v) {
                (Buffer::Text(b), Value::Text(s)) => {
                    let key = (s.as_ptr() as usize, s.len());
                    let same = b.last().is_some_and(|last| key == col.last_text || last.data() == s.as_bytes());
                    let cell = if same { b[b.len() - 1].clone() } else { ByteArray::from(*s) };
                    col.last_text = key;
                    b.push(cell);
                }
                (Buffer::Float(b), Value::Float(x)) => b.push(*x),
                (Buffer::Int(b), Value::Int(i)) => b.push(*i),
                _ => {}
            }
        }
        self.rows += 1;
        if self.rows == ROW_GROUP_ROWS {
            self.flush_group()?;
        }
        Ok(())
    }

    fn flush_group(&mut self) -> Result<()> {
        if self.rows == 0 {
            return Ok(());
        }
        let path = self.path.clone();
        let e = |e| pq_err(&path, e);
        let mut group = self.writer.next_row_group().map_err(e)?;
        for col in &mut self.columns {
            let Some(mut w) = group.next_column().map_err(e)? else { break };
            let def = col.def.as_deref();
            match &mut col.values {
                Buffer::Text(b) => w.typed::<ByteArrayType>().write_batch(b, def, None).map(|_| b.clear()),
                Buffer::Float(b) => w.typed::<DoubleType>().write_batch(b, def, None).map(|_| b.clear()),
                Buffer::Int(b) => w.typed::<Int64Type>().write_batch(b, def, None).map(|_| b.clear()),
            }
            .map_err(e)?;
            if let Some(d) = &mut col.def {
                d.clear();
            }
            w.close().map_err(e)?;
        }
        group.close().map_err(e)?;
        self.rows = 0;
        Ok(())
    }

    /// Writes the last row group and the footer, then commits the file.
    pub(super) fn finish(mut self) -> Result<()> {
        self.flush_group()?;
        let path = self.path.clone();
        self.writer.into_inner().map_err(|e| pq_err(&path, e))?.commit()
    }
}
