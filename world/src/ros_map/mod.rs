//! The ROS map_server format (YAML + PGM/PNG), both ways: export a rasterized world exactly as
//! `nav2_map_server` reads it, and load any map_server map as a world whose occupied cells are
//! static colliders (merged into rectangles so a 400 x 400 map stays cheap).

mod boxes;
mod export;
mod image;
mod load;
mod yaml;

pub use boxes::{merge_cells, merge_occupied};
pub use export::{FREE_PIXEL, OCCUPIED_PIXEL, UNKNOWN_PIXEL, export};
pub use image::{Gray, read_image, read_pgm, read_png, write_pgm};
pub use load::{RosMap, UnknownCells, load, load_spec};
pub use yaml::{MapMode, RosMapYaml};
