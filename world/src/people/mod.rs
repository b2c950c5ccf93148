//! People walking through the world: circular rapier bodies steered by a small social-force
//! model (Helbing & Molnár 1995, parameter names after pedsim) along paths planned on the
//! clearance grid of `nav` (`world::NavGrid`), following looping waypoint routes or random tours between
//! free goals. The crowd steps on the rapier state it is handed and feels the walls through
//! the LiDAR's static grid.

mod crowd;
mod person;
mod placement;
mod social_force;
mod spec;
mod steering;

pub(crate) use crowd::Crowd;
pub use spec::{Behaviour, CrowdSpec, PersonId, PersonSpec, PersonState, SocialForceParams};
