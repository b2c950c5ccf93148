//! Localizers that see only what a real robot's localizer sees: odometry poses, laser scans
//! in `sensor_msgs/LaserScan` form with the sensor's mount pose, and the occupancy map they
//! were given. This crate depends on none of the simulator's crates; that boundary is what
//! keeps the suite's scores honest.

pub mod core;
pub mod grid;
pub mod mixture;
pub mod models;
pub mod nav2;
pub mod pf;
pub mod proposal;
pub mod spec;

pub use core::distance_field::DistanceField;
pub use core::error::LocalizerError;
pub use core::grid_map::{CellState, OccupancyGrid};
pub use core::localizer::{Diagnostics, Estimate, Initialization, Localizer, WeightedPose};
pub use core::pose::{OdometryControl, Pose2, normalize_angle};
pub use core::rng::{FilterRng, filter_rng, substream_seed};
pub use core::scan::{LaserScan, SensorMount};
pub use grid::{GridConfig, GridLocalizer};
pub use spec::{
    AmclConfig, InjectorKind, LaserModelType, LocalizerSpec, MclConfig, MixtureMclConfig,
    Nav2AmclConfig, RobotModelType, build,
};
