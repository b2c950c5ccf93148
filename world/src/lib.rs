//! The simulated world of locbench: the map format (with the embedded Apartment), a rapier2d
//! physics world with switchable doors and friction zones, people walking by a social-force
//! model, a 2D LiDAR built on parry2d ray casts, navigation on clearance grids,
//! rasterization to occupancy grids, the ROS map_server format (export and import), and PNG
//! rendering. [`World`] composes them; the crate's README describes how.

pub mod commands;
mod error;
mod facade;
mod geometry;
pub mod grid;
mod lidar;
mod map;
mod nav;
pub mod people;
mod physics;
mod render;
pub mod ros_map;

pub use error::WorldError;
pub use facade::World;
pub use geometry::{Obstacle, Pose2, Rect, normalize_angle};
pub use grid::OccupancyGrid;
pub use lidar::{LaserScan, LidarNoise, LidarSpec, RayCaster, gaussian};
pub use map::{BoxSpec, DoorSpec, FrictionZone, MapSpec, RoomSpec, WallSpec};
pub use nav::{LANDMARKS, Landmarks, NavGrid, plan_path, plan_path_with};
pub use people::{Behaviour, CrowdSpec, PersonId, PersonSpec, PersonState, SocialForceParams};
pub use physics::{ColliderKind, WorldConfig};
pub use render::{Canvas, RenderOptions, render, render_png};

/// The portable seeded generator every random part of the world uses.
pub use rand_xoshiro::Xoshiro256PlusPlus;
/// The rapier2d this crate is built on (and its parry2d), re-exported so dependants use the
/// exact same types (`RigidBodyHandle`, `PhysicsWorld`, ...).
pub use rapier2d;
