//! Caller overrides for deriving a [`crate::RobotModel`] from a URDF, and their checks.

use serde::{Deserialize, Serialize};

use super::error::UrdfError;
use super::footprint::FootprintShape;

/// What the caller knows better than the URDF. Every field defaults to "derive it"; every
/// given field overrides what the URDF says (and `robot inspect` reports it as `option`).
///
/// Serde form (e.g. inside a scenario YAML): `{base_link: base_link, drive_joints: [wheel_left_joint,
/// wheel_right_joint], laser_link: base_scan}`; unknown fields are refused.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UrdfOptions {
    /// The chassis link, whose collision geometry is the footprint and whose frame is the robot
    /// frame everything is expressed in. Default: `base_link` if present, else the root link.
    pub base_link: Option<String>,
    /// The drive joints as `[left, right]`: the robot is then a differential drive on these
    /// two, whatever other axle joints exist. Default: the rotary joints whose axis is the
    /// base's y axis (the wheel axle): one per side (differential) or two per side (skid
    /// steer).
    pub drive_joints: Option<[String; 2]>,
    /// The link carrying the 2-D LiDAR. Default: the first of the usual ROS names
    /// (`base_scan`, `laser`, `laser_link`, `lidar_link`, ...), else the single link whose name
    /// contains `laser`, `lidar` or `scan`.
    pub laser_link: Option<String>,
    /// Replaces the footprint derived from the base link's collision geometry (base frame,
    /// metres).
    pub footprint: Option<Vec<FootprintShape>>,
    /// Replaces every drive wheel's rolling radius, m.
    pub wheel_radius: Option<f64>,
    /// Replaces the distance between the left and right wheels, m: each side is moved to
    /// half of it from the wheels' mid line, so the simulated contacts and the odometry agree.
    pub wheel_separation: Option<f64>,
}

/// `v` when finite and > 0.
fn positive(source_name: &str, field: &'static str, v: f64) -> Result<f64, UrdfError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(UrdfError::BadOption {
            source_name: source_name.to_string(),
            field,
            expected: "a finite length > 0 (metres)".to_string(),
            found: v.to_string(),
        })
    }
}

impl UrdfOptions {
    /// Refuses values no robot can have: a non-positive or non-finite radius or separation,
    /// an empty footprint, a footprint shape of no area or a non-convex polygon.
    pub fn validate(&self, source_name: &str) -> Result<(), UrdfError> {
        if let Some(r) = self.wheel_radius {
            positive(source_name, "wheel_radius", r)?;
        }
        if let Some(s) = self.wheel_separation {
            positive(source_name, "wheel_separation", s)?;
        }
        if let Some(shapes) = &self.footprint {
            let bad = |expected: &str, found: String| UrdfError::BadOption {
                source_name: source_name.to_string(),
                field: "footprint",
                expected: expected.to_string(),
                found,
            };
            if shapes.is_empty() {
                return Err(bad("at least one shape", "none".to_string()));
            }
            for shape in shapes {
                shape
                    .check()
                    .map_err(|expected| bad(expected, format!("{shape:?}")))?;
            }
        }
        Ok(())
    }
}
