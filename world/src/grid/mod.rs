//! Occupancy grids: the nav_msgs-like type and rasterizing a world into one.

mod occupancy;
mod rasterize;

pub use occupancy::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
pub use rasterize::rasterize_obstacles;
