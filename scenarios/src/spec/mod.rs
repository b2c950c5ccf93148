//! Scenario files: the format, its validation, sweeps and the built-in suite.

pub mod builtin;
pub mod drive;
pub mod error;
pub mod lidar;
pub mod load;
pub mod localizer_entry;
pub mod localizer_spec;
pub mod locate;
pub mod nav2_file;
mod parse_error;
pub mod plain;
pub mod robot;
pub mod scenario;
pub mod sweep;
pub mod sweep_error;
pub mod types;
pub mod validate;
pub mod yaml_tree;

pub use crate::results::TaskKind;
pub use builtin::{BUILTIN, CHAPTER, builtin, builtin_all, builtin_suite};
pub use drive::DriveSpec;
pub use error::{At, SpecError};
pub use lidar::{LidarNoiseSpec, LidarSpec};
pub use load::{LoadedScenario, default_localizers, load_file, load_file_noted, load_str};
pub use localizer_entry::{LocalizerEntry, LocalizerSource};
pub use nav2_file::{Nav2FileError, Nav2Params, parse_nav2_params, read_nav2_params};
pub use plain::{Event, EventKind, Kidnap, KidnapTime, Route, RouteLimits, Scenario};
pub use robot::RobotSpec;
pub use scenario::ScenarioSpec;
pub use sweep::{SetArg, apply_set, expand_file_sweeps, parse_set};
pub use sweep_error::SweepError;
pub use types::*;
pub use validate::{FreeSpace, is_valid_label, validate_geometry, validate_values};
