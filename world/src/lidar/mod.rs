//! The 2D LiDAR: ray casts against everything physically present (walls, furniture, closed
//! doors, people, robots), returned as a `sensor_msgs/LaserScan`, with a seeded noise model.

mod cast;
mod noise;
mod round;
mod scan;
mod scratch;
mod spec;
mod static_grid;
mod sweep;
mod ziggurat;

pub use cast::RayCaster;
pub use noise::gaussian;
pub use scan::LaserScan;
pub use spec::{LidarNoise, LidarSpec};
pub(crate) use static_grid::{Mailbox, StaticGrid};
