//! Why a report could not be made at all. Missing pieces of a readable results directory
//! (a run's files) are not errors: the report draws what it can and lists what is missing.

use std::path::PathBuf;

/// A results directory that cannot be reported on, or an output that cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The directory has no `summary.json`.
    #[error(
        "{path}: not a results directory (expected summary.json, as `locbench suite --out` writes)"
    )]
    NotResults {
        /// The directory given.
        path: PathBuf,
    },
    /// `summary.json` is of another schema version.
    #[error("{path}: schema_version {found}, this locbench reads {expected}")]
    Schema {
        /// The file.
        path: PathBuf,
        /// What it says.
        found: u64,
        /// What this build reads.
        expected: u32,
    },
    /// `summary.json` is not valid.
    #[error("{path}: {why}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong, with the field.
        why: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A chart could not be drawn.
    #[error("{what}: {why}")]
    Chart {
        /// Which chart.
        what: String,
        /// The drawing error.
        why: String,
    },
}
