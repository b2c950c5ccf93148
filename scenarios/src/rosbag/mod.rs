//! ROS 2 logs: a sensor log and the localizers' outputs written as a rosbag2 directory
//! (`metadata.yaml` + MCAP, profile `ros2`, `ros2msg` schemas, CDR payloads) that
//! `ros2 bag play`, `ros2 bag info` and Foxglove read.

pub mod encode;
pub mod error;
pub mod messages;
pub mod metadata;
pub mod names;
pub mod overlays;
pub mod track;
pub mod writer;

pub use error::RosbagError;
pub use track::{MAX_PUBLISHED_PARTICLES, Track, TrackEstimate, TrackStep, record_track};
pub use writer::write_rosbag2;
