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
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use parquet::basic::{Compression, LogicalType, Repetition, Type as PhysicalType};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::ColumnPath;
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
    /// The group being filled.
    columns: Vec<ColumnBuffer>,
    rows: usize,
    path: PathBuf,
    /// Full groups to the encoder thread; emptied buffers come back on `recycled`.
    groups: Option<SyncSender<Vec<ColumnBuffer>>>,
    recycled: Receiver<Vec<ColumnBuffer>>,
    encoder: Option<JoinHandle<Result<AtomicFile>>>,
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
    /// Starts the file; row groups are encoded and compressed on a second thread while the next
    /// group is filled (at most two groups in flight), so encoding overlaps producing the rows.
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
        let (groups, incoming) = sync_channel::<Vec<ColumnBuffer>>(1);
        let (give_back, recycled) = sync_channel::<Vec<ColumnBuffer>>(2);
        let thread_path = path.to_path_buf();
        let encoder = std::thread::Builder::new()
            .name("parquet-encoder".into())
            .spawn(move || encode_groups(writer, incoming, give_back, &thread_path))
            .map_err(|e| Error::io(path, e))?;
        Ok(ParquetSink {
            columns: empty_buffers(columns),
            rows: 0,
            path: path.to_path_buf(),
            groups: Some(groups),
            recycled,
            encoder: Some(encoder),
        })
    }

    /// Buffers a row (already checked against the schema) and hands on a full row group.
    pub(super) fn write_row(&mut self, row: &[Value]) -> Result<()> {
        for (col, v) in self.columns.iter_mut().zip(row) {
            col.push(v);
        }
        self.rows += 1;
        if self.rows == ROW_GROUP_ROWS {
            self.send_group()?;
        }
        Ok(())
    }

    fn send_group(&mut self) -> Result<()> {
        if self.rows == 0 {
            return Ok(());
        }
        let fresh = match self.recycled.try_recv() {
            Ok(b) => b,
            Err(_) => self.columns.iter().map(ColumnBuffer::empty_like).collect(),
        };
        let full = std::mem::replace(&mut self.columns, fresh);
        self.rows = 0;
        let sent = self.groups.as_ref().is_some_and(|tx| tx.send(full).is_ok());
        if sent { Ok(()) } else { Err(self.encoder_failure()) }
    }

    /// The encoder thread's error (it stopped early).
    fn encoder_failure(&mut self) -> Error {
        self.groups = None;
        match self.encoder.take().map(JoinHandle::join) {
            Some(Ok(Err(e))) => e,
            _ => Error::io(&self.path, std::io::Error::other("parquet encoder thread stopped")),
        }
    }

    /// Writes the last row group and the footer, then commits the file.
    pub(super) fn finish(mut self) -> Result<()> {
        self.send_group()?;
        self.groups = None;
        match self.encoder.take().map(JoinHandle::join) {
            Some(Ok(file)) => file?.commit(),
            _ => Err(Error::io(&self.path, std::io::Error::other("parquet encoder thread panicked"))),
        }
    }
}

impl Drop for ParquetSink {
    /// An abandoned table: stop the encoder (its temporary file is removed with it).
    fn drop(&mut self) {
        self.groups = None;
        if let Some(h) = self.encoder.take() {
            let _ = h.join();
        }
    }
}

fn empty_buffers(columns: &[Column]) -> Vec<ColumnBuffer> {
    columns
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
        .collect()
}

impl ColumnBuffer {
    fn empty_like(&self) -> Self {
        let values = match &self.values {
            Buffer::Text(_) => Buffer::Text(Vec::new()),
            Buffer::Float(_) => Buffer::Float(Vec::new()),
            Buffer::Int(_) => Buffer::Int(Vec::new()),
        };
        ColumnBuffer { values, def: self.def.as_ref().map(|_| Vec::new()), last_text: (0, 0) }
    }

    fn push(&mut self, v: &Value) {
        if let Some(def) = &mut self.def {
            def.push(i16::from(*v != Value::Missing));
        }
        match (&mut self.values, v) {
            (Buffer::Text(b), Value::Text(s)) => {
                let key = (s.as_ptr() as usize, s.len());
                let same = b.last().is_some_and(|last| key == self.last_text || last.data() == s.as_bytes());
                let cell = if same { b[b.len() - 1].clone() } else { ByteArray::from(*s) };
                self.last_text = key;
                b.push(cell);
            }
            (Buffer::Float(b), Value::Float(x)) => b.push(*x),
            (Buffer::Int(b), Value::Int(i)) => b.push(*i),
            _ => {}
        }
    }

    fn clear(&mut self) {
        match &mut self.values {
            Buffer::Text(b) => b.clear(),
            Buffer::Float(b) => b.clear(),
            Buffer::Int(b) => b.clear(),
        }
        if let Some(d) = &mut self.def {
            d.clear();
        }
        self.last_text = (0, 0);
    }
}

/// The encoder thread: writes each row group it receives, then the footer; returns the file.
fn encode_groups(
    mut writer: SerializedFileWriter<AtomicFile>,
    incoming: Receiver<Vec<ColumnBuffer>>,
    give_back: SyncSender<Vec<ColumnBuffer>>,
    path: &Path,
) -> Result<AtomicFile> {
    let e = |e| pq_err(path, e);
    for mut columns in incoming {
        let mut group = writer.next_row_group().map_err(e)?;
        for col in &mut columns {
            let Some(mut w) = group.next_column().map_err(e)? else { break };
            let def = col.def.as_deref();
            match &col.values {
                Buffer::Text(b) => w.typed::<ByteArrayType>().write_batch(b, def, None),
                Buffer::Float(b) => w.typed::<DoubleType>().write_batch(b, def, None),
                Buffer::Int(b) => w.typed::<Int64Type>().write_batch(b, def, None),
            }
            .map_err(e)?;
            w.close().map_err(e)?;
            col.clear();
        }
        group.close().map_err(e)?;
        let _ = give_back.try_send(columns);
    }
    writer.into_inner().map_err(e)
}
