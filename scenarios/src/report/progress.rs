//! The progress bar: a reporter that draws an indicatif bar over localizer runs on stderr and
//! prints what failed as it happens.

use crate::events::{Reporter, RunnerEvent};

/// An indicatif progress bar over localizer runs, on stderr.
pub struct ProgressReporter {
    bar: indicatif::ProgressBar,
}

impl Default for ProgressReporter {
    fn default() -> Self {
        Self::new()
    }
}

impl ProgressReporter {
    /// A hidden bar until the plan arrives.
    pub fn new() -> Self {
        let bar = indicatif::ProgressBar::new(0);
        let style = indicatif::ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} runs  {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
        bar.set_style(style);
        Self { bar }
    }
}

impl Reporter for ProgressReporter {
    fn on_event(&self, event: &RunnerEvent) {
        match event {
            RunnerEvent::Planned { runs, reused, .. } => {
                self.bar.set_length(*runs as u64);
                if *reused > 0 {
                    self.bar
                        .println(format!("resuming: {reused} finished runs reused"));
                }
            }
            RunnerEvent::Simulated {
                scenario, trial, ..
            } => self.bar.set_message(format!("{scenario}/{trial}")),
            RunnerEvent::SimulationFailed {
                scenario,
                trial,
                error,
            } => {
                self.bar
                    .println(format!("simulation {scenario}/{trial} failed: {error}"));
                self.bar.set_message(format!("{scenario}/{trial}"));
            }
            RunnerEvent::RunFinished { result, .. } => {
                if let Some(f) = &result.failure {
                    self.bar.println(format!("{}: {f}", result.key.path()));
                }
                self.bar.inc(1);
            }
            RunnerEvent::TrialFinished { .. } => {}
            RunnerEvent::Finished { .. } => self.bar.finish_and_clear(),
        }
    }
}
