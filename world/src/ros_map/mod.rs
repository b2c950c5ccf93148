//! The ROS map_server format (YAML + PGM/PNG), both ways: export a rasterized world exactly as
//! `nav2_map_server` reads it, and load any map_server map as a world whose occupied cells are
//! static colliders and whose unknown cells are unknown space (both merged into rectangles so
//! a large scanned map stays cheap).

mod boxes;
mod export;
mod image;
mod image_path;
mod load;
mod to_spec;
mod yaml;

pub use boxes::{merge_cells, merge_occupied};
pub use export::{FREE_PIXEL, OCCUPIED_PIXEL, UNKNOWN_PIXEL, export};
pub use image::{Gray, read_image, read_pgm, read_png, write_pgm};
pub use image_path::resolve_image;
pub use load::{RosMap, load, load_spec, load_spec_with, load_with};
pub use to_spec::UnknownCells;
pub use yaml::{MapMode, RosMapYaml};
