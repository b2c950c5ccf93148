//! A trial's ROS 2 bag, `runs/<scenario>/<trial>/bag/`: the sensor log, the truth, the events
//! and each localizer's estimates and particles, written once every localizer of the trial has
//! run, from the tracks recorded during the scored replays.

use std::path::Path;

use super::error::ResultsDirError;
use super::layout::{BAG_DIR, trial_dir};
use crate::events::TrialRun;
use crate::log::SensorLog;
use crate::rosbag::track::thin;
use crate::rosbag::{MAX_PUBLISHED_PARTICLES, Track, write_rosbag2};

/// Writes the trial's ROS 2 bag, `runs/<scenario>/<trial>/bag/`, from the scored runs'
/// tracks: every localizer's estimates and particles, whatever its source (built-in, external
/// process or custom factory), are exactly what was scored. A run reused from an interrupted
/// run is not among `runs` and is left out.
pub fn write_bag(out: &Path, log: &SensorLog, runs: &[TrialRun]) -> Result<(), ResultsDirError> {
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
