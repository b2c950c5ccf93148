//! What a trajectory reader yields.

use localizers::Pose2;

/// A pose at a time: seconds (ROS time of the header stamp, which in a locbench bag is the
/// simulated time) and the planar pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StampedPose {
    /// Stamp, seconds.
    pub t: f64,
    /// The pose.
    pub pose: Pose2,
}

/// A localizer's output as read from a file.
#[derive(Debug, Clone, PartialEq)]
pub enum EstimateSource {
    /// Estimates of the base in `map` (TUM, `PoseWithCovarianceStamped`, `PoseStamped`).
    Poses(Vec<StampedPose>),
    /// Only `map` -> `odom` was published (on `/tf`): the base in `map` is this composed with
    /// odometry, the bag's own `/odom` when it has one, else the run's.
    MapToOdom {
        /// `map` -> `odom` transforms.
        map_to_odom: Vec<StampedPose>,
        /// The bag's `odom` -> `base_link`, if it recorded `/odom`.
        odom: Option<Vec<StampedPose>>,
    },
}

/// A trajectory and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadTrajectory {
    /// The poses.
    pub source: EstimateSource,
    /// What was read: `TUM`, or the topic (`/amcl_pose`, `/tf`).
    pub from: String,
}
