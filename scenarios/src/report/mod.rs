//! Reports: `summary.json`, the terminal scorecard, CSV and TUM files, compare, merge.

pub mod compare;
mod compare_paired;
pub mod files;
mod finding;
pub mod merge;
pub mod merge_error;
pub mod paired;
pub mod parts;
mod progress;
mod results_dir;
pub mod scorecard;

pub use crate::results::{Aggregate, SCHEMA_VERSION, Summary, aggregate};
pub use compare::{Comparison, ToleranceValueError, Tolerances, TolerancesError, compare};
pub use finding::Finding;
pub use merge::merge;
pub use parts::{MergeError, Part, check_out, find_parts, merge_parts, read_part};
pub use progress::ProgressReporter;
pub use results_dir::{
    BAG_DIR, ResultsDir, ResultsDirError, ResultsDirOptions, run_dir, trial_dir, write_bag,
};
pub(crate) use results_dir::{write_file, write_pretty};
pub use scorecard::{ScorecardPrinter, scorecard};
