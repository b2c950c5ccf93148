//! Where each derived number of a [`crate::RobotModel`] came from, so `robot inspect` can say
//! which values were read, which were given, and which were guessed.

use serde::{Deserialize, Serialize};

/// The origin of one derived value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Derived {
    /// Read from the URDF by the documented rule.
    Urdf,
    /// Given by the caller ([`crate::UrdfOptions`]).
    Option,
    /// The URDF lacks it; a documented fallback supplied it (see the value's docs).
    Fallback,
}

impl Derived {
    /// `urdf`, `option` or `fallback`.
    pub fn label(self) -> &'static str {
        match self {
            Derived::Urdf => "urdf",
            Derived::Option => "option",
            Derived::Fallback => "fallback",
        }
    }
}

/// The origin of each value the simulation derives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Provenance {
    /// The drive joints: found by the axle rule, or named.
    pub drive_joints: Derived,
    /// The wheel radius: a cylinder or sphere, given, or the axle's height above the ground
    /// when the wheels are meshes.
    pub wheel_radius: Derived,
    /// The wheel separation: the joint origins, or given.
    pub wheel_separation: Derived,
    /// The footprint: the base link's collision, given, or a fallback (its visual, the
    /// rectangle around the other links).
    pub footprint: Derived,
    /// The laser mount: found by name, or named.
    pub laser_mount: Derived,
}

/// How the robot is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DriveKind {
    /// One driven wheel per side, casters for support.
    Differential,
    /// Two (or more) driven wheels per side, each side's wheels commanded alike: turning
    /// scrubs the wheels sideways, so the effective track is wider than the geometric one.
    SkidSteer,
}

impl DriveKind {
    /// `differential` or `skid_steer`.
    pub fn label(self) -> &'static str {
        match self {
            DriveKind::Differential => "differential",
            DriveKind::SkidSteer => "skid_steer",
        }
    }
}
