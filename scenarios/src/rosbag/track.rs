//! A localizer's outputs over a log, as a bag publishes them: per tick the estimate with its
//! covariance and (a thinned) particle cloud. Recorded by replaying the localizer with the
//! seed its scored run used, so the poses are the scored estimates.

use localizers::{LocalizerSpec, Pose2};

use crate::log::SensorLog;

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

/// Every `stride`-th particle so that at most `cap` remain.
pub fn thin(ps: &[Pose2], cap: usize) -> Vec<Pose2> {
    if cap == 0 {
        return Vec::new();
    }
    let stride = ps.len().div_ceil(cap.max(1)).max(1);
    ps.iter().step_by(stride).copied().collect()
}

/// At most `cap` poses drawn from a weighted cloud where its mass is: systematic
/// (low-variance) selection with the fixed offset 1/2, so no random stream is touched and a
/// belief spread over many low-weight cells (the grid's) is shown where it is heavy, not
/// evenly strided. An equally weighted cloud gives every `len/cap`-th particle, as [`thin`].
/// Weights that do not sum to a positive finite total fall back to [`thin`].
pub fn thin_weighted(ps: &[localizers::WeightedPose], cap: usize) -> Vec<Pose2> {
    let poses = || ps.iter().map(|p| p.pose).collect::<Vec<_>>();
    if ps.len() <= cap {
        return poses();
    }
    let total: f64 = ps.iter().map(|p| p.weight.max(0.0)).sum();
    if !(total.is_finite() && total > 0.0) || cap == 0 {
        return thin(&poses(), cap);
    }
    let step = total / cap as f64;
    let mut out = Vec::with_capacity(cap);
    let mut cum = 0.0;
    let mut i = 0;
    for k in 0..cap {
        let target = (k as f64 + 0.5) * step;
        while i + 1 < ps.len() && cum + ps[i].weight.max(0.0) < target {
            cum += ps[i].weight.max(0.0);
            i += 1;
        }
        out.push(ps[i].pose);
    }
    out
}

/// Replays `log` into a localizer built from `spec` with `seed` and records its outputs (at
/// most [`MAX_PUBLISHED_PARTICLES`] particles per tick). It is the scored replay with
/// recording on, so a localizer that fails to build, errors, panics or goes non-finite has
/// no estimate from there on, exactly as scored.
pub fn record_track(name: &str, log: &SensorLog, spec: &LocalizerSpec, seed: u64) -> Track {
    let r = crate::runner::replay(log, spec, seed, &[], Some(MAX_PUBLISHED_PARTICLES));
    Track {
        name: name.to_string(),
        steps: r.track,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weighted_thinning_draws_where_the_mass_is() {
        use localizers::WeightedPose;
        // 1000 cells: the last 10 hold 90% of the mass.
        let ps: Vec<WeightedPose> = (0..1000)
            .map(|i| WeightedPose {
                pose: Pose2::new(i as f64, 0.0, 0.0),
                weight: if i >= 990 { 0.09 } else { 0.1 / 990.0 },
            })
            .collect();
        let t = thin_weighted(&ps, 100);
        assert_eq!(t.len(), 100);
        let heavy = t.iter().filter(|p| p.x >= 990.0).count();
        assert_eq!(heavy, 90, "90% of the draws in 90% of the mass");
        // Equal weights: every 10th, starting at the middle of the first stride.
        let eq: Vec<WeightedPose> = (0..1000)
            .map(|i| WeightedPose {
                pose: Pose2::new(i as f64, 0.0, 0.0),
                weight: 1.0,
            })
            .collect();
        let t = thin_weighted(&eq, 100);
        assert_eq!((t[0].x, t[1].x, t[99].x), (4.0, 14.0, 994.0));
        // Degenerate weights fall back to striding; a small cloud is kept whole.
        let zero: Vec<WeightedPose> = eq
            .iter()
            .map(|p| WeightedPose { weight: 0.0, ..*p })
            .collect();
        assert_eq!(thin_weighted(&zero, 100).len(), 100);
        assert_eq!(thin_weighted(&eq[..7], 100).len(), 7);
    }

    #[test]
    fn thinning_keeps_at_most_the_cap() {
        let ps: Vec<Pose2> = (0..2000).map(|i| Pose2::new(i as f64, 0.0, 0.0)).collect();
        let t = thin(&ps, MAX_PUBLISHED_PARTICLES);
        assert_eq!(t.len(), 500);
        assert_eq!(t[1].x, 4.0);
        let few = thin(&ps[..7], MAX_PUBLISHED_PARTICLES);
        assert_eq!(few.len(), 7);
    }
}
