//! The CSV side of [`super::TableWriter`]: `csv::Writer` over an [`AtomicFile`].

use std::path::{Path, PathBuf};

use super::{Column, Value};
use crate::error::{Error, Result};
use crate::report::output::{AtomicFile, csv_writer};

pub(super) struct CsvSink {
    writer: csv::Writer<AtomicFile>,
    path: PathBuf,
    ryu: ryu::Buffer,
}

impl CsvSink {
    /// Starts the file and writes the header line.
    pub(super) fn create(path: &Path, columns: &[Column]) -> Result<Self> {
        let mut writer = csv_writer(AtomicFile::create(path)?);
        writer.write_record(columns.iter().map(|c| c.name.as_str())).map_err(|e| Error::io(path, e.into()))?;
        Ok(CsvSink { writer, path: path.to_path_buf(), ryu: ryu::Buffer::new() })
    }

    pub(super) fn write_row(&mut self, row: &[Value]) -> Result<()> {
        let err = |e: csv::Error| Error::io(&self.path, e.into());
        for v in row {
            match v {
                Value::Text(s) => self.writer.write_field(s),
                Value::Float(x) => self.writer.write_field(self.ryu.format(*x)),
                Value::Int(i) => self.writer.write_field(i.to_string()),
                Value::Missing => self.writer.write_field(""),
            }
            .map_err(err)?;
        }
        self.writer.write_record(None::<&[u8]>).map_err(err)
    }

    pub(super) fn finish(self) -> Result<()> {
        let file = self.writer.into_inner().map_err(|e| Error::io(&self.path, e.into_error()))?;
        file.commit()
    }
}
