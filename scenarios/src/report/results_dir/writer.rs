//! [`ResultsDir`]: the reporter that writes a results directory.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::Serialize;

use super::bag::write_bag;
use super::error::ResultsDirError;
use super::layout::{log_file, run_dir, trial_dir};
use crate::events::{Reporter, RunnerEvent, TrialOutcome};
use crate::imported::trial::{TRIAL_FILE, TrialRecord};
use crate::report::files::{timeseries_csv, tum, write_atomic};
use crate::results::RunResult;
use crate::scoring::StepRecord;
use crate::spec::ScenarioSpec;

/// What a results directory holds beyond the files it always has.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ResultsDirOptions {
    /// Each run's CSV time series and TUM trajectories.
    pub write_series: bool,
    /// Each sensor log as `logs/<scenario>/<trial>.json`.
    pub write_logs: bool,
    /// Each trial as a ROS 2 bag, `runs/<scenario>/<trial>/bag/` (the runner must record
    /// tracks: see `RunOptions::record_particles`).
    pub write_mcap: bool,
}

/// Writes every file of a results directory from the runner's events: `meta.json` and
/// `config.json` at the plan, a trial's files (its record, log, bag, and each run's result
/// and series, `result.json` last so that its presence marks the run finished) when the trial
/// finishes, `summary.json` at the end. Every file is written atomically. A write that fails
/// is kept and returned by [`ResultsDir::finish`]; the files after it are still attempted.
pub struct ResultsDir {
    out: PathBuf,
    options: ResultsDirOptions,
    error: Mutex<Option<ResultsDirError>>,
}

impl ResultsDir {
    /// A reporter writing into `out` (created as needed).
    pub fn new(out: impl Into<PathBuf>, options: ResultsDirOptions) -> ResultsDir {
        ResultsDir {
            out: out.into(),
            options,
            error: Mutex::new(None),
        }
    }

    /// The directory.
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// The runs of an earlier, interrupted run into this directory (`--resume`): see
    /// [`super::resume::finished_runs`].
    pub fn finished_runs(&self) -> Vec<RunResult> {
        super::resume::finished_runs(&self.out)
    }

    /// The first write that failed, if any.
    pub fn finish(self) -> Result<(), ResultsDirError> {
        match self.error.into_inner() {
            Ok(None) => Ok(()),
            Ok(Some(e)) => Err(e),
            Err(poisoned) => poisoned.into_inner().map_or(Ok(()), Err),
        }
    }

    fn keep(&self, r: Result<(), ResultsDirError>) {
        if let Err(e) = r
            && let Ok(mut first) = self.error.lock()
            && first.is_none()
        {
            *first = Some(e);
        }
    }

    fn trial(&self, t: &TrialOutcome) -> Result<(), ResultsDirError> {
        let s = &t.scenario;
        let events = match &t.log {
            Ok(log) => {
                let record = TrialRecord::of(log, s.task.kind, s.criterion);
                write_json(
                    &trial_dir(&self.out, &s.name, t.trial).join(TRIAL_FILE),
                    &record,
                )?;
                if self.options.write_logs {
                    write_json(&log_file(&self.out, &s.name, t.trial), &log.to_json())?;
                }
                log.event_descriptions()
            }
            Err(_) => Vec::new(),
        };
        for run in &t.runs {
            self.run(&run.result, &run.steps, &events, s)?;
        }
        if self.options.write_mcap
            && let Ok(log) = &t.log
        {
            write_bag(&self.out, log, &t.runs)?;
        }
        Ok(())
    }

    fn run(
        &self,
        r: &RunResult,
        steps: &[StepRecord],
        events: &[String],
        s: &ScenarioSpec,
    ) -> Result<(), ResultsDirError> {
        let dir = run_dir(&self.out, &r.key);
        if self.options.write_series {
            let csv = timeseries_csv(steps, &s.criterion, events);
            write_file(&dir.join("timeseries.csv"), csv.as_bytes())?;
            let (truth, estimate) = tum(steps);
            write_file(&dir.join("truth.tum"), truth.as_bytes())?;
            write_file(&dir.join("estimate.tum"), estimate.as_bytes())?;
        }
        // result.json last: its presence marks the run finished for resume.
        write_pretty(&dir.join("result.json"), r)
    }
}

impl Reporter for ResultsDir {
    fn on_event(&self, event: &RunnerEvent) {
        let written = match event {
            RunnerEvent::Planned { meta, config, .. } => {
                write_pretty(&self.out.join("meta.json"), meta)
                    .and_then(|()| write_pretty(&self.out.join("config.json"), config.as_ref()))
            }
            RunnerEvent::TrialFinished { trial } => self.trial(trial),
            RunnerEvent::Finished { summary, .. } => {
                write_pretty(&self.out.join("summary.json"), summary.as_ref())
            }
            RunnerEvent::Simulated { .. }
            | RunnerEvent::SimulationFailed { .. }
            | RunnerEvent::RunFinished { .. } => Ok(()),
        };
        self.keep(written);
    }
}

/// Writes `bytes` to `path` atomically.
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> Result<(), ResultsDirError> {
    write_atomic(path, bytes).map_err(|source| ResultsDirError::Io {
        path: path.to_path_buf(),
        source,
    })
}

fn serialize_error(path: &Path) -> impl FnOnce(serde_json::Error) -> ResultsDirError + '_ {
    move |source| ResultsDirError::Serialize {
        path: path.to_path_buf(),
        source,
    }
}

fn write_json(path: &Path, value: &impl Serialize) -> Result<(), ResultsDirError> {
    write_file(
        path,
        &serde_json::to_vec(value).map_err(serialize_error(path))?,
    )
}

/// Writes `value` as pretty JSON to `path` atomically; a value that cannot be serialized is
/// an error, never an empty file.
pub(crate) fn write_pretty(path: &Path, value: &impl Serialize) -> Result<(), ResultsDirError> {
    write_file(
        path,
        &serde_json::to_vec_pretty(value).map_err(serialize_error(path))?,
    )
}
