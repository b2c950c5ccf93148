//! Why an external localizer's command cannot be used: its line does not split into words,
//! or its program cannot be found. Refused before anything runs.

use std::path::PathBuf;

/// A command that cannot be started.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CommandError {
    /// No program at all.
    #[error("an empty command")]
    Empty,
    /// A quote opened and not closed (`'` or `"`).
    #[error("{line:?}: unterminated {quote}")]
    Unterminated {
        /// The command line.
        line: String,
        /// The quote character.
        quote: char,
    },
    /// A `\` with nothing after it.
    #[error("{line:?}: trailing \\")]
    TrailingBackslash {
        /// The command line.
        line: String,
    },
    /// A program named by a path that is not a file.
    #[error("{} (no such file)", .0.display())]
    NoSuchFile(PathBuf),
    /// A bare program name found in no directory of `PATH`.
    #[error("{0:?} (not found on PATH)")]
    NotOnPath(String),
}
