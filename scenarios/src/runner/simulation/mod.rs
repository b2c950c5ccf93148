//! Simulating one (scenario, trial) into a [`crate::log::SensorLog`].
//!
//! Per physics step (the world's `dt`, 20 ms by default): due events (doors, people, the
//! kidnap) are applied, a scan is recorded when a scan period starts, the robots crate's
//! route `Driver` (pure pursuit from the TRUE pose at 50 Hz, so the route is the same for every
//! localizer) sets the twist, then `robot.pre_step`, `world.step`, `robot.post_step`. Every
//! random stream is seeded by [`crate::seed::derive_seed`] from the master seed, the scenario,
//! the trial and a purpose: `world` (people), `lidar` (noise), `route` (random tour and start),
//! `start` (a given start's jitter), `kidnap` (time and target), `init` (initial belief),
//! `glitch` (glitched scans).

mod belief;
mod route;
mod trial;

pub use trial::{kidnap_time, simulate};
