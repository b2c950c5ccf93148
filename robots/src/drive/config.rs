//! Parameters of the drive train and tyres ([`DriveConfig`]).

use serde::{Deserialize, Serialize};

use crate::error::RobotError;
use crate::odometry::OdometryCalibration;
use crate::urdf::{DriveKind, RobotModel};

/// Standard gravity, m/s^2 (the normal load on a wheel is its share of m g).
pub const GRAVITY: f64 = 9.81;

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

/// How the robot's motors, tyres and encoders behave. Serde with every field optional and
/// unknown fields refused, so a scenario file can carry it.
///
/// Defaults are chosen relative to the robot so that any URDF gets a sensible drive: the
/// motors can push the whole robot at `peak_acceleration` (3 m/s^2, more than the 0.2-friction
/// wet tiles can transmit, so hard starts there spin the wheels, and less than the 0.8 of dry
/// floor can, so they do not elsewhere).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveConfig {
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
    /// ([`RobotModel::drive_load_fraction`]); the casters carry the rest.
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
    /// `kappa = F / (C N)` under a traction force `F` (see [`crate::drive::tyre`]), so
    /// accelerating and braking make the encoders over- / under-report a little even on dry
    /// floor.
    #[serde(default)]
    pub longitudinal_stiffness: Option<f64>,
    /// Gauss-Seidel sweeps of the wheel/tyre solve per step (default 8).
    #[serde(default = "d_solver_iterations")]
    pub solver_iterations: usize,
    /// Encoder resolution and the odometry's calibration error.
    #[serde(default)]
    pub odometry: OdometryCalibration,
}

impl Default for DriveConfig {
    fn default() -> Self {
        DriveConfig {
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
            odometry: OdometryCalibration::default(),
        }
    }
}

/// The configuration resolved against a robot: every default filled in, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResolvedDrive {
    /// Wheel speed reference ramp, rad/s^2.
    pub max_spin_acceleration: f64,
    /// Wheel speed cap, rad/s.
    pub max_spin: f64,
    /// Motor torque limit per wheel, N m.
    pub max_torque: f64,
    /// Wheel spin inertia, kg m^2.
    pub wheel_inertia: f64,
    /// Normal load per driven wheel, N.
    pub wheel_load: f64,
    /// Normal load per caster, N (0 without casters).
    pub caster_load: f64,
    /// Caster rolling-resistance coefficient.
    pub caster_rolling_resistance: f64,
    /// Longitudinal tyre stiffness (force / load / slip ratio); `None` = rigid.
    pub longitudinal_stiffness: Option<f64>,
    /// Solver sweeps.
    pub solver_iterations: usize,
}

/// The source named in a drive configuration's errors (it comes from code or a scenario file,
/// which names itself around the error).
const SRC: &str = "<drive config>";

/// `v`, when finite and > 0.
fn positive(src: &str, field: &'static str, v: f64) -> Result<f64, RobotError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(RobotError::invalid(src, field, "a finite value > 0", v))
    }
}

impl DriveConfig {
    /// Checks ranges and fills the robot-relative defaults.
    pub fn resolve(&self, model: &RobotModel) -> Result<ResolvedDrive, RobotError> {
        self.check_ranges()?;
        let r = model.wheel_radius;
        let m = model.mass;
        // Driven wheels share the push and the load: two for a differential drive, four for
        // the usual skid steer.
        let n = model.wheels.len() as f64;
        let push = m * self.peak_acceleration * r / n;
        let max_torque = match (self.max_wheel_torque, model.drive) {
            (Some(t), _) => positive(SRC, "max_wheel_torque", t)?,
            (None, DriveKind::Differential) => push,
            // A skid steer turns only by sliding its wheels sideways, so its motors must be
            // able to break a tyre loose: at least the torque of a friction coefficient of 1
            // under the wheel's share of the weight (rubber on floor stays below that).
            (None, DriveKind::SkidSteer) => push.max(m * GRAVITY * r / n),
        };
        let wheel_inertia = match self.wheel_inertia {
            Some(j) => positive(SRC, "wheel_inertia", j)?,
            None => self.wheel_inertia_fraction * m * r * r,
        };
        let fraction = match self.drive_load_fraction {
            Some(f) if f.is_finite() && f > 0.0 && f <= 1.0 => f,
            Some(f) => {
                return Err(RobotError::invalid(
                    SRC,
                    "drive_load_fraction",
                    "a share in (0, 1]",
                    f,
                ));
            }
            None => model.drive_load_fraction(),
        };
        let weight = m * GRAVITY;
        let casters = model.casters.len();
        Ok(ResolvedDrive {
            max_spin_acceleration: self.max_acceleration / r,
            max_spin: self.max_wheel_speed / r,
            max_torque,
            wheel_inertia,
            wheel_load: weight * fraction / n,
            caster_load: if casters == 0 {
                0.0
            } else {
                weight * (1.0 - fraction) / casters as f64
            },
            caster_rolling_resistance: self.caster_rolling_resistance,
            longitudinal_stiffness: self.longitudinal_stiffness,
            solver_iterations: self.solver_iterations,
        })
    }

    /// Every limit and coefficient in range, and the odometry's calibration.
    fn check_ranges(&self) -> Result<(), RobotError> {
        positive(SRC, "max_acceleration", self.max_acceleration)?;
        positive(SRC, "max_wheel_speed", self.max_wheel_speed)?;
        positive(SRC, "peak_acceleration", self.peak_acceleration)?;
        positive(SRC, "wheel_inertia_fraction", self.wheel_inertia_fraction)?;
        if !(self.caster_rolling_resistance.is_finite() && self.caster_rolling_resistance >= 0.0) {
            return Err(RobotError::invalid(
                SRC,
                "caster_rolling_resistance",
                "a finite coefficient >= 0",
                self.caster_rolling_resistance,
            ));
        }
        if !(self.body_friction.is_finite() && self.body_friction >= 0.0) {
            return Err(RobotError::invalid(
                SRC,
                "body_friction",
                "a finite coefficient >= 0",
                self.body_friction,
            ));
        }
        if self.solver_iterations == 0 {
            return Err(RobotError::invalid(
                SRC,
                "solver_iterations",
                "at least 1",
                0,
            ));
        }
        if let Some(c) = self.longitudinal_stiffness {
            positive(SRC, "longitudinal_stiffness", c)?;
        }
        self.odometry.validate(SRC)?;
        Ok(())
    }
}
