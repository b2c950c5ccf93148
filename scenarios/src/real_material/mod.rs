//! The real-material matrix: every map_server map and every URDF of a fixtures folder, each
//! pair in a short tracking and a short kidnapped scenario, with a measure of how much
//! structure each map offers a LiDAR.

mod matrix;
mod structure;

pub use matrix::{RealMaterial, Skipped, real_material};
pub use structure::{BeamReturns, beam_returns};
