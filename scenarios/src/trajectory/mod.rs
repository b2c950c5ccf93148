//! Trajectories produced elsewhere (a user played a locbench bag into Nav2 AMCL or beluga and
//! recorded `/amcl_pose`): TUM files and rosbag2 bags (MCAP or sqlite3), read into stamped
//! poses for `locbench score`.

pub mod decode;
pub mod error;
pub mod mcap_file;
pub mod raw;
pub mod source;
pub mod sqlite;
pub mod tum;
pub mod types;

pub use error::{Location, TrajectoryError};
pub use source::{DEFAULT_TOPIC, read_trajectory};
pub use tum::{parse_tum, read_tum};
pub use types::{EstimateSource, ReadTrajectory, StampedPose};

#[cfg(test)]
mod tests;
