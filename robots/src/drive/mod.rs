//! Driving: the chassis as a rapier body, motors with torque and acceleration limits, and
//! friction-limited tyres (model and parameters documented in [`tyre`] and [`config`]).

pub mod chassis;
pub mod config;
pub mod motor;
pub mod robot;
pub mod slip;
pub mod tyre;

pub use config::{DriveConfig, GRAVITY, ResolvedDrive};
pub use robot::Robot;
pub use slip::SlipStats;
pub use tyre::{
    CREEP_MIN_SPEED, CasterContact, ChassisState, WheelContact, creep_compliance, solve_contacts,
};
