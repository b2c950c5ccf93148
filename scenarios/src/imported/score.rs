//! `locbench score`: scores a trajectory produced elsewhere against a simulated trial's truth
//! with the same metrics and task semantics as the simulated localizers (tracking; kidnap
//! recovery from the recorded kidnap time; global convergence), writes it as one more
//! localizer run of that trial (`runs/<scenario>/<trial>/<name>/result.json`, `timeseries.csv`,
//! `truth.tum`, `estimate.tum`) and re-aggregates the results directory's `summary.json`, so
//! `compare` and the reports see it like any other localizer.

use std::path::{Path, PathBuf};

use super::sample::{estimates_at_ticks, steps};
use super::trial::{TRIAL_FILE, TrialError, TrialRecord};
use crate::report::files::{timeseries_csv, tum};
use crate::report::{ResultsDirError, write_file, write_pretty};
use crate::results::Summary;
use crate::results::{RunKey, RunResult};
use crate::scoring::StepRecord;
use crate::seed::stable_hash;
use crate::trajectory::{TrajectoryError, read_trajectory};

/// The `localizer_kind` of an externally produced run.
pub const EXTERNAL_KIND: &str = "external";

/// Why a trajectory could not be scored.
#[derive(Debug, thiserror::Error)]
pub enum ScoreError {
    /// The trajectory file.
    #[error(transparent)]
    Trajectory(#[from] TrajectoryError),
    /// The trial's `trial.json`.
    #[error(transparent)]
    Trial(#[from] TrialError),
    /// The results directory is not what `score` needs.
    #[error("{path}: {why}")]
    Layout {
        /// The directory or file.
        path: PathBuf,
        /// What was expected.
        why: String,
    },
    /// Writing a result failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// Writing a result or the summary failed (a write, or a value that cannot be
    /// serialized, which is never written as an empty file).
    #[error(transparent)]
    Write(#[from] ResultsDirError),
}

/// What `score` did.
#[derive(Debug, Clone)]
pub struct Scored {
    /// The new run's result.
    pub result: RunResult,
    /// What was read (`TUM`, `/amcl_pose`, `/tf ...`).
    pub from: String,
    /// Where its files went.
    pub run_dir: PathBuf,
    /// The re-aggregated summary.
    pub summary_path: PathBuf,
}

fn layout(path: &Path, why: impl Into<String>) -> ScoreError {
    ScoreError::Layout {
        path: path.to_path_buf(),
        why: why.into(),
    }
}

/// The trial directory `dir` names: itself when it holds `trial.json`, or a results
/// directory's only trial.
pub fn find_trial(dir: &Path) -> Result<PathBuf, ScoreError> {
    if dir.join(TRIAL_FILE).is_file() {
        return Ok(dir.to_path_buf());
    }
    let mut found = Vec::new();
    for sc in std::fs::read_dir(dir.join("runs"))
        .into_iter()
        .flatten()
        .flatten()
    {
        for tr in std::fs::read_dir(sc.path()).into_iter().flatten().flatten() {
            if tr.path().join(TRIAL_FILE).is_file() {
                found.push(tr.path());
            }
        }
    }
    found.sort();
    match found.len() {
        1 => Ok(found.remove(0)),
        0 => Err(layout(
            dir,
            format!(
                "expected a trial directory with {TRIAL_FILE} (results/runs/<scenario>/<trial>) or a results directory with one trial; found none (was it run by this locbench?)"
            ),
        )),
        n => Err(layout(
            dir,
            format!("{n} trials here; name one, e.g. {}", found[0].display()),
        )),
    }
}

/// Accepts the characters a scenario's localizer label may have.
fn check_name(name: &str, trial_dir: &Path) -> Result<(), ScoreError> {
    let ok = !name.is_empty()
        && name != crate::report::BAG_DIR
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.[]=,".contains(c));
    if !ok {
        return Err(layout(
            trial_dir,
            format!("--name {name:?}: expected letters, digits and `_-.[]=,` (and not `bag`)"),
        ));
    }
    let existing = trial_dir.join(name).join("result.json");
    if let Ok(text) = std::fs::read_to_string(&existing)
        && let Ok(r) = serde_json::from_str::<RunResult>(&text)
        && r.localizer_kind != EXTERNAL_KIND
    {
        return Err(layout(
            &existing,
            format!("a simulated localizer of this trial is named {name:?}; choose another --name"),
        ));
    }
    Ok(())
}

/// Scores `estimate` (TUM, MCAP, `.db3` or a rosbag2 directory; `topic` for bags) as the
/// localizer `name` of the trial at `run_dir`.
pub fn score_external(
    run_dir: &Path,
    estimate: &Path,
    topic: Option<&str>,
    name: &str,
) -> Result<Scored, ScoreError> {
    let trial_dir = find_trial(run_dir)?;
    check_name(name, &trial_dir)?;
    let root = trial_dir
        .ancestors()
        .nth(3)
        .filter(|r| r.join("summary.json").is_file())
        .ok_or_else(|| layout(&trial_dir, "expected it inside a results directory (<results>/runs/<scenario>/<trial>) with summary.json"))?
        .to_path_buf();
    let trial = TrialRecord::read(&trial_dir.join(TRIAL_FILE))?;
    let read = read_trajectory(estimate, topic)?;
    let records = steps(&trial, &read.source);
    let fresh = estimates_at_ticks(&trial, &read.source)
        .iter()
        .filter(|(_, f)| *f)
        .count();
    let key = RunKey {
        scenario: trial.scenario.clone(),
        trial: trial.trial,
        localizer: name.to_string(),
    };
    let digest = format!(
        "{:016x}",
        stable_hash(&[EXTERNAL_KIND, &estimate.display().to_string(), &read.from])
    );
    let mut result = RunResult::score(
        key,
        trial.task,
        EXTERNAL_KIND,
        digest,
        &records,
        None,
        None,
        trial.kidnap_t,
        &trial.criterion,
    );
    // Update times were not measured here; the share says how often a new estimate arrived.
    result.cost.corrected_share = if records.is_empty() {
        0.0
    } else {
        fresh as f64 / records.len() as f64
    };
    let dir = trial_dir.join(name);
    write_run_files(&dir, &records, &trial, &result)?;
    let summary_path = add_to_summary(&root, &result)?;
    Ok(Scored {
        result,
        from: read.from,
        run_dir: dir,
        summary_path,
    })
}

/// The run's files beside the built-in localizers': its series, the two TUM files and
/// `result.json`.
fn write_run_files(
    dir: &Path,
    records: &[StepRecord],
    trial: &TrialRecord,
    result: &RunResult,
) -> Result<(), ScoreError> {
    let csv = timeseries_csv(records, &trial.criterion, &trial.event_descriptions());
    write_file(&dir.join("timeseries.csv"), csv.as_bytes())?;
    let (truth, est) = tum(records);
    write_file(&dir.join("truth.tum"), truth.as_bytes())?;
    write_file(&dir.join("estimate.tum"), est.as_bytes())?;
    Ok(write_pretty(&dir.join("result.json"), result)?)
}

/// Adds `result` to the results directory's `summary.json` (replacing a run of the same key)
/// with its aggregates recomputed; returns the summary's path.
fn add_to_summary(root: &Path, result: &RunResult) -> Result<PathBuf, ScoreError> {
    let summary_path = root.join("summary.json");
    let text = std::fs::read_to_string(&summary_path).map_err(|source| ScoreError::Io {
        path: summary_path.clone(),
        source,
    })?;
    let old = Summary::from_json(&text, &summary_path.display().to_string())
        .map_err(|why| layout(&summary_path, why.to_string()))?;
    let mut runs: Vec<RunResult> = old
        .runs
        .into_iter()
        .filter(|r| r.key != result.key)
        .collect();
    runs.push(result.clone());
    let new = Summary::from_runs(runs, old.master_seed, old.git_revision, old.partition);
    write_pretty(&summary_path, &new)?;
    Ok(summary_path)
}
