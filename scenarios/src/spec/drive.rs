//! The robot's drive train and odometry calibration in a scenario file (`robot.drive:` and
//! `odometry:`), and their one conversion each into the robots crate's
//! [`robots::DriveConfig`] and [`robots::OdometryCalibration`]. The format has its own types
//! so that a change in the robots crate cannot silently change what a scenario file means or
//! how its configuration is recorded.

use serde::{Deserialize, Serialize};

fn d_max_acceleration() -> f64 {
    1.5
}
fn d_max_wheel_speed() -> f64 {
    1.5
}
fn d_peak_acceleration() -> f64 {
    3.0
}
fn d_caster_rolling_resistance() -> f64 {
    0.02
}
fn d_body_friction() -> f64 {
    0.3
}
fn d_solver_iterations() -> usize {
    8
}
fn d_inertia_fraction() -> f64 {
    0.05
}

/// How the robot's motors, tyres and encoders behave; every field optional.
///
/// Defaults are chosen relative to the robot so that any URDF gets a sensible drive: the
/// motors can push the whole robot at `peak_acceleration` (3 m/s^2, more than the 0.2-friction
/// wet tiles can transmit, so hard starts there spin the wheels, and less than the 0.8 of dry
/// floor can, so they do not elsewhere).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveSpec {
    /// Ramp limit of each wheel's speed reference, in surface terms, m/s^2 (the motor
    /// controller's acceleration limit; default 1.5).
    #[serde(default = "d_max_acceleration")]
    pub max_acceleration: f64,
    /// Cap on each wheel's surface speed, m/s (default 1.5); twists beyond it are scaled down
    /// keeping their curvature.
    #[serde(default = "d_max_wheel_speed")]
    pub max_wheel_speed: f64,
    /// Motor torque limit per wheel, N m. Default: enough for `peak_acceleration` of the whole
    /// mass, `m * peak_acceleration * R / n` with `n` driven wheels (2, or 4 for a skid steer);
    /// a skid steer's at least `m g R / n`, enough to slide a tyre sideways so it can turn.
    #[serde(default)]
    pub max_wheel_torque: Option<f64>,
    /// Acceleration the default torque limit corresponds to, m/s^2 (default 3).
    #[serde(default = "d_peak_acceleration")]
    pub peak_acceleration: f64,
    /// Spin inertia of each wheel with its gearbox and rotor as seen at the wheel, kg m^2.
    /// Default `wheel_inertia_fraction * m * R^2`.
    #[serde(default)]
    pub wheel_inertia: Option<f64>,
    /// The default wheel inertia as a fraction of `m R^2` (default 0.05: a geared rotor
    /// reflects a few percent of the robot's mass at the tyre).
    #[serde(default = "d_inertia_fraction")]
    pub wheel_inertia_fraction: f64,
    /// Share of the weight on the drive wheels together (0..1]; default from the URDF
    /// ([`robots::RobotModel::drive_load_fraction`]); the casters carry the rest.
    #[serde(default)]
    pub drive_load_fraction: Option<f64>,
    /// Rolling-resistance coefficient of the casters (force / normal load, default 0.02).
    #[serde(default = "d_caster_rolling_resistance")]
    pub caster_rolling_resistance: f64,
    /// Friction coefficient of the chassis collider against walls, doors and people (rapier
    /// averages it with theirs; default 0.3).
    #[serde(default = "d_body_friction")]
    pub body_friction: f64,
    /// Longitudinal tyre stiffness `C`: force per unit normal load per unit slip ratio
    /// (dimensionless; rubber on hard floor is roughly 5-20). `None` (default): the tyre sticks
    /// rigidly below the friction limit. With a value the tyre creeps, slip ratio
    /// `kappa = F / (C N)` under a traction force `F` (see [`robots::drive::tyre`]), so
    /// accelerating and braking make the encoders over- / under-report a little even on dry
    /// floor.
    #[serde(default)]
    pub longitudinal_stiffness: Option<f64>,
    /// Gauss-Seidel sweeps of the wheel/tyre solve per step (default 8).
    #[serde(default = "d_solver_iterations")]
    pub solver_iterations: usize,
    /// Encoder resolution and the odometry's calibration error. Accepted for the file
    /// format's sake; the runner replaces it with the scenario's `odometry` block.
    #[serde(default)]
    pub odometry: OdometrySpec,
}

impl Default for DriveSpec {
    fn default() -> Self {
        DriveSpec {
            max_acceleration: d_max_acceleration(),
            max_wheel_speed: d_max_wheel_speed(),
            max_wheel_torque: None,
            peak_acceleration: d_peak_acceleration(),
            wheel_inertia: None,
            wheel_inertia_fraction: d_inertia_fraction(),
            drive_load_fraction: None,
            caster_rolling_resistance: d_caster_rolling_resistance(),
            body_friction: d_body_friction(),
            longitudinal_stiffness: None,
            solver_iterations: d_solver_iterations(),
            odometry: OdometrySpec::default(),
        }
    }
}

