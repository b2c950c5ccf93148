//! Navigation on a clearance grid, for anything that moves as a disc: the grid itself (a
//! rasterized map with the distance to the nearest solid), A* with line-of-sight shortcuts,
//! landmark (ALT) bounds that guide it, the free region reachable from a cell, and the
//! per-radius tables a planner keeps per door state. The people walk by it; the scenario
//! runner plans the robot's tours, detours and rejoins on it.

mod landmarks;
mod navgrid;
mod planner;
mod region;
mod tables;

pub use landmarks::{LANDMARKS, Landmarks};
pub use navgrid::NavGrid;
pub use planner::{plan as plan_path, plan_with as plan_path_with};
pub(crate) use tables::{WalkerTables, tables_for};
