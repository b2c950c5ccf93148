//! Where each file of a results directory lives:
//!
//! ```text
//! meta.json  config.json  summary.json
//! logs/<scenario>/<trial>.json                  (--write-logs)
//! runs/<scenario>/<trial>/trial.json            (what `locbench score` scores against)
//! runs/<scenario>/<trial>/bag/                  (--mcap)
//! runs/<scenario>/<trial>/<localizer>/result.json, timeseries.csv, truth.tum, estimate.tum
//! ```

use std::path::{Path, PathBuf};

use crate::results::RunKey;

/// The bag directory name inside a trial's directory.
pub const BAG_DIR: &str = "bag";

/// The directory of one run's files: `runs/<scenario>/<trial>/<localizer>`.
pub fn run_dir(out: &Path, key: &RunKey) -> PathBuf {
    trial_dir(out, &key.scenario, key.trial).join(&key.localizer)
}

/// The directory of a trial's files: `runs/<scenario>/<trial>`.
pub fn trial_dir(out: &Path, scenario: &str, trial: u32) -> PathBuf {
    out.join("runs").join(scenario).join(trial.to_string())
}

/// The sensor log file of a trial (`--write-logs`): `logs/<scenario>/<trial>.json`.
pub(super) fn log_file(out: &Path, scenario: &str, trial: u32) -> PathBuf {
    out.join("logs")
        .join(scenario)
        .join(format!("{trial}.json"))
}
