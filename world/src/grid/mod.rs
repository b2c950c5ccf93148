//! Occupancy grids: the nav_msgs-like type, rasterizing a world into one, and A* on cells.

pub mod astar;
mod occupancy;
mod rasterize;

pub use occupancy::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
pub use rasterize::rasterize_obstacles;
