//! The crate's typed error: every variant names the file (or source), the item and what was
//! expected, so a user can fix a bad map without reading the code.

use std::path::PathBuf;

/// Everything that can go wrong while loading, building or querying a world.
#[derive(Debug, thiserror::Error)]
pub enum WorldError {
    /// A file could not be read or written.
    #[error("{path}: {action} failed: {source}")]
    Io {
        /// The file involved.
        path: PathBuf,
        /// What was being done ("read", "write", "create directory").
        action: &'static str,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A YAML document did not parse into the expected structure (syntax error, wrong type,
    /// unknown key, missing field).
    #[error("{file}: not a valid {what}: {message}")]
    Yaml {
        /// The file (or `<embedded apartment>` / `<string>`).
        file: String,
        /// What the document should have been ("map file", "ROS map YAML").
        what: &'static str,
        /// The parser's message, including the line and column.
        message: String,
    },
    /// A value parsed but is not acceptable (zero-length wall, x1 < x0, NaN, duplicate id, ...).
    #[error("{file}: {item}: expected {expected}, found {found}")]
    Invalid {
        /// The file (or source) the item came from.
        file: String,
        /// Which item, e.g. `walls[3] (id "corridor_n")` or `resolution`.
        item: String,
        /// What a valid value looks like.
        expected: String,
        /// What was there instead.
        found: String,
    },
    /// An image (PGM/PNG) is malformed or disagrees with itself.
    #[error("{path}: bad image: {problem}")]
    Image {
        /// The image file.
        path: PathBuf,
        /// What is wrong with it.
        problem: String,
    },
    /// A door id that the map does not define.
    #[error("no door with id {id:?} (the map defines: {known})")]
    UnknownDoor {
        /// The requested id.
        id: String,
        /// Comma-separated list of the ids that exist.
        known: String,
    },
    /// A person handle that is not (or no longer) in the world.
    #[error("no person with id {0}")]
    UnknownPerson(u64),
    /// A request that cannot be satisfied by this world (e.g. no free space for a person).
    #[error("{what}: {problem}")]
    Unsatisfiable {
        /// What was asked for.
        what: String,
        /// Why it cannot be done.
        problem: String,
    },
}

impl WorldError {
    /// Shorthand for [`WorldError::Invalid`].
    pub fn invalid(
        file: impl Into<String>,
        item: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        WorldError::Invalid {
            file: file.into(),
            item: item.into(),
            expected: expected.into(),
            found: found.into(),
        }
    }

    /// Shorthand for [`WorldError::Io`].
    pub fn io(path: impl Into<PathBuf>, action: &'static str, source: std::io::Error) -> Self {
        WorldError::Io {
            path: path.into(),
            action,
            source,
        }
    }
}
