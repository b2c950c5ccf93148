//! The runner: simulate each (scenario, seed) once, replay the log into every localizer,
//! score, and report through events.

pub mod evaluate;
pub mod result;

pub use evaluate::{Replay, region_masses, replay};
pub use result::{RunKey, RunResult};
