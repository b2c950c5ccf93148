//! The scenario's `robot:` block: which robot, what the caller knows better than its URDF,
//! and the one conversion of those overrides into the robots crate's [`robots::UrdfOptions`].

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::drive::DriveSpec;
use super::error::{At, SpecError, invalid};

/// The robot.
///
/// ```yaml
/// robot:
///   urdf: mir_100.urdf
///   laser_link: front_laser_link          # when the URDF has several lasers
///   drive_joints: [left_wheel_joint, right_wheel_joint]
///   footprint_radius_m: 0.45              # or footprint: [[x, y], ...] (a convex polygon)
///   wheel_radius_m: 0.0625
///   wheel_separation_m: 0.445
/// ```
///
/// Every override replaces what the URDF gives (and `robot inspect` reports it as `option`);
/// they need a `urdf`, since the built-in robot's numbers are its own.
// An override that is not given is not written either, so a scenario without overrides
// serializes (and so digests) exactly as before they existed.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// A URDF file; `None` is the built-in Rusty.
    #[serde(default)]
    pub urdf: Option<PathBuf>,
    /// Motor, tyre and encoder parameters (the file's own [`DriveSpec`], mapped onto the robots
    /// crate's `DriveConfig` in one place); its `odometry` part is replaced by the scenario's
    /// `odometry` block.
    #[serde(default)]
    pub drive: Option<DriveSpec>,
    /// The link carrying the 2-D LiDAR, when the URDF's names do not say (or say twice).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub laser_link: Option<String>,
    /// The drive joints `[left, right]`: the robot is then a differential drive on these two.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive_joints: Option<[String; 2]>,
    /// The footprint as a circle of this radius about the base frame's origin, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub footprint_radius_m: Option<f64>,
    /// The footprint as a convex polygon `[[x, y], ...]` in the base frame, m (Nav2's form).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub footprint: Option<Vec<[f64; 2]>>,
    /// Every drive wheel's rolling radius, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_radius_m: Option<f64>,
    /// Distance between the left and right wheels, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_separation_m: Option<f64>,
}

impl RobotSpec {
    /// Whether any URDF override is given.
    pub fn has_overrides(&self) -> bool {
        self.urdf_options_unchecked() != robots::UrdfOptions::default()
    }

    /// The overrides as the robots crate's options, checked by their field (`file` names the
    /// scenario; the error's line is found later from the field).
    pub fn urdf_options(&self, file: &str) -> Result<robots::UrdfOptions, SpecError> {
        let bad = |field: &str, expected: &str, found: String| {
            invalid(
                file,
                At::default(),
                &format!("robot.{field}"),
                expected,
                found,
            )
        };
        if self.urdf.is_none() && self.has_overrides() {
            return Err(bad(
                "urdf",
                "a URDF file for the overrides (laser_link, drive_joints, footprint, wheel_*) \
                 to apply to",
                "none (the built-in robot)".to_string(),
            ));
        }
        if self.footprint_radius_m.is_some() && self.footprint.is_some() {
            return Err(bad(
                "footprint",
                "either footprint_radius_m or footprint, not both",
                "both".to_string(),
            ));
        }
        let options = self.urdf_options_unchecked();
        // The robots crate checks the values; its error names its own field, mapped back here.
        options.validate(file).map_err(|e| {
            let field = match &e {
                robots::UrdfError::BadOption { field, .. } => match *field {
                    "wheel_radius" => "wheel_radius_m",
                    "wheel_separation" => "wheel_separation_m",
                    _ if self.footprint_radius_m.is_some() => "footprint_radius_m",
                    _ => "footprint",
                },
                _ => "urdf",
            };
            let found = match &e {
                robots::UrdfError::BadOption { found, .. } => found.clone(),
                other => other.to_string(),
            };
            let expected = match &e {
                robots::UrdfError::BadOption { expected, .. } => expected.clone(),
                _ => "valid overrides".to_string(),
            };
            bad(field, &expected, found)
        })?;
        Ok(options)
    }

    fn urdf_options_unchecked(&self) -> robots::UrdfOptions {
        let footprint = match (self.footprint_radius_m, &self.footprint) {
            (Some(radius), _) => Some(vec![robots::FootprintShape::Circle {
                x: 0.0,
                y: 0.0,
                radius,
            }]),
            (None, Some(points)) => Some(vec![robots::FootprintShape::Polygon {
                points: points.clone(),
            }]),
            (None, None) => None,
        };
        robots::UrdfOptions {
            base_link: None,
            drive_joints: self.drive_joints.clone(),
            laser_link: self.laser_link.clone(),
            footprint,
            wheel_radius: self.wheel_radius_m,
            wheel_separation: self.wheel_separation_m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_overrides_serialize_as_before() {
        let r = RobotSpec::default();
        assert_eq!(
            serde_json::to_string(&r).unwrap(),
            "{\"urdf\":null,\"drive\":null}"
        );
    }

    #[test]
    fn overrides_become_options_and_bad_ones_name_their_field() {
        let r: RobotSpec = serde_saphyr::from_str(
            "{urdf: r.urdf, laser_link: front, drive_joints: [l, r], footprint_radius_m: 0.3, \
             wheel_radius_m: 0.05, wheel_separation_m: 0.4}",
        )
        .unwrap();
        let o = r.urdf_options("s.yaml").unwrap();
        assert_eq!(o.laser_link.as_deref(), Some("front"));
        assert_eq!(o.wheel_separation, Some(0.4));
        let bad: RobotSpec = serde_saphyr::from_str("{urdf: r.urdf, wheel_radius_m: -1}").unwrap();
        let e = bad.urdf_options("s.yaml").unwrap_err();
        assert_eq!(e.field(), Some("robot.wheel_radius_m"), "{e}");
        let concave: RobotSpec = serde_saphyr::from_str(
            "{urdf: r.urdf, footprint: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]}",
        )
        .unwrap();
        let e = concave.urdf_options("s.yaml").unwrap_err();
        assert_eq!(e.field(), Some("robot.footprint"), "{e}");
        let builtin: RobotSpec = serde_saphyr::from_str("{laser_link: x}").unwrap();
        assert_eq!(
            builtin.urdf_options("s.yaml").unwrap_err().field(),
            Some("robot.urdf")
        );
    }
}
