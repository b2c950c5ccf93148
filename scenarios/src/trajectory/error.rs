//! Why a trajectory file could not be read: always the file, and where in it.

use std::path::PathBuf;

/// Where in a file a problem is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// The whole file (it is missing, or of no known kind).
    File,
    /// A 1-based line of a text file.
    Line(usize),
    /// A byte offset into a binary file (an MCAP record's first byte).
    Offset(u64),
    /// A row of a sqlite3 bag's `messages` table (its `id`).
    Row(i64),
    /// A key of a YAML file.
    Field(String),
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Location::File => Ok(()),
            Location::Line(n) => write!(f, ":{n}"),
            Location::Offset(o) => write!(f, ": at byte offset {o}"),
            Location::Row(r) => write!(f, ": messages row id {r}"),
            Location::Field(k) => write!(f, ": field `{k}`"),
        }
    }
}

/// A trajectory that could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{location}: {what}", file.display())]
pub struct TrajectoryError {
    /// The file.
    pub file: PathBuf,
    /// Where in it.
    pub location: Location,
    /// What was wrong and what was expected.
    pub what: String,
}

impl TrajectoryError {
    /// An error at `location` of `file`.
    pub fn at(file: &std::path::Path, location: Location, what: impl Into<String>) -> Self {
        TrajectoryError {
            file: file.to_path_buf(),
            location,
            what: what.into(),
        }
    }
}
