//! Scenario files: the format, its validation, sweeps and the built-in suite.

pub mod error;
pub mod scenario;
pub mod types;
pub mod validate;

pub use error::{At, SpecError};
pub use scenario::ScenarioSpec;
pub use types::*;
pub use validate::{FreeSpace, is_valid_label, validate_geometry, validate_values};
