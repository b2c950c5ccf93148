//! World construction options.

use serde::{Deserialize, Serialize};

fn default_dt() -> f64 {
    0.005
}

fn default_solver_iterations() -> usize {
    4
}

/// Options for [`crate::World::new`]. Serde so a scenario file can carry it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldConfig {
    /// Fixed physics step, seconds (default 0.005 s = 200 Hz: small enough that a robot's tyre
    /// forces, applied once per step, integrate smoothly).
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Seed for everything random the world does itself (people's routes and pauses).
    #[serde(default)]
    pub seed: u64,
    /// Rapier solver iterations per step (default 4).
    #[serde(default = "default_solver_iterations")]
    pub solver_iterations: usize,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            dt: default_dt(),
            seed: 0,
            solver_iterations: default_solver_iterations(),
        }
    }
}
