//! Errors of scenario files: every one names the file, the line and the field.

use std::path::PathBuf;

use thiserror::Error;

/// A scenario file that cannot be used, refused before anything runs.
#[derive(Debug, Error)]
pub enum SpecError {
    /// The file could not be read.
    #[error("{}: cannot read: {error}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The I/O error (in the message, not chained, so it prints once).
        error: std::io::Error,
    },
    /// The YAML does not fit the scenario format: unknown key, wrong type, bad syntax.
    #[error("{file}:{line}:{column}: field `{field}`: {message}")]
    Parse {
        /// The file (or `<builtin:name>` for an embedded scenario).
        file: String,
        /// 1-based line (0 when unknown).
        line: u64,
        /// 1-based column (0 when unknown).
        column: u64,
        /// Dotted path of the offending field, e.g. `task.kidnap_at_s` (`.` for the root).
        field: String,
        /// What serde-saphyr reported.
        message: String,
    },
    /// The file parses but a value is impossible (negative duration, kidnap after the end,
    /// a start pose inside a wall, a missing map file, ...).
    #[error("{file}:{line}:{column}: field `{field}`: expected {expected}, found {found}")]
    Invalid {
        /// The file.
        file: String,
        /// 1-based line of the value (0 when unknown).
        line: u64,
        /// 1-based column (0 when unknown).
        column: u64,
        /// Dotted path of the field.
        field: String,
        /// What a valid value looks like.
        expected: String,
        /// What the file has.
        found: String,
    },
}

impl SpecError {
    /// The field this error is about (`None` for I/O errors).
    pub fn field(&self) -> Option<&str> {
        match self {
            SpecError::Io { .. } => None,
            SpecError::Parse { field, .. } | SpecError::Invalid { field, .. } => Some(field),
        }
    }

    /// The 1-based line this error points at (`None` for I/O errors or unknown lines).
    pub fn line(&self) -> Option<u64> {
        match self {
            SpecError::Io { .. } => None,
            SpecError::Parse { line, .. } | SpecError::Invalid { line, .. } => {
                (*line > 0).then_some(*line)
            }
        }
    }
}

/// Where a value sits in its file; built from serde-saphyr's locations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct At {
    /// 1-based line (0 when unknown).
    pub line: u64,
    /// 1-based column (0 when unknown).
    pub column: u64,
}

impl From<serde_saphyr::Location> for At {
    fn from(l: serde_saphyr::Location) -> Self {
        At {
            line: l.line(),
            column: l.column(),
        }
    }
}

/// Shorthand for building a [`SpecError::Invalid`].
pub fn invalid(
    file: &str,
    at: At,
    field: &str,
    expected: impl Into<String>,
    found: impl Into<String>,
) -> SpecError {
    SpecError::Invalid {
        file: file.to_string(),
        line: at.line,
        column: at.column,
        field: field.to_string(),
        expected: expected.into(),
        found: found.into(),
    }
}
