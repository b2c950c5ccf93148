//! What the odometry believes about the robot, which need not be the truth.

use serde::{Deserialize, Serialize};

use crate::error::RobotError;

fn one() -> f64 {
    1.0
}

fn default_ticks() -> u32 {
    4096
}

/// Encoder resolution and the calibration error of the odometry.
///
/// The odometry computes with `wheel_radius * wheel_radius_factor` and
/// `wheel_separation * wheel_separation_factor` where the URDF gives the true values: a factor
/// of 1.01 is a wheel believed 1 % larger than it is (worn tyre), so every metre driven is
/// reported as 1.01 m. Serde: `{wheel_radius_factor: 1.0, wheel_separation_factor: 1.0,
/// ticks_per_rev: 4096}`, every field optional, unknown fields refused.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OdometryCalibration {
    /// Believed / true wheel radius (dimensionless, default 1).
    #[serde(default = "one")]
    pub wheel_radius_factor: f64,
    /// Believed / true wheel separation (dimensionless, default 1).
    #[serde(default = "one")]
    pub wheel_separation_factor: f64,
    /// Encoder ticks per wheel revolution (default 4096, the TurtleBot3's Dynamixel).
    #[serde(default = "default_ticks")]
    pub ticks_per_rev: u32,
}

impl Default for OdometryCalibration {
    fn default() -> Self {
        OdometryCalibration {
            wheel_radius_factor: 1.0,
            wheel_separation_factor: 1.0,
            ticks_per_rev: default_ticks(),
        }
    }
}

impl OdometryCalibration {
    /// Refuses non-positive factors and a zero tick count.
    pub fn validate(&self, source_name: &str) -> Result<(), RobotError> {
        for (field, v) in [
            ("wheel_radius_factor", self.wheel_radius_factor),
            ("wheel_separation_factor", self.wheel_separation_factor),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(RobotError::invalid(
                    source_name,
                    field,
                    "a finite factor > 0",
                    v,
                ));
            }
        }
        if self.ticks_per_rev == 0 {
            return Err(RobotError::invalid(
                source_name,
                "ticks_per_rev",
                "at least 1 tick per revolution",
                0,
            ));
        }
        Ok(())
    }
}
