//! What a run produces, as data: run keys, each run's result, the summary and its aggregates,
//! the metadata of a results directory, and the schema version. This module needs neither
//! the runner nor the world (only the pure scoring types), so reporters, `compare`, `merge`
//! and outside tools read results through it alone.

mod aggregate;
mod cost;
mod failure;
mod key;
mod meta;
mod partition;
mod read_error;
mod run;
mod summary;
mod task;

pub use aggregate::{Aggregate, aggregate};
pub use cost::{CostFigures, LocalizerCost};
pub use failure::{RunFailure, SimulationFailure, SimulationFailureKind};
pub use key::RunKey;
pub use meta::{Meta, PartitionSource, git_revision};
pub use partition::{Partition, PartitionParseError};
pub use read_error::SummaryReadError;
pub use run::RunResult;
pub use summary::{READABLE_SCHEMA_VERSIONS, SCHEMA_VERSION, Summary};
pub use task::TaskKind;
