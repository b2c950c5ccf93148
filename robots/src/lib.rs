//! Robots for locbench: a differential-drive or skid-steer robot described by URDF, driven through rapier2d
//! with friction-limited tyres, and the wheel-encoder odometry it would report.

pub mod drive;
mod error;
pub mod inspect;
pub mod navigation;
pub mod odometry;
pub mod urdf;

pub use drive::{DriveConfig, Robot, SlipStats};
pub use error::RobotError;
pub use navigation::{Driver, FollowerConfig, RouteFollower, Tour, TourError, Twist, random_tour};
pub use odometry::OdometryCalibration;
pub use urdf::{
    Derived, DriveKind, Footprint, FootprintShape, FootprintSource, LaserMount, Provenance,
    RobotModel, Side, UrdfError, UrdfOptions, WheelSpec,
};
