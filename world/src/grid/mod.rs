//! Occupancy grids: the nav_msgs-like type, rasterizing a world into one, A* on cells and
//! Dijkstra distance fields.

pub mod astar;
pub mod dijkstra;
mod occupancy;
mod rasterize;

pub use occupancy::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
pub use rasterize::rasterize_obstacles;
