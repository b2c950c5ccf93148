//! Why a results directory could not be written.

use std::path::PathBuf;

/// Why writing a results directory failed.
#[derive(Debug, thiserror::Error)]
pub enum ResultsDirError {
    /// Writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A value could not be serialized as JSON (never written as an empty file).
    #[error("{path}: cannot serialize: {source}")]
    Serialize {
        /// The file it was for.
        path: PathBuf,
        /// The error.
        source: serde_json::Error,
    },
    /// Writing a trial's ROS 2 bag failed.
    #[error(transparent)]
    Rosbag(#[from] crate::rosbag::RosbagError),
}
