//! What the runner tells its reporters. The runner only emits events; reporters (progress
//! bar, quiet CI output, tests) only consume them, as in cargo-nextest.

use std::sync::Arc;

use crate::log::SensorLog;
use crate::results::RunResult;
use crate::rosbag::TrackStep;
use crate::scoring::StepRecord;
use crate::spec::ScenarioSpec;

/// One localizer's run of a trial, with everything it produced.
#[derive(Debug, Clone)]
pub struct TrialRun {
    /// Its scores.
    pub result: RunResult,
    /// One record per tick (what the scores were computed from).
    pub steps: Vec<StepRecord>,
    /// Its track (estimate, covariance, thinned particles) per tick when recording was on,
    /// else empty.
    pub track: Vec<TrackStep>,
}

/// A simulated (scenario, trial) and all of its fresh localizer runs.
#[derive(Debug)]
pub struct TrialOutcome {
    /// The scenario variant.
    pub scenario: ScenarioSpec,
    /// The recorded log (with its scene).
    pub log: SensorLog,
    /// The runs replayed this time, in the scenario's localizer order.
    pub runs: Vec<TrialRun>,
    /// Runs of this trial reused from an interrupted run (no steps or track kept).
    pub reused: Vec<RunResult>,
}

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
    /// Every localizer of a (scenario, trial) has run: the log and what each produced, sent
    /// when the run records tracks ([`super::RunOptions::record_particles`]).
    TrialFinished {
        /// The trial.
        trial: Arc<TrialOutcome>,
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
            RunnerEvent::TrialFinished { .. } => {}
            RunnerEvent::Finished { .. } => self.bar.finish_and_clear(),
        }
    }
}
