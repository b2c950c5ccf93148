//! The runner: simulate each (scenario, seed) once, replay the log into every localizer,
//! score, and report through events.

pub mod detour;
pub mod dispatch;
pub mod evaluate;
pub mod events;
pub mod execute;
pub mod fingerprint;
pub mod partition_env;
pub mod partition_env_error;
mod partition_slurm;
pub mod prepare;
pub mod rejoin;
pub mod seeding;
pub mod simulate;
pub mod trial_files;

pub use crate::results::{Meta, Partition, PartitionSource, RunKey, RunResult};
pub use dispatch::replay_entry;
pub use evaluate::{Replay, region_masses, replay, replay_into, replay_with};
pub use events::{
    ProgressReporter, Reporter, Reporters, RunnerEvent, Silent, TrialOutcome, TrialRun,
};
pub use execute::{RunError, RunOptions, config_digest, run, run_dir};
pub use fingerprint::config_fingerprint;
pub use partition_env::{PartitionEnvError, SCHEDULER_VARIABLES, from_env};
pub use prepare::{Prepared, SimError, prepare};
pub use simulate::simulate;
pub use trial_files::{BAG_DIR, trial_dir, write_bag, write_trial_files};
