//! Robots for locbench: a differential-drive robot described by URDF, driven through rapier2d
//! with friction-limited tyres, and the wheel-encoder odometry it would report.

pub mod inspect;
pub mod urdf;

pub use urdf::{
    Footprint, FootprintShape, FootprintSource, LaserMount, RobotModel, UrdfError, UrdfOptions,
    WheelSpec,
};
