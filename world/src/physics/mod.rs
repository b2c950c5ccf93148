//! The rapier2d state of a world: the map's static colliders, switchable doors and every body
//! robots and people insert, stepped at a fixed dt. Knows nothing of the LiDAR or the people:
//! they read and steer this state from outside (see the crate's `facade`).

mod colliders;
mod config;
mod doors;
mod state;

pub use colliders::ColliderKind;
pub use config::WorldConfig;
pub(crate) use doors::DoorStates;
pub(crate) use state::Physics;
