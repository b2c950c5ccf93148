//! What can go wrong with a localizer process. Every one of these ends that localizer's run
//! as a scored failure with the reason and the process's last stderr lines; the other
//! localizers of the run are unaffected.

use thiserror::Error;

/// A failure of an external localizer process.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ExternalError {
    /// The process could not be started.
    #[error("could not start `{command}`: {why}")]
    Start {
        /// The command line.
        command: String,
        /// The operating system's reason.
        why: String,
    },
    /// No answer within the time limit.
    #[error("no answer within {seconds} s")]
    Timeout {
        /// The limit that ran out.
        seconds: f64,
    },
    /// The process closed its stdout (exited or crashed).
    #[error("the process exited ({status})")]
    Exited {
        /// Its exit status, as the OS reports it.
        status: String,
    },
    /// A line that is not a protocol message.
    #[error("malformed output: {why}{}", line.as_ref().map(|l| format!(" in {l:?}")).unwrap_or_default())]
    Malformed {
        /// The offending line (cut to 200 characters).
        line: Option<String>,
        /// What is wrong with it.
        why: String,
    },
    /// A well-formed message that is not what the protocol expects here.
    #[error("protocol: expected {expected}, got {got}")]
    Protocol {
        /// What was expected.
        expected: String,
        /// What came.
        got: String,
    },
    /// The process answered `error`.
    #[error("the localizer reported an error: {0}")]
    Reported(String),
    /// The map files for the process could not be written.
    #[error("writing the map for the process: {0}")]
    MapFiles(String),
}

impl ExternalError {
    /// A malformed-line error quoting (the start of) the line.
    pub fn malformed(line: &str, why: impl Into<String>) -> Self {
        ExternalError::Malformed {
            line: Some(line.chars().take(200).collect()),
            why: why.into(),
        }
    }
}
