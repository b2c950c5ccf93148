//! The per-trial files of a results directory, beside the trial's localizer runs:
//! `runs/<scenario>/<trial>/trial.json` always (what `locbench score` needs to score a
//! trajectory produced elsewhere against this trial), and with `--mcap` the rosbag2
//! directory `runs/<scenario>/<trial>/bag/` (the sensor log, the truth, the events and each
//! localizer's estimates and particles).
//!
//! The bag is written once every localizer of the trial has run, from the tracks recorded
//! during the scored replays (estimates with covariances, thinned particle clouds).

use std::path::{Path, PathBuf};

use super::events::TrialRun;
use super::execute::{RunError, RunOptions};
use super::prepare::{Prepared, SimError};
use crate::imported::trial::{TRIAL_FILE, TrialRecord};
use crate::log::SensorLog;
use crate::report::files::write_atomic;
use crate::rosbag::track::thin;
use crate::rosbag::{MAX_PUBLISHED_PARTICLES, Track, write_rosbag2};

/// The directory of a trial's files: `runs/<scenario>/<trial>`.
pub fn trial_dir(out: &Path, scenario: &str, trial: u32) -> PathBuf {
    out.join("runs").join(scenario).join(trial.to_string())
}

/// The bag directory name inside a trial's directory.
pub const BAG_DIR: &str = "bag";

/// Writes `trial.json` for a simulated trial; nothing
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
    Ok(())
}

/// Writes the trial's ROS 2 bag, `runs/<scenario>/<trial>/bag/`, from the scored runs'
/// tracks: every localizer's estimates and particles, whatever its source (built-in, external
/// process or custom factory), are exactly what was scored. A run reused from an interrupted
/// run is not among `runs` and is left out.
pub fn write_bag(out: &Path, log: &SensorLog, runs: &[TrialRun]) -> Result<(), RunError> {
    let tracks: Vec<Track> = runs
        .iter()
        .map(|r| {
            // A localizer that could not even start has no track: it is in the bag with no
            // estimate at any tick, as scored. Clouds are thinned to the bag's own cap
            // whatever a replay page asked to record.
            let steps = (0..log.ticks.len())
                .map(|i| {
                    let mut s = r.track.get(i).cloned().unwrap_or_default();
                    s.particles = s.particles.map(|ps| thin(&ps, MAX_PUBLISHED_PARTICLES));
                    s
                })
                .collect();
            Track {
                name: r.result.key.localizer.clone(),
                steps,
            }
        })
        .collect();
    let dir = trial_dir(out, &log.scenario, log.trial);
    write_rosbag2(&dir.join(BAG_DIR), log, &tracks)?;
    Ok(())
}
