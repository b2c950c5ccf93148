//! The simulated world of locbench: the map format (with the embedded Apartment), a rapier2d
//! physics world with switchable doors and friction zones, people walking by a social-force
//! model, a 2D LiDAR built on parry2d ray casts, rasterization to occupancy grids, the ROS
//! map_server format (export and import), and PNG rendering.

pub mod commands;
mod error;
pub mod geometry;
pub mod grid;
pub mod lidar;
pub mod map;
pub mod people;
pub mod physics;
pub mod render;
pub mod ros_map;

pub use error::WorldError;
pub use geometry::{Obstacle, Pose2, Rect};
pub use grid::OccupancyGrid;
pub use lidar::{LaserScan, LidarNoise, LidarSpec, RayCaster};
pub use map::{BoxSpec, DoorSpec, FrictionZone, MapSpec, RoomSpec, WallSpec};
pub use physics::{ColliderKind, World, WorldConfig};

/// The portable seeded generator every random part of the world uses.
pub use rand_xoshiro::Xoshiro256PlusPlus;
/// The rapier2d this crate is built on (and its parry2d), re-exported so dependants use the
/// exact same types (`RigidBodyHandle`, `PhysicsWorld`, ...).
pub use rapier2d;
