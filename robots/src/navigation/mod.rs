//! Driving routes: A* planning on the inflated occupancy grid, random tours between free
//! goals, obstacle checks ahead, and a pure-pursuit route follower.

mod clearance;
mod driver;
mod follower;
mod follower_config;
mod obstacle;
mod planner;
mod tour;
mod tour_scene;

pub use clearance::{OCCUPIED_THRESHOLD, blocks, squared_distance_cells};
pub use driver::{Driver, DriverStatus};
pub use follower::{FollowerState, RouteFollower, Twist};
pub use follower_config::FollowerConfig;
pub use obstacle::{obstacle_ahead, obstacle_ahead_in_scan, obstacle_behind};
pub use planner::{Planner, plan_path};
pub use tour::{Tour, random_tour};
pub use tour_scene::{TourScene, TourSceneSpec};
