//! Atomic result files: a file is written under a hidden temporary name and renamed over its
//! final name only when complete.
//!
//! Every output goes through [`write_atomic`] or [`AtomicFile`]: the bytes are written to a
//! uniquely named temporary file in the target's directory, flushed to disk and renamed over the
//! target. A run that fails half-way therefore leaves either the previous file or no file, never
//! a truncated one that looks complete. The temporary files of writes in progress are removed on
//! SIGINT/SIGTERM ([`crate::io::interrupt`]).

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{Error, Result};

/// Writes `bytes` to `path` atomically, creating missing parent directories.
///
/// The data goes to a temporary file `.<name>.<pid>.<n>.tmp` in the same directory, is synced to
/// disk and then renamed over `path`, so readers see either the old content or the complete new
/// content. On any failure the temporary file is removed and the error names `path`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes).map_err(|e| Error::io(path, e))?;
    file.commit()
}

/// Writes a UTF-8 string to `path` atomically (see [`write_atomic`]).
pub fn write_text_atomic(path: &Path, text: &str) -> Result<()> {
    write_atomic(path, text.as_bytes())
}

/// A file being written in place of `target`: bytes go (buffered) to a hidden temporary file in
/// the target's directory, and [`AtomicFile::commit`] syncs it and renames it over `target`.
///
/// Dropped without a commit (an error or a panic on the way) it removes its temporary file, and
/// so does SIGINT/SIGTERM ([`crate::io::interrupt`]). A process killed otherwise (SIGKILL)
/// leaves at most the hidden `.<name>.<pid>.<n>.tmp`, never a partial file under the final name.
/// This is what lets result tables be streamed row by row.
pub struct AtomicFile {
    target: PathBuf,
    dir: PathBuf,
    tmp: PathBuf,
    file: Option<BufWriter<File>>,
    /// Removes the temporary file if SIGINT/SIGTERM arrives before the commit.
    _interrupt: crate::io::interrupt::Registration,
}

impl AtomicFile {
    /// Creates the temporary file for `target`, creating missing parent directories.
    pub fn create(target: &Path) -> Result<Self> {
        let file_name = target
            .file_name()
            .ok_or_else(|| Error::io(target, io::Error::new(io::ErrorKind::InvalidInput, "path has no file name")))?;
        let dir = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        let (tmp, file) = create_temp(&dir, &file_name.to_string_lossy())?;
        let _interrupt = crate::io::interrupt::register(&tmp);
        let file = Some(BufWriter::with_capacity(1 << 20, file));
        Ok(AtomicFile { target: target.to_path_buf(), dir, tmp, file, _interrupt })
    }

    /// The final path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Flushes and syncs the data, then renames the temporary file over the target.
    pub fn commit(mut self) -> Result<()> {
        let Some(buf) = self.file.take() else { return Ok(()) };
        let result = finish_and_rename(buf, &self.tmp, &self.target);
        if result.is_err() {
            // Best effort: the original error is what the caller needs to see.
            let _ = fs::remove_file(&self.tmp);
        }
        result.map_err(|e| Error::io(&self.target, e))?;
        sync_dir(&self.dir);
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.file.as_mut().ok_or_else(|| io::Error::other("file already committed"))?.write(buf)
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        self.file.as_mut().ok_or_else(|| io::Error::other("file already committed"))?.write_all(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.file.as_mut().map_or(Ok(()), |f| f.flush())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = fs::remove_file(&self.tmp);
        }
    }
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

/// Flushes, syncs and closes the temporary file, then renames it over `target`.
fn finish_and_rename(buf: BufWriter<File>, tmp: &Path, target: &Path) -> io::Result<()> {
    let file = buf.into_inner().map_err(|e| e.into_error())?;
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
