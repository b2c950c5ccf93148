//! Caller overrides for deriving a [`crate::RobotModel`] from a URDF.

use serde::{Deserialize, Serialize};

use super::footprint::FootprintShape;

/// What the caller knows better than the URDF. Every field defaults to "derive it".
///
/// Serde form (e.g. inside a scenario YAML): `{base_link: base_link, drive_joints: [wheel_left_joint,
/// wheel_right_joint], laser_link: base_scan}`; unknown fields are refused.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UrdfOptions {
    /// The chassis link, whose collision geometry is the footprint and whose frame is the robot
    /// frame everything is expressed in. Default: `base_link` if present, else the root link.
    pub base_link: Option<String>,
    /// The drive joints as `[left, right]`. Default: the two continuous or revolute joints whose
    /// axis is the base's y axis (the wheel axle), one on each side.
    pub drive_joints: Option<[String; 2]>,
    /// The link carrying the 2-D LiDAR. Default: the first of the usual ROS names
    /// (`base_scan`, `laser`, `laser_link`, `lidar_link`, ...), else the single link whose name
    /// contains `laser`, `lidar` or `scan`.
    pub laser_link: Option<String>,
    /// Replaces the footprint derived from the base link's collision geometry (base frame,
    /// metres).
    pub footprint: Option<Vec<FootprintShape>>,
}
