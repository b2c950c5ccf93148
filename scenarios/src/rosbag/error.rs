//! Why a bag could not be written.

use std::path::PathBuf;

/// A failure writing a rosbag2 directory; every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum RosbagError {
    /// Creating or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The MCAP writer refused a record.
    #[error("{path}: MCAP: {source}")]
    Mcap {
        /// The MCAP file.
        path: PathBuf,
        /// The error.
        source: mcap::McapError,
    },
    /// A message could not be CDR-encoded (a string with an interior NUL, ...).
    #[error("{path}: topic {topic}: CDR encoding: {message}")]
    Cdr {
        /// The MCAP file.
        path: PathBuf,
        /// The topic.
        topic: String,
        /// The encoder's complaint.
        message: String,
    },
    /// A localizer name that cannot become a ROS 2 topic, or two that map to the same one.
    #[error("{path}: localizer {name:?}: {why}")]
    TrackName {
        /// The bag directory.
        path: PathBuf,
        /// The name.
        name: String,
        /// What is wrong.
        why: String,
    },
    /// A track whose step count is not the log's tick count.
    #[error("{path}: track {name:?} has {got} steps, the log has {expected} ticks")]
    TrackLength {
        /// The bag directory.
        path: PathBuf,
        /// The track.
        name: String,
        /// Ticks in the log.
        expected: usize,
        /// Steps in the track.
        got: usize,
    },
}
