//! Replaying a sensor log into one localizer and recording what the scorers need. A localizer
//! that errors, panics or publishes a non-finite pose is stopped there and scored as a failure
//! (its remaining steps have no estimate), never allowed to take the run down.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

use localizers::{Diagnostics, Estimate, Localizer, LocalizerError, LocalizerSpec};

use crate::log::{SensorLog, StartBelief, Tick};
use crate::results::RunFailure;
use crate::rosbag::track::{TrackEstimate, TrackStep, thin_weighted};
use crate::scoring::{FilterTelemetry, StepRecord};
use crate::spec::RegionSpec;

/// What replaying a log into one localizer produced.
#[derive(Debug, Clone)]
pub struct Replay {
    /// One record per tick of the log.
    pub steps: Vec<StepRecord>,
    /// Why the localizer was stopped early, if it was.
    pub failure: Option<RunFailure>,
    /// The largest memory estimate the localizer gave after any update, bytes.
    pub memory_bytes: Option<u64>,
    /// The last stderr lines of an external localizer process that failed (else empty).
    pub stderr_tail: Vec<String>,
    /// With recording on, one entry per tick: the estimate with its covariance and a thinned
    /// particle cloud (for replay pages and bags); empty otherwise.
    pub track: Vec<TrackStep>,
}

/// Mass of `particles` inside each region (normalized by the total weight).
pub fn region_masses(d: &Diagnostics, regions: &[RegionSpec]) -> Option<Vec<f64>> {
    let ps = d.particles.as_ref()?;
    let total: f64 = ps.iter().map(|p| p.weight).sum();
    if !(total.is_finite() && total > 0.0) {
        return Some(vec![0.0; regions.len()]);
    }
    Some(
        regions
            .iter()
            .map(|r| {
                ps.iter()
                    .filter(|p| r.contains(p.pose.x, p.pose.y))
                    .map(|p| p.weight)
                    .sum::<f64>()
                    / total
                    + 0.0 // normalizes -0.0 (an empty sum) to 0.0 for the reports
            })
            .collect(),
    )
}

/// The text of a caught panic's payload (`"panic"` when it is neither a `&str` nor a
/// `String`).
pub(crate) fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// Replays `log` into a localizer built from `spec` with `seed`. Regions, when given, are
/// filled from the particles, which are then requested at every step. `record` turns on the
/// track (see [`replay_into`]).
pub fn replay(
    log: &SensorLog,
    spec: &LocalizerSpec,
    seed: u64,
    regions: &[RegionSpec],
    record: Option<usize>,
) -> Replay {
    let built = catch_unwind(AssertUnwindSafe(|| {
        localizers::build(spec, log.map.clone(), log.mount, seed)
    }));
    replay_built(log, built, regions, record)
}

/// Replays `log` into what building a localizer gave (its panic caught): a build error or
/// panic is the run's failure from the first tick.
pub(crate) fn replay_built(
    log: &SensorLog,
    built: std::thread::Result<Result<Box<dyn Localizer>, LocalizerError>>,
    regions: &[RegionSpec],
    record: Option<usize>,
) -> Replay {
    match built {
        Ok(Ok(l)) => replay_with(log, l, regions, record),
        Ok(Err(e)) => failed_from_start(
            log,
            RunFailure::BuildFailed {
                message: e.to_string(),
            },
        ),
        Err(p) => failed_from_start(
            log,
            RunFailure::BuildPanicked {
                message: panic_text(&*p),
            },
        ),
    }
}

pub(crate) fn failed_from_start(log: &SensorLog, why: RunFailure) -> Replay {
    Replay {
        steps: log
            .ticks
            .iter()
            .map(|t| StepRecord::without_estimate(t.t, t.true_pose))
            .collect(),
        failure: Some(why),
        memory_bytes: None,
        stderr_tail: Vec::new(),
        track: Vec::new(),
    }
}

/// Replays `log` into an already built localizer (any `Localizer`, e.g. a test double).
pub fn replay_with(
    log: &SensorLog,
    mut localizer: Box<dyn Localizer>,
    regions: &[RegionSpec],
    record: Option<usize>,
) -> Replay {
    replay_into(log, localizer.as_mut(), regions, record)
}

