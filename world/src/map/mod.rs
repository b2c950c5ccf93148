//! The map format: a human-readable YAML description of a flat (walls, furniture, doors,
//! friction zones, named rooms) and its validating loader. The Apartment ships embedded.

mod load;
mod spec;
mod validate;

pub use spec::{BoxSpec, DoorSpec, FrictionZone, MapSpec, RoomSpec, WallSpec};
