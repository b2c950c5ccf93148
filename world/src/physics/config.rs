//! World construction options.

use serde::{Deserialize, Serialize};

fn default_dt() -> f64 {
    0.01
}

fn default_solver_iterations() -> usize {
    4
}

fn default_people_rate_hz() -> f64 {
    20.0
}

/// Options for [`crate::World::new`]. Serde so a scenario file can carry it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldConfig {
    /// Fixed physics step, seconds (default 0.01 s = 100 Hz). Small enough for everything the
    /// suite simulates: the tyre solve works in impulses and is exact at any step (no
    /// stiffness to resolve); a robot at its 1.5 m/s wheel-speed cap moves 15 mm per step,
    /// under rapier's 20 mm speculative-contact margin, and its chassis has CCD besides
    /// (the seeded 2 m/s wall-ramming test never tunnels); people walk at most 1.3 m/s and
    /// steer every 5th step (20 Hz). Every robots and world test (slip on the wet tiles, spin
    /// in place, calibration error, door and wall contacts) holds unchanged at this step, and
    /// it halves the cost of a simulated second against the earlier 0.005 s.
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Seed for everything random the world does itself (people's routes and pauses).
    #[serde(default)]
    pub seed: u64,
    /// Rapier solver iterations per step (default 4).
    #[serde(default = "default_solver_iterations")]
    pub solver_iterations: usize,
    /// How often the people steer (social force + path following), Hz (default 20). Between
    /// updates each person keeps the velocity it chose (rapier's contacts still act on it), so
    /// a person's reaction time is one update period, 50 ms: well inside a walker's own
    /// (Helbing's relaxation time is 0.5 s), and the explicit update stays stable (the stiffest
    /// term, the wall force's gradient ~40 s^-2 at contact, gives k dt^2 = 0.1 << 4), while the
    /// per-step cost of a crowd drops by the physics/steering rate ratio (5 at dt = 10 ms).
    /// Rounded to a whole number of physics steps (at least one).
    #[serde(default = "default_people_rate_hz")]
    pub people_rate_hz: f64,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            dt: default_dt(),
            seed: 0,
            solver_iterations: default_solver_iterations(),
            people_rate_hz: default_people_rate_hz(),
        }
    }
}

impl WorldConfig {
    /// Physics steps per people-steering update: `round(1 / (people_rate_hz * dt))`, at least 1.
    pub fn people_steer_every(&self) -> u64 {
        ((1.0 / (self.people_rate_hz * self.dt)).round() as u64).max(1)
    }
}
