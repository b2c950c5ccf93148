//! The vocabulary every localizer shares: poses, controls, scans, maps and the trait.

pub mod distance_field;
pub mod error;
pub mod grid_map;
pub mod grid_raycast;
pub mod localizer;
pub mod pose;
pub mod rng;
pub mod scan;
