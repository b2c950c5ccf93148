//! The 2D LiDAR: ray casts against everything physically present (walls, furniture, closed
//! doors, people, robots), returned as a `sensor_msgs/LaserScan`, with a seeded noise model.
//! It reads the rapier state through a [`Scene`] and never changes it.

mod beams;
mod cast;
mod laser_scan;
mod noise;
mod round;
mod scan;
mod scene;
mod scratch;
mod spec;
mod static_grid;
mod sweep;
mod ziggurat;

#[cfg(test)]
pub(crate) use beams::{Beams, beam_rays};
pub use cast::RayCaster;
pub use laser_scan::LaserScan;
pub use noise::gaussian;
pub(crate) use scene::Scene;
pub use spec::{LidarNoise, LidarSpec};
pub(crate) use static_grid::{Mailbox, StaticGrid};
#[cfg(test)]
pub(crate) use sweep::{movable_hits, static_hits};
