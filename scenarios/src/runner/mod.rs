//! The runner: simulate each (scenario, seed) once, replay the log into every localizer,
//! score, and report through events.

pub mod dispatch;
pub mod evaluate;
pub mod execute;

pub mod fingerprint;
pub mod partition_env;
pub mod partition_env_error;
mod partition_slurm;
mod plan;
pub mod prepare;
pub mod seeding;
pub mod simulation;

pub use dispatch::replay_entry;
pub use evaluate::{Replay, region_masses, replay, replay_into, replay_with};
pub use execute::{RunOptions, config_digests, run};
pub use fingerprint::config_fingerprint;
pub use partition_env::{PartitionEnvError, SCHEDULER_VARIABLES, from_env};
pub use prepare::{ConfigJson, Prepared, SimError, prepare};
pub use simulation::simulate;