impl DriveSpec {
    /// The robots crate's drive configuration with these values. Every field is named on
    /// both sides, so a field added to either type does not compile until it is mapped here.
    pub fn to_robots(&self) -> robots::DriveConfig {
        let DriveSpec {
            max_acceleration,
            max_wheel_speed,
            max_wheel_torque,
            peak_acceleration,
            wheel_inertia,
            wheel_inertia_fraction,
            drive_load_fraction,
            caster_rolling_resistance,
            body_friction,
            longitudinal_stiffness,
            solver_iterations,
            odometry,
        } = *self;
        robots::DriveConfig {
            max_acceleration,
            max_wheel_speed,
            max_wheel_torque,
            peak_acceleration,
            wheel_inertia,
            wheel_inertia_fraction,
            drive_load_fraction,
            caster_rolling_resistance,
            body_friction,
            longitudinal_stiffness,
            solver_iterations,
            odometry: odometry.to_robots(),
        }
    }
}

/// Odometry calibration error: what the encoders' integration believes about the wheels,
/// relative to the URDF's true values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OdometrySpec {
    /// Believed wheel radius / true radius (1.01 = odometry thinks wheels are 1% larger).
    pub wheel_radius_factor: f64,
    /// Believed wheel separation / true separation.
    pub wheel_separation_factor: f64,
    /// Encoder ticks per wheel revolution.
    pub ticks_per_rev: u32,
}

impl Default for OdometrySpec {
    fn default() -> Self {
        Self {
            wheel_radius_factor: 1.0,
            wheel_separation_factor: 1.0,
            ticks_per_rev: 4096,
        }
    }
}

// The scenario's `odometry:` block and the drive's `odometry` entry are this one type.
impl OdometrySpec {
    /// The robots crate's odometry calibration with these values.
    pub fn to_robots(&self) -> robots::OdometryCalibration {
        let OdometrySpec {
            wheel_radius_factor,
            wheel_separation_factor,
            ticks_per_rev,
        } = *self;
        robots::OdometryCalibration {
            wheel_radius_factor,
            wheel_separation_factor,
            ticks_per_rev,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_format_s_own() {
        let j = serde_json::to_string(&DriveSpec::default()).unwrap();
        assert_eq!(
            j,
            "{\"max_acceleration\":1.5,\"max_wheel_speed\":1.5,\"max_wheel_torque\":null,\
             \"peak_acceleration\":3.0,\"wheel_inertia\":null,\"wheel_inertia_fraction\":0.05,\
             \"drive_load_fraction\":null,\"caster_rolling_resistance\":0.02,\
             \"body_friction\":0.3,\"longitudinal_stiffness\":null,\"solver_iterations\":8,\
             \"odometry\":{\"wheel_radius_factor\":1.0,\"wheel_separation_factor\":1.0,\
             \"ticks_per_rev\":4096}}"
        );
        let parsed: DriveSpec = serde_saphyr::from_str("{odometry: {}}").unwrap();
        assert_eq!(parsed, DriveSpec::default());
    }

    #[test]
    fn every_value_reaches_the_robot() {
        let s: DriveSpec = serde_saphyr::from_str(
            "{max_acceleration: 2.0, max_wheel_speed: 1.2, max_wheel_torque: 3.5, \
             peak_acceleration: 2.5, wheel_inertia: 0.01, wheel_inertia_fraction: 0.04, \
             drive_load_fraction: 0.9, caster_rolling_resistance: 0.03, body_friction: 0.4, \
             longitudinal_stiffness: 10.0, solver_iterations: 6, \
             odometry: {wheel_radius_factor: 1.01, wheel_separation_factor: 0.99, \
             ticks_per_rev: 1024}}",
        )
        .unwrap();
        assert_eq!(
            s.to_robots(),
            robots::DriveConfig {
                max_acceleration: 2.0,
                max_wheel_speed: 1.2,
                max_wheel_torque: Some(3.5),
                peak_acceleration: 2.5,
                wheel_inertia: Some(0.01),
                wheel_inertia_fraction: 0.04,
                drive_load_fraction: Some(0.9),
                caster_rolling_resistance: 0.03,
                body_friction: 0.4,
                longitudinal_stiffness: Some(10.0),
                solver_iterations: 6,
                odometry: robots::OdometryCalibration {
                    wheel_radius_factor: 1.01,
                    wheel_separation_factor: 0.99,
                    ticks_per_rev: 1024,
                },
            }
        );
    }

    #[test]
    fn unknown_keys_are_refused() {
        assert!(serde_saphyr::from_str::<DriveSpec>("{max_accel: 3}").is_err());
        assert!(serde_saphyr::from_str::<DriveSpec>("{odometry: {ticks: 3}}").is_err());
    }
}
