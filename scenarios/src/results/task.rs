//! The task a run is scored on.

use serde::{Deserialize, Serialize};

/// What the localizer is asked to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TaskKind {
    /// Start with a known pose and covariance.
    Tracking,
    /// Start uniform over free space.
    Global,
    /// Tracking, then a teleport the localizer is not told about.
    Kidnapped,
}
