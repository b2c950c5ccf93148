//! The scorecard as a reporter: printed on stdout when the run finishes.

use std::sync::Mutex;

use super::tasks::scorecard;
use crate::events::{Reporter, RunnerEvent};

/// Prints the scorecard of the summary when the run finishes (not when a signal stopped it:
/// the partial summary is only in the results directory, for `--resume`), and remembers
/// that it did.
#[derive(Debug, Default)]
pub struct ScorecardPrinter {
    printed: Mutex<bool>,
}

impl ScorecardPrinter {
    /// A printer that has printed nothing yet.
    pub fn new() -> ScorecardPrinter {
        ScorecardPrinter::default()
    }

    /// Whether the scorecard was printed.
    pub fn printed(&self) -> bool {
        self.printed.lock().is_ok_and(|p| *p)
    }
}

impl Reporter for ScorecardPrinter {
    fn on_event(&self, event: &RunnerEvent) {
        if let RunnerEvent::Finished { summary, .. } = event
            && !summary.interrupted
        {
            print!("{}", scorecard(summary));
            if let Ok(mut p) = self.printed.lock() {
                *p = true;
            }
        }
    }
}
