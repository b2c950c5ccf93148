//! Occupancy grids: the nav_msgs-like type, rasterizing a world into one, resampling one to
//! another cell size, A* on cells and Dijkstra distance fields.

pub mod astar;
pub mod dijkstra;
mod occupancy;
mod rasterize;
mod resample;

pub use occupancy::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
pub use rasterize::rasterize_obstacles;
pub use resample::resample;
