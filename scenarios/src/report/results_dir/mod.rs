//! The results directory as a reporter: every file of `--out` (meta, config, summary, each
//! run's result and series, each trial's record, log and bag) is written here from runner
//! events, atomically; `--resume` reads the finished runs back from here.

mod bag;
mod error;
mod layout;
mod resume;
mod writer;

pub use bag::write_bag;
pub use error::ResultsDirError;
pub use layout::{BAG_DIR, run_dir, trial_dir};
pub use writer::{ResultsDir, ResultsDirOptions};
pub(crate) use writer::{write_file, write_pretty};
