//! Driving routes on the world's navigation grid (`world::NavGrid` and `world::plan_path`, the
//! one planner and clearance grid the people walk by too): random tours between free goals,
//! detours around doors closed across the route, rejoining the route after a kidnap, obstacle
//! checks ahead, and a pure-pursuit route follower.

mod detour;
mod driver;
mod follower;
mod follower_config;
mod obstacle;
mod rejoin;
mod tour;

pub use detour::{
    BLOCKED_HORIZON_M, DETOUR_AFTER_BACK_OFFS, DETOUR_GOALS_TRIED, detour_route, path_blocked_ahead,
};
pub use driver::{Driver, DriverStatus};
pub use follower::{FollowerState, RouteFollower, Twist};
pub use follower_config::FollowerConfig;
pub use obstacle::{obstacle_ahead, obstacle_ahead_in_scan, obstacle_behind};
pub use rejoin::{nearest_segment, project_on_segment, rejoin_route};
pub use tour::{
    MIN_REGION_M2, START_DRAWS, Tour, TourError, random_free_pose, random_tour, region_area_m2,
    region_too_small, tour_region_cells,
};
