//! A localizer's outputs over a log, as a bag publishes them: per tick the estimate with its
//! covariance and (a thinned) particle cloud. Recorded by replaying the localizer with the
//! seed its scored run used, so the poses are the scored estimates.

use std::panic::{AssertUnwindSafe, catch_unwind};

use localizers::{LocalizerSpec, Pose2};

use crate::log::{SensorLog, StartBelief};

/// At most this many particles are published per tick (evenly strided through the cloud):
/// a 2000-particle cloud at 10 Hz would otherwise be most of the bag.
pub const MAX_PUBLISHED_PARTICLES: usize = 500;

/// An estimate with its covariance over (x, y, yaw), m^2 and rad^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackEstimate {
    /// The estimate, map frame.
    pub pose: Pose2,
    /// Covariance over (x, y, yaw).
    pub covariance: [[f64; 3]; 3],
}

/// One tick of a track.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TrackStep {
    /// The estimate after this tick, if the localizer had one.
    pub estimate: Option<TrackEstimate>,
    /// Particle poses (map frame) after this tick, if the localizer gave any.
    pub particles: Option<Vec<Pose2>>,
}

/// A localizer's outputs, one step per tick of the log.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// The localizer's label (becomes `/locbench/<name>/pose` and `.../particles`).
    pub name: String,
    /// One per tick.
    pub steps: Vec<TrackStep>,
}

/// Every `stride`-th particle so that at most [`MAX_PUBLISHED_PARTICLES`] remain.
fn thin(ps: &[Pose2]) -> Vec<Pose2> {
    let stride = ps.len().div_ceil(MAX_PUBLISHED_PARTICLES).max(1);
    ps.iter().step_by(stride).copied().collect()
}

/// Replays `log` into a localizer built from `spec` with `seed` and records its outputs.
/// A localizer that fails to build, errors, panics or goes non-finite has no estimate from
/// there on (as in its scored replay).
pub fn record_track(name: &str, log: &SensorLog, spec: &LocalizerSpec, seed: u64) -> Track {
    let mut steps = vec![TrackStep::default(); log.ticks.len()];
    let built = catch_unwind(AssertUnwindSafe(|| {
        localizers::build(spec, log.map.clone(), log.mount, seed)
    }));
    let Ok(Ok(mut l)) = built else {
        return Track {
            name: name.to_string(),
            steps,
        };
    };
    let init = catch_unwind(AssertUnwindSafe(|| match &log.start {
        StartBelief::Init(i) => l.initialize(i),
        StartBelief::Particles(p) => l.initialize_particles(p),
    }));
    if matches!(init, Ok(Ok(()))) {
        for (tick, step) in log.ticks.iter().zip(steps.iter_mut()) {
            let r = catch_unwind(AssertUnwindSafe(|| {
                let d = l.update(&tick.odom_pose, &tick.scan, true)?;
                Ok::<_, localizers::LocalizerError>((d, l.estimate()))
            }));
            let Ok(Ok((d, est))) = r else { break };
            if let Some(e) = &est
                && !(e.pose.is_finite() && e.mass.is_finite())
            {
                break;
            }
            step.estimate = est.map(|e| TrackEstimate {
                pose: e.pose,
                covariance: e.covariance,
            });
            step.particles = d.particles.map(|ps| {
                let poses: Vec<Pose2> = ps.iter().map(|p| p.pose).collect();
                thin(&poses)
            });
        }
    }
    Track {
        name: name.to_string(),
        steps,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_at_most_the_cap() {
        let ps: Vec<Pose2> = (0..2000).map(|i| Pose2::new(i as f64, 0.0, 0.0)).collect();
        let t = thin(&ps);
        assert_eq!(t.len(), 500);
        assert_eq!(t[1].x, 4.0);
        let few = thin(&ps[..7]);
        assert_eq!(few.len(), 7);
    }
}
