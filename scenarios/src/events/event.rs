//! The events of a run, in the order the runner emits them: `Planned` once, then per
//! simulation `Simulated` or `SimulationFailed`, a `RunFinished` per localizer run and one
//! `TrialFinished`, then `Finished` once. Reused runs (`--resume`) are announced right after
//! `Planned`.

use std::sync::Arc;

use crate::log::SensorLog;
use crate::results::{Meta, RunResult, SimulationFailure, Summary};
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

/// A (scenario, trial) and all of its fresh localizer runs.
#[derive(Debug)]
pub struct TrialOutcome {
    /// The scenario variant.
    pub scenario: ScenarioSpec,
    /// The trial.
    pub trial: u32,
    /// The recorded log (with its scene), or why the world could not be simulated: then every
    /// run is a simulation failure with no steps.
    pub log: Result<SensorLog, SimulationFailure>,
    /// The runs replayed this time, in the scenario's localizer order.
    pub runs: Vec<TrialRun>,
    /// Runs of this trial reused from an interrupted run (no steps or track kept).
    pub reused: Vec<RunResult>,
}

/// One thing that happened during a run.
#[derive(Debug, Clone)]
pub enum RunnerEvent {
    /// The plan: simulations and localizer runs in this (part of the) run, how many runs a
    /// resume found already finished, and what a results directory records about the run.
    Planned {
        /// Simulations to do (excluding fully resumed ones).
        simulations: usize,
        /// Localizer runs in total (including resumed ones).
        runs: usize,
        /// Runs reused from a previous, interrupted run.
        reused: usize,
        /// The run's provenance (`meta.json`).
        meta: Box<Meta>,
        /// The effective configuration of every scenario (`config.json`).
        config: Arc<serde_json::Value>,
    },
    /// A simulation finished.
    Simulated {
        /// Scenario variant.
        scenario: String,
        /// Trial.
        trial: u32,
        /// Scans recorded.
        ticks: usize,
    },
    /// A world could not be simulated; its runs are recorded as simulation failures.
    SimulationFailed {
        /// Scenario variant.
        scenario: String,
        /// Trial.
        trial: u32,
        /// Why.
        error: SimulationFailure,
    },
    /// One localizer run finished (or was reused).
    RunFinished {
        /// The result.
        result: Box<RunResult>,
        /// True when it was reused from the results directory (resume).
        reused: bool,
    },
    /// Every localizer of a (scenario, trial) has run: the log and what each produced.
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
        /// The summary of every run (marked `interrupted` when a signal stopped the run).
        summary: Arc<Summary>,
    },
}
