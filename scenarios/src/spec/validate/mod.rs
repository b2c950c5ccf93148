//! Values that parse but cannot run are refused here, before anything is simulated, with
//! the file, the line and the field. Two passes: [`validate_values`] needs nothing but the
//! file; [`validate_geometry`] checks poses and routes against the world's free space.

mod common;
mod events;
mod geometry;
mod localizer_entries;
mod route;
mod task;
#[cfg(test)]
mod tests;
mod values;

pub use common::{DEFAULT_MIN_KIDNAP_DISTANCE_M, is_valid_label};
pub use geometry::{FreeSpace, validate_geometry};
pub use values::validate_values;
