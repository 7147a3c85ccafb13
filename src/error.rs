//! Error type shared by every stage. Bad user input always names the file and the field.

use std::path::PathBuf;

/// Every failure the library reports. Every variant but [`Error::Numerical`] is a problem of the
/// user's input (a file, a field, a usage, a path): [`Error::is_user_error`] is true for them and
/// the CLI exits with code 2; a numerical failure exits with code 1.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A value in an input file is invalid (unknown key, negative mass, out of range...).
    #[error("{file}: field `{field}`: {message}")]
    Input {
        /// Input file (or pseudo-input such as `response selection`) holding the bad value.
        file: String,
        /// The offending field as a dotted path (`pontoon_type.drag.cd.0`), or the offending item
        /// of a specification string (a static load, a response selection).
        field: String,
        /// What is wrong with the value.
        message: String,
    },
    /// A line of a text data file could not be parsed.
    #[error("{file}:{line}: {message}")]
    Parse {
        /// File being read.
        file: String,
        /// 1-based line number of the bad line (a CSV header is line 1).
        line: usize,
        /// Parser's description of the failure.
        message: String,
    },
    /// A requested value lies outside the data (frequency outside the hydrodynamic database...).
    #[error("{file}: {message}")]
    OutOfRange {
        /// Data file whose range was exceeded.
        file: String,
        /// The requested value and the available range.
        message: String,
    },
    /// A numerical failure (singular or non-positive-definite matrix, no convergence, NaN).
    #[error("numerical error: {0}")]
    Numerical(String),
    /// Command-line usage error.
    #[error("{0}")]
    Usage(String),
    /// File-system error with the path involved.
    #[error("{path}: {source}")]
    Io {
        /// Path that was being read, written or created.
        path: PathBuf,
        /// Underlying I/O error.
        source: std::io::Error,
    },
}

impl Error {
    /// Shorthand for an [`Error::Input`].
    pub fn input(file: impl Into<String>, field: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Input { file: file.into(), field: field.into(), message: message.into() }
    }

    /// Shorthand for an [`Error::Io`].
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io { path: path.into(), source }
    }

    /// True when the error comes from user input (CLI exit code 2).
    pub fn is_user_error(&self) -> bool {
        !matches!(self, Error::Numerical(_))
    }
}

/// A user's number as a message shows it: as given when it is of ordinary size, in exponent
/// form when it is huge or tiny (`1e300`, not three hundred digits).
pub fn shown(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && a != 0.0 && !(1e-4..1e9).contains(&a) { format!("{v:e}") } else { format!("{v}") }
}

/// Result alias used across the crate.
pub type Result<T> = std::result::Result<T, Error>;
