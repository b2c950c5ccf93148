//! The vocabulary every localizer shares: poses, controls, scans, maps and the trait.

mod distance_field;
mod error;
mod grid_map;
mod grid_raycast;
mod localizer;
mod pose;
mod rng;
mod scan;

pub use distance_field::DistanceField;
pub use error::LocalizerError;
pub(crate) use error::{check_non_negative, check_positive, check_weight};
pub use grid_map::{CellState, OccupancyGrid};
pub use grid_raycast::cast;
pub use localizer::{Diagnostics, Estimate, Initialization, Localizer, WeightedPose};
pub use pose::{OdometryControl, Pose2, normalize_angle};
pub use rng::{FilterRng, filter_rng, substream_seed};
pub use scan::{LaserScan, SensorMount};
