//! What the runner tells its reporters, and the reporter interface. The runner only emits
//! these events; reporters (the results directory, the progress bar, the scorecard, replay
//! pages) only consume them, as in cargo-nextest. Neither side imports the other: both
//! import this module.

mod event;
mod reporter;

pub use event::{RunnerEvent, TrialOutcome, TrialRun};
pub use reporter::{Reporter, Reporters, Silent};
