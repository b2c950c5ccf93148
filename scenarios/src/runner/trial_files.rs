//! The per-trial files of a results directory, beside the trial's localizer runs:
//! `runs/<scenario>/<trial>/trial.json` always (what `locbench score` needs to score a
//! trajectory produced elsewhere against this trial), and with `--mcap` the rosbag2
//! directory `runs/<scenario>/<trial>/bag/` (the sensor log, the truth, the events and each
//! localizer's estimates and particles).
//!
//! The bag's localizer topics come from replaying each localizer a second time with the seed
//! of its scored run: replays are deterministic, so these are the scored estimates, plus the
//! covariances and particle clouds the scorers do not keep.

use std::path::{Path, PathBuf};

use super::execute::{RunError, RunOptions};
use super::prepare::{Prepared, SimError};
use crate::imported::trial::{TRIAL_FILE, TrialRecord};
use crate::log::SensorLog;
use crate::report::files::write_atomic;
use crate::rosbag::{record_track, write_rosbag2};
use crate::seed::derive_seed;

/// The directory of a trial's files: `runs/<scenario>/<trial>`.
pub fn trial_dir(out: &Path, scenario: &str, trial: u32) -> PathBuf {
    out.join("runs").join(scenario).join(trial.to_string())
}

/// The bag directory name inside a trial's directory.
pub const BAG_DIR: &str = "bag";

/// Writes `trial.json` (and with `opts.write_mcap` the bag) for a simulated trial; nothing
/// without a results directory or when the simulation failed.
pub fn write_trial_files(
    p: &Prepared,
    trial: u32,
    sim: &Result<SensorLog, SimError>,
    opts: &RunOptions,
) -> Result<(), RunError> {
    let (Some(out), Ok(log)) = (&opts.out_dir, sim) else {
        return Ok(());
    };
    let s = &p.scenario.spec;
    let dir = trial_dir(out, &s.name, trial);
    let record = TrialRecord::of(log, s.task.kind, s.criterion);
    let path = dir.join(TRIAL_FILE);
    let json = serde_json::to_vec(&record).unwrap_or_default();
    write_atomic(&path, &json).map_err(|source| RunError::Io { path, source })?;
    if opts.write_mcap {
        let seed = derive_seed(opts.master_seed, &p.scenario.seed_name, trial, "localizer");
        let tracks: Vec<_> = p
            .scenario
            .localizers()
            .iter()
            // Built-in localizers are replayed for their covariances and particles; an
            // external process or a custom factory is not started a second time, so its
            // topics are left out of the bag.
            .filter_map(|e| Some(record_track(&e.name, log, e.spec.as_ref()?, seed)))
            .collect();
        write_rosbag2(&dir.join(BAG_DIR), log, &tracks)?;
    }
    Ok(())
}
