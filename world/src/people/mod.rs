//! People walking through the world: circular rapier bodies steered by a small social-force
//! model (Helbing & Molnár 1995, parameter names after pedsim) along paths planned on a
//! clearance grid, following looping waypoint routes or random tours between free goals.

mod crowd;
mod landmarks;
mod navgrid;
mod person;
mod planner;
mod region;
mod social_force;
mod spec;
mod tables;
mod world_api;

pub use crowd::Crowd;
pub use landmarks::{LANDMARKS, Landmarks};
pub use navgrid::NavGrid;
pub use planner::{plan as plan_path, plan_with as plan_path_with};
pub use spec::{Behaviour, CrowdSpec, PersonId, PersonSpec, PersonState, SocialForceParams};