/// Replays `log` into `l`: initializes it from the log's start belief, then feeds it every
/// tick; from the first error, panic or non-finite estimate on it is no longer called and the
/// remaining steps have no estimate.
///
/// `record: Some(cap)` also keeps the track: per tick the estimate with its covariance and at
/// most `cap` particles (drawn where the mass is, see [`thin_weighted`]), taken from
/// [`Localizer::particles`] after the timed update, so recording changes no score, the
/// update times included.
pub fn replay_into(
    log: &SensorLog,
    l: &mut dyn Localizer,
    regions: &[RegionSpec],
    record: Option<usize>,
) -> Replay {
    let mut steps = Vec::with_capacity(log.ticks.len());
    let mut track = Vec::with_capacity(if record.is_some() { log.ticks.len() } else { 0 });
    let mut memory_bytes = None;
    let mut failure = initialize(l, &log.start);
    let want_particles = !regions.is_empty();
    for tick in &log.ticks {
        if failure.is_some() {
            steps.push(StepRecord::without_estimate(tick.t, tick.true_pose));
            continue;
        }
        let (d, est, update_ms) = match update_once(l, tick, want_particles) {
            Ok(v) => v,
            Err(why) => {
                failure = Some(why);
                steps.push(StepRecord::without_estimate(tick.t, tick.true_pose));
                continue;
            }
        };
        steps.push(step_record(tick, &d, est.as_ref(), update_ms, regions));
        if let Some(cap) = record {
            track.push(track_step(l, &d, est.as_ref(), cap));
        }
        // The peak over the run, not the last value: an adaptive filter (KLD) is smallest
        // once converged, and a run's memory budget is its largest footprint.
        memory_bytes = memory_bytes.max(l.memory_bytes().map(|b| b as u64));
    }
    if record.is_some() {
        // Ticks from a failure on have no estimate and no particles (they come last).
        track.resize(steps.len(), TrackStep::default());
    }
    Replay {
        steps,
        failure,
        memory_bytes,
        stderr_tail: Vec::new(),
        track,
    }
}

/// Starts `l` from the log's start belief; the failure if it refuses or panics.
fn initialize(l: &mut dyn Localizer, start: &StartBelief) -> Option<RunFailure> {
    let r = catch_unwind(AssertUnwindSafe(|| match start {
        StartBelief::Init(i) => l.initialize(i),
        StartBelief::Particles(p) => l.initialize_particles(p),
    }));
    match r {
        Ok(Ok(())) => None,
        Ok(Err(e)) => Some(RunFailure::InitializeFailed {
            message: e.to_string(),
        }),
        Err(p) => Some(RunFailure::InitializePanicked {
            message: panic_text(&*p),
        }),
    }
}

/// One timed update and the estimate after it, or the failure: an error, a panic or a
/// non-finite estimate.
fn update_once(
    l: &mut dyn Localizer,
    tick: &Tick,
    want_particles: bool,
) -> Result<(Diagnostics, Option<Estimate>, f64), RunFailure> {
    let started = Instant::now();
    let r = catch_unwind(AssertUnwindSafe(|| {
        let d = l.update(&tick.odom_pose, &tick.scan, want_particles)?;
        Ok::<_, localizers::LocalizerError>((d, l.estimate()))
    }));
    let update_ms = started.elapsed().as_secs_f64() * 1e3;
    let (d, est) = match r {
        Ok(Ok(v)) => v,
        Ok(Err(e)) => {
            return Err(RunFailure::Diverged {
                t_s: tick.t,
                message: e.to_string(),
            });
        }
        Err(p) => {
            return Err(RunFailure::Panicked {
                t_s: tick.t,
                message: panic_text(&*p),
            });
        }
    };
    if let Some(e) = &est
        && !(e.pose.is_finite() && e.mass.is_finite())
    {
        return Err(RunFailure::NonFiniteEstimate {
            t_s: tick.t,
            estimate: format!("{:?}", e.pose),
        });
    }
    Ok((d, est, update_ms))
}

/// What the scorers need of one update.
fn step_record(
    tick: &Tick,
    d: &Diagnostics,
    est: Option<&Estimate>,
    update_ms: f64,
    regions: &[RegionSpec],
) -> StepRecord {
    StepRecord {
        t: tick.t,
        true_pose: tick.true_pose,
        estimate: est.map(|e| e.pose),
        mass: est.map_or(0.0, |e| e.mass),
        p_inject: d.p_inject,
        lost_signal: d.lost_signal,
        update_ms,
        corrected: d.corrected,
        particle_count: d.particle_count,
        region_mass: if regions.is_empty() {
            None
        } else {
            region_masses(d, regions)
        },
        telemetry: FilterTelemetry {
            ess: d.ess,
            w_fast: d.w_fast,
            w_slow: d.w_slow,
            injected: d.injected,
            rejected_beams: d.rejected_beams,
        },
    }
}

