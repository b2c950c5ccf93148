//! Robot descriptions: URDF in, [`RobotModel`] out.

mod error;
mod footprint;
mod geometry;
mod inertia;
mod laser;
mod model;
mod options;
mod transform;
mod tree;
mod wheels;
mod xacro;

pub use error::UrdfError;
pub use footprint::{Footprint, FootprintShape, FootprintSource};
pub use laser::{LASER_NAMES, LaserMount};
pub use model::{RUSTY_URDF, RobotModel};
pub use options::UrdfOptions;
pub use transform::Transform3;
pub use wheels::WheelSpec;
