//! World construction options.

use serde::{Deserialize, Serialize};

use crate::error::WorldError;

fn default_dt() -> f64 {
    0.02
}

fn default_prediction_distance() -> f64 {
    0.08
}

fn default_solver_iterations() -> usize {
    4
}

fn default_people_rate_hz() -> f64 {
    25.0
}

/// Options for [`crate::World::new`]. Serde so a scenario file can carry it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldConfig {
    /// Fixed physics step, seconds (default 0.02 s = 50 Hz, Webots' order of step; its default
    /// is 32 ms). The tyre solve works in impulses, so it is stable at any step (no stiffness
    /// to resolve), but how much a wheel spins on a slippery floor depends on the step: the
    /// wet-tiles run of robots' `drive_odometry` test measures a slip ratio of 0.0114 at
    /// 0.005 s, 0.0123 at 0.01 s and 0.0180 at 0.02 s. Set 0.01 s or less where slip
    /// magnitudes matter more than speed (0.01 s costs 1.3x the instructions per simulated
    /// second). Contacts are caught before impact by the speculative margin
    /// [`WorldConfig::prediction_distance`], sized for this step, and the robot's chassis has
    /// CCD besides. Every robots and world test (slip on the wet tiles, spin in place,
    /// calibration error, the seeded 2 m/s wall-ramming test that allows 5 mm of contact
    /// softness, door and person contacts) holds at this step. Rapier's step costs about the
    /// same whatever its length, so a simulated second costs 0.75x what it did at 0.01 s
    /// (measured 2026-12-14 on a robots-only route loop with 10 people, not the suite's path:
    /// 946 M -> 723 M instructions per 120 simulated s).
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Rapier's speculative-contact distance, metres (`normalized_prediction_distance` at
    /// length unit 1; default 0.08). A contact is created once two shapes are this close and
    /// keeps them from closing more than the gap in one step, so it must exceed the fastest
    /// approach per step: robot and person head-on at 2 + 1.3 m/s over 0.02 s is 6.6 cm.
    /// Measured at dt 0.02 s: 0.05 lets the 2 m/s wall-ramming robot sink more than 5 mm into
    /// a wall, 0.08 does not. Rapier's own default, 0.02, suits steps of 1/60 s and slower
    /// bodies.
    #[serde(default = "default_prediction_distance")]
    pub prediction_distance: f64,
    /// Run rapier's incremental broad-phase BVH optimization every step (default false).
    /// The pass only rebuilds subtrees for query speed; the trajectories were the same without
    /// it wherever compared (a robot route with 10, 20 and 40 people: the same final pose and
    /// back-offs; pinned by a test for 12 walkers over 60 s, 3 seeds, bit for bit). In these
    /// worlds, a few dozen static solids and up to a few dozen moving discs re-inserted as
    /// they move, it cost 12% of a step and bought nothing (measured 2026-12-14 on a
    /// robots-only route loop, not the suite's path: 1501x -> 1715x real time per core with 10
    /// people over 1200 s, and no slow-down over an hour simulated). Rapier recommends it for scenes
    /// whose many moving bodies drift far from where they were inserted; turn it on for such
    /// a world.
    #[serde(default)]
    pub broad_phase_optimization: bool,
    /// Seed for everything random the world does itself (people's routes and pauses).
    #[serde(default)]
    pub seed: u64,
    /// Rapier solver iterations per step (default 4).
    #[serde(default = "default_solver_iterations")]
    pub solver_iterations: usize,
    /// How often the people steer (social force + path following), Hz (default 25: every
    /// 2nd step at the default 50 Hz physics). Between updates each person keeps the velocity
    /// it chose (rapier's contacts still act on it), so a person's reaction time is one update
    /// period, 40 ms: well inside a walker's own (Helbing's relaxation time is 0.5 s), and the
    /// explicit update stays stable (the stiffest term, the wall force's gradient ~40 s^-2 at
    /// contact, gives k dt^2 = 0.064 << 4), while the per-step cost of a crowd drops by the
    /// physics/steering rate ratio. Rounded to a whole number of physics steps (at least one).
    #[serde(default = "default_people_rate_hz")]
    pub people_rate_hz: f64,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            dt: default_dt(),
            seed: 0,
            prediction_distance: default_prediction_distance(),
            broad_phase_optimization: false,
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

    /// Refuses a step, speculative margin, solver or steering rate rapier or the people could
    /// not work with, naming the first bad field.
    pub fn validate(&self) -> Result<(), WorldError> {
        // Both reach rapier as f32: a value that is positive as f64 but 0 or inf as f32
        // (1e-50, 1e39) is as wrong as a negative one.
        let in_range = |v: f64, max: f64| (v as f32) > 0.0 && v <= max;
        if !in_range(self.dt, 1.0) {
            return Err(WorldError::invalid(
                "<world config>",
                "dt",
                "a step in (0, 1] seconds",
                self.dt.to_string(),
            ));
        }
        if !in_range(self.prediction_distance, 1.0) {
            return Err(WorldError::invalid(
                "<world config>",
                "prediction_distance",
                "a distance in (0, 1] metres",
                self.prediction_distance.to_string(),
            ));
        }
        if self.solver_iterations == 0 {
            return Err(WorldError::invalid(
                "<world config>",
                "solver_iterations",
                "at least 1",
                "0",
            ));
        }
        if !(self.people_rate_hz.is_finite() && self.people_rate_hz > 0.0) {
            return Err(WorldError::invalid(
                "<world config>",
                "people_rate_hz",
                "a steering rate > 0 Hz",
                self.people_rate_hz.to_string(),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::WorldConfig;

    #[test]
    fn people_steer_at_their_configured_rate() {
        let c = WorldConfig::default();
        // 25 Hz at the default 50 Hz physics: every 2nd step.
        assert_eq!(
            (c.dt, c.people_rate_hz, c.people_steer_every()),
            (0.02, 25.0, 2)
        );
        let fast = WorldConfig {
            people_rate_hz: 1000.0, // faster than physics: every step
            ..WorldConfig::default()
        };
        assert_eq!(fast.people_steer_every(), 1);
        assert!(c.validate().is_ok());
    }
}
