//! Robot descriptions: URDF in, [`RobotModel`] out.

mod error;
mod footprint;
mod geometry;
mod inertia;
mod laser;
mod model;
mod notes;
mod options;
mod provenance;
mod reader;
mod schema;
mod transform;
mod tree;
mod wheel_set;
mod wheels;
mod xacro;

pub use error::UrdfError;
pub use footprint::{Footprint, FootprintShape, FootprintSource};
pub use laser::{LASER_NAMES, LaserMount};
pub use model::{RUSTY_URDF, RobotModel};
pub use options::UrdfOptions;
pub use provenance::{Derived, DriveKind, Provenance};
pub use transform::Transform3;
pub use wheels::{Side, WheelSpec};