/// The recorded estimate and at most `cap` particles of one update: the update's own, or
/// asked of the localizer after the timed update (so recording changes no score).
fn track_step(l: &dyn Localizer, d: &Diagnostics, est: Option<&Estimate>, cap: usize) -> TrackStep {
    TrackStep {
        estimate: est.map(|e| TrackEstimate {
            pose: e.pose,
            covariance: e.covariance,
        }),
        particles: d
            .particles
            .as_ref()
            .map(|ps| thin_weighted(ps, cap))
            .or_else(|| {
                catch_unwind(AssertUnwindSafe(|| l.particles()))
                    .ok()
                    .flatten()
                    .map(|ps| thin_weighted(&ps, cap))
            }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::log::{StartBelief, Tick};
    use localizers::Pose2;
    use localizers::{
        CellState, Estimate, Initialization, LaserScan, LocalizerError, OccupancyGrid, SensorMount,
    };
    use std::sync::Arc;

    /// Reports the truth it is fed through odometry (odom = map here), then misbehaves at
    /// update `bad_at`: `mode` 0 = NaN estimate, 1 = error, 2 = panic.
    struct Faulty {
        n: usize,
        bad_at: usize,
        mode: u8,
        last: Pose2,
    }

    impl Localizer for Faulty {
        fn name(&self) -> &str {
            "faulty"
        }
        fn initialize(&mut self, _init: &Initialization) -> Result<(), LocalizerError> {
            Ok(())
        }
        fn update(
            &mut self,
            odom: &Pose2,
            _s: &LaserScan,
            _p: bool,
        ) -> Result<Diagnostics, LocalizerError> {
            self.n += 1;
            self.last = *odom;
            if self.n == self.bad_at {
                match self.mode {
                    0 => self.last.x = f64::NAN,
                    1 => return Err(LocalizerError::Diverged("all weights zero".into())),
                    _ => panic!("index out of bounds"),
                }
            }
            Ok(Diagnostics::default())
        }
        fn estimate(&self) -> Option<Estimate> {
            Some(Estimate {
                pose: self.last,
                covariance: [[0.0; 3]; 3],
                mass: 1.0,
            })
        }
    }

    /// A localizer whose footprint grows to 5000 bytes at its third update and shrinks back.
    struct Breathing(usize);

    impl Localizer for Breathing {
        fn name(&self) -> &str {
            "breathing"
        }
        fn initialize(&mut self, _init: &Initialization) -> Result<(), LocalizerError> {
            Ok(())
        }
        fn update(
            &mut self,
            _odom: &Pose2,
            _s: &LaserScan,
            _p: bool,
        ) -> Result<Diagnostics, LocalizerError> {
            self.0 += 1;
            Ok(Diagnostics::default())
        }
        fn estimate(&self) -> Option<Estimate> {
            None
        }
        fn memory_bytes(&self) -> Option<usize> {
            Some(if self.0 == 3 { 5000 } else { 1000 })
        }
    }

    #[test]
    fn memory_is_the_peak_over_the_run() {
        let r = replay_with(&log(6), Box::new(Breathing(0)), &[], None);
        assert_eq!(r.memory_bytes, Some(5000));
    }

    fn log(n: usize) -> SensorLog {
        let map = OccupancyGrid::new(2, 2, 1.0, 0.0, 0.0, vec![CellState::Free; 4]).unwrap();
        let scan = LaserScan {
            angle_min: 0.0,
            angle_increment: 0.1,
            range_min: 0.1,
            range_max: 5.0,
            ranges: vec![1.0],
        };
        SensorLog {
            scenario: "t".into(),
            trial: 0,
            mount: SensorMount::default(),
            map: Arc::new(map),
            start: StartBelief::Init(Initialization::Global),
            kidnap_t: None,
            ticks: (0..n)
                .map(|i| {
                    let p = Pose2::new(i as f64 * 0.01, 0.0, 0.0);
                    Tick {
                        t: i as f64 * 0.1,
                        odom_pose: p,
                        scan: scan.clone(),
                        true_pose: p,
                        events: vec![],
                    }
                })
                .collect(),
            physics_steps: 0,
            scene: Default::default(),
        }
    }

    #[test]
    fn nan_error_and_panic_are_scored_failures_from_that_step_on() {
        let l = log(10);
        for (mode, text) in [
            (0u8, "non-finite estimate at t = 0.30"),
            (1, "diverged at t = 0.30"),
            (2, "panicked at t = 0.30"),
        ] {
            let f = Box::new(Faulty {
                n: 0,
                bad_at: 4,
                mode,
                last: Pose2::default(),
            });
            let r = replay_with(&l, f, &[], None);
            assert_eq!(r.steps.len(), 10, "every tick still has a record");
            let why = r
                .failure
                .as_ref()
                .map(ToString::to_string)
                .unwrap_or_default();
            assert!(why.starts_with(text), "mode {mode}: {why}");
            assert!(r.steps[..3].iter().all(|s| s.estimate.is_some()));
            assert!(
                r.steps[3..].iter().all(|s| s.estimate.is_none()),
                "mode {mode}"
            );
        }
    }
}
