//! The rapier2d world: static colliders for the map, switchable doors, fixed-step stepping.

mod colliders;
mod config;
mod doors;
mod world;

pub use colliders::ColliderKind;
pub use config::WorldConfig;
pub(crate) use doors::DoorState;
pub use world::World;

/// The doors of a world, in map order.
pub(crate) type DoorStates = [DoorState];
