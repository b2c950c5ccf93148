//! The reporter interface and its two trivial implementations.

use super::event::RunnerEvent;

/// Consumes runner events; called from worker threads, so it must be `Sync`. A reporter that
/// can fail (writing files) keeps its first error and hands it back when asked (see
/// `report::ResultsDir::finish`): an event is never refused.
pub trait Reporter: Sync {
    /// Handles one event.
    fn on_event(&self, event: &RunnerEvent);
}

/// Several reporters, each given every event in order.
pub struct Reporters<'a>(pub Vec<&'a dyn Reporter>);

impl Reporter for Reporters<'_> {
    fn on_event(&self, event: &RunnerEvent) {
        for r in &self.0 {
            r.on_event(event);
        }
    }
}

/// A reporter that ignores everything (`--quiet`, tests).
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl Reporter for Silent {
    fn on_event(&self, _event: &RunnerEvent) {}
}
