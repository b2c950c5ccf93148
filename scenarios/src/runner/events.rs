//! What the runner tells its reporters. The runner only emits events; reporters (progress
//! bar, quiet CI output, tests) only consume them, as in cargo-nextest.

use super::result::RunResult;

/// One thing that happened during a run.
#[derive(Debug, Clone)]
pub enum RunnerEvent {
    /// The plan: simulations and localizer runs in this (part of the) run, and how many runs a
    /// resume found already finished.
    Planned {
        /// Simulations to do (excluding fully resumed ones).
        simulations: usize,
        /// Localizer runs in total (including resumed ones).
        runs: usize,
        /// Runs reused from a previous, interrupted run.
        reused: usize,
    },
    /// A simulation finished (or failed: `error`).
    Simulated {
        /// Scenario variant.
        scenario: String,
        /// Trial.
        trial: u32,
        /// Scans recorded.
        ticks: usize,
        /// Why it failed, if it did (its runs are then scored as failures).
        error: Option<String>,
    },
    /// One localizer run finished (or was reused).
    RunFinished {
        /// The result.
        result: Box<RunResult>,
        /// True when it was reused from the results directory (resume).
        reused: bool,
    },
    /// Everything is done.
    Finished {
        /// Localizer runs in total.
        runs: usize,
        /// Runs that succeeded at their task.
        successes: usize,
    },
}

/// Consumes runner events; called from worker threads, so it must be `Sync`.
pub trait Reporter: Sync {
    /// Handles one event.
    fn on_event(&self, event: &RunnerEvent);
}

/// A reporter that ignores everything (`--quiet`, tests).
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl Reporter for Silent {
    fn on_event(&self, _event: &RunnerEvent) {}
}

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
                scenario,
                trial,
                error,
                ..
            } => {
                if let Some(e) = error {
                    self.bar
                        .println(format!("simulation {scenario}/{trial} failed: {e}"));
                }
                self.bar.set_message(format!("{scenario}/{trial}"));
            }
            RunnerEvent::RunFinished { result, .. } => {
                if let Some(f) = &result.failure {
                    self.bar.println(format!("{}: {f}", result.key.path()));
                }
                self.bar.inc(1);
            }
            RunnerEvent::Finished { .. } => self.bar.finish_and_clear(),
        }
    }
}
