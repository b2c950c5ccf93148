//! Putting a trajectory produced elsewhere on a trial's tick times, so it is scored exactly
//! like a simulated localizer (same steps, same kidnap time, same hold durations).
//!
//! The estimate at a tick is the latest one stamped at or before it (a zero-order hold: what a
//! consumer of `/amcl_pose` had at that moment; AMCL publishes only after an update, every
//! `update_min_d` / `update_min_a` of motion). Before the first estimate a tick has none. A
//! stamp up to [`STAMP_TOLERANCE_S`] after a tick still counts for it, since TUM files round
//! stamps to microseconds. For `map` -> `odom` on `/tf`, the held transform is composed with
//! the odometry at the tick: the bag's own `/odom` (held likewise) when it has one, otherwise
//! the run's odometry, which is exact at the tick.

use localizers::Pose2;

use super::trial::TrialRecord;
use crate::scoring::StepRecord;
use crate::trajectory::{EstimateSource, StampedPose};

/// How far after a tick a stamp may be and still count for that tick, seconds.
pub const STAMP_TOLERANCE_S: f64 = 1e-4;

/// Index of the latest pose stamped at or before `t` (+ tolerance); `poses` in stamp order.
fn held(poses: &[StampedPose], t: f64) -> Option<usize> {
    poses
        .partition_point(|p| p.t <= t + STAMP_TOLERANCE_S)
        .checked_sub(1)
}

/// The estimate at each tick, and whether a new estimate arrived since the previous tick.
pub fn estimates_at_ticks(
    trial: &TrialRecord,
    source: &EstimateSource,
) -> Vec<(Option<Pose2>, bool)> {
    let mut last: Option<usize> = None;
    trial
        .ticks
        .iter()
        .map(|tick| {
            let (pose, idx) = match source {
                EstimateSource::Poses(ps) => {
                    let i = held(ps, tick.t);
                    (i.map(|i| ps[i].pose), i)
                }
                EstimateSource::MapToOdom { map_to_odom, odom } => {
                    let i = held(map_to_odom, tick.t);
                    let base = match odom {
                        Some(o) => held(o, tick.t).map(|j| o[j].pose),
                        None => Some(tick.odom_pose),
                    };
                    let pose = match (i, base) {
                        (Some(i), Some(b)) => Some(map_to_odom[i].pose.compose(&b)),
                        _ => None,
                    };
                    (pose, i)
                }
            };
            let fresh = idx.is_some() && idx != last;
            last = idx;
            (pose, fresh)
        })
        .collect()
}

/// The scorers' records of an external trajectory: no mode mass (an estimate counts as
/// confident, mass 1), no injection or lost signal (so never "detected"), no particles, and
/// no update times (they were measured elsewhere, if at all); a tick with a new estimate is
/// a correction.
pub fn steps(trial: &TrialRecord, source: &EstimateSource) -> Vec<StepRecord> {
    trial
        .ticks
        .iter()
        .zip(estimates_at_ticks(trial, source))
        .map(|(tick, (est, fresh))| {
            let mut s = StepRecord::without_estimate(tick.t, tick.true_pose);
            s.estimate = est;
            s.mass = if est.is_some() { 1.0 } else { 0.0 };
            // A new estimate since the last tick is the localizer's update: the step that
            // steps count.
            s.corrected = fresh;
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::imported::trial::{TRIAL_SCHEMA_VERSION, TrialTick};
    use crate::scoring::LocalizedCriterion;
    use crate::spec::TaskKind;

    fn trial() -> TrialRecord {
        TrialRecord {
            schema_version: TRIAL_SCHEMA_VERSION,
            scenario: "s".into(),
            trial: 0,
            task: TaskKind::Tracking,
            kidnap_t: None,
            criterion: LocalizedCriterion::default(),
            ticks: (1..=5)
                .map(|i| TrialTick {
                    t: i as f64 * 0.1,
                    odom_pose: Pose2::new(i as f64, 0.0, 0.0),
                    true_pose: Pose2::new(i as f64, 1.0, 0.0),
                    events: vec![],
                })
                .collect(),
        }
    }

    fn sp(t: f64, x: f64) -> StampedPose {
        StampedPose {
            t,
            pose: Pose2::new(x, 0.0, 0.0),
        }
    }

    #[test]
    fn latest_estimate_at_or_before_each_tick_is_held() {
        // 0.2000004 is within the tolerance after the tick at 0.2, so it counts for it.
        let src = EstimateSource::Poses(vec![sp(0.2000004, 7.0), sp(0.35, 8.0)]);
        let e = estimates_at_ticks(&trial(), &src);
        let xs: Vec<Option<f64>> = e.iter().map(|(p, _)| p.map(|p| p.x)).collect();
        assert_eq!(xs, vec![None, Some(7.0), Some(7.0), Some(8.0), Some(8.0)]);
        let fresh: Vec<bool> = e.iter().map(|(_, f)| *f).collect();
        assert_eq!(fresh, vec![false, true, false, true, false]);
    }

    #[test]
    fn map_to_odom_composes_with_the_runs_odometry() {
        let m2o = StampedPose {
            t: 0.0,
            pose: Pose2::new(0.5, 1.0, 0.0),
        };
        let src = EstimateSource::MapToOdom {
            map_to_odom: vec![m2o],
            odom: None,
        };
        let s = steps(&trial(), &src);
        assert_eq!(s[2].estimate, Some(Pose2::new(3.5, 1.0, 0.0)));
        assert_eq!(s[2].mass, 1.0);
        // With the bag's own odometry instead, held at each tick.
        let src = EstimateSource::MapToOdom {
            map_to_odom: vec![m2o],
            odom: Some(vec![sp(0.25, 10.0)]),
        };
        let s = steps(&trial(), &src);
        assert_eq!(s[1].estimate, None);
        assert_eq!(s[2].estimate.map(|p| p.x), Some(10.5));
    }
}
