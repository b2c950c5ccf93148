//! Why a `summary.json` could not be read: each message names the file and says what was
//! expected, so `compare`, `merge`, `report` and `score` refuse it the same way.

/// A `summary.json` that is not one, or is of another schema version.
#[derive(Debug, thiserror::Error)]
pub enum SummaryReadError {
    /// The text has no `schema_version` (not a summary at all).
    #[error("{file}: not a locbench summary: {reason}")]
    NotASummary {
        /// The file, as the user named it.
        file: String,
        /// What the JSON parser said.
        reason: String,
    },
    /// A summary of a schema version this locbench does not read.
    #[error("{file}: schema_version {found} is not supported (this locbench reads {expected})")]
    Version {
        /// The file.
        file: String,
        /// Its schema version.
        found: u32,
        /// The version this locbench reads.
        expected: u32,
    },
    /// The right version, but a field is missing or of the wrong type.
    #[error("{file}: malformed summary: {reason}")]
    Malformed {
        /// The file.
        file: String,
        /// What the JSON parser said, with the line and column.
        reason: String,
    },
}
