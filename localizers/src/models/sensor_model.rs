//! The one trait every range-finder model implements, so the particle filter is generic over
//! "line 4 of Table 8.2" and nothing else.

use crate::core::LaserScan;
use crate::core::Pose2;

use super::prepared_scan::PreparedScan;

/// A measurement model p(z | x, m) for a laser scan, evaluated in log space.
///
/// `log_likelihood` is the sum of the per-beam log terms over the beams the model uses (the
/// log of the product of Table 6.1/6.3). The filter turns it into two different numbers:
/// the importance weight `exp(log q / kappa)` (tempered, normalized in log space) and the
/// surprise detector's level, [`SensorModel::level`], the per-beam geometric mean
/// `exp(log q / K)` by default, which is on a scale of order 0.1-1 whatever the beam count.
pub trait SensorModel: Send + Sync {
    /// Selects the model's `max_beams` evenly spaced beams and precomputes their base-frame
    /// bearings (cos/sin) and end points with the model's sensor mount.
    fn prepare(&self, scan: &LaserScan) -> PreparedScan;

    /// log p(z | pose, m): the sum of the per-beam log terms for a robot base at `pose`.
    fn log_likelihood(&self, scan: &PreparedScan, pose: &Pose2) -> f64;

    /// `out[i] = log_likelihood(scan, &poses[i])` for every pose; models override it with a
    /// faster kernel that must return exactly the same numbers.
    fn log_likelihood_batch(&self, scan: &PreparedScan, poses: &[Pose2], out: &mut [f64]) {
        for (o, p) in out.iter_mut().zip(poses) {
            *o = self.log_likelihood(scan, p);
        }
    }

    /// Number of beams `K` a likelihood of this scan is made of (0 means the scan carries no
    /// evidence for this model and the filter skips the correction).
    fn used_beams(&self, scan: &PreparedScan) -> usize;

    /// Nav2's beam skipping: marks rejected, in `scan`, the beams this model decides to leave
    /// out for every particle of the predicted set `poses` (`converged` is Nav2's convergence
    /// flag of the set); returns how many it added. Models without it skip nothing.
    fn skip_beams(&self, _scan: &mut PreparedScan, _poses: &[Pose2], _converged: bool) -> usize {
        0
    }

    /// Approximate heap bytes of the model's precomputed tables.
    fn memory_bytes(&self) -> usize {
        0
    }

    /// The surprise detector's level statistic for a particle with `log_likelihood`: the
    /// per-beam geometric mean `exp(log q / K)` (the chapter's "raw product is unusable as a
    /// level"). Aggregations that are not products (Nav2's `1 + sum pz^3`) override it.
    fn level(&self, log_likelihood: f64, scan: &PreparedScan) -> f64 {
        let k = self.used_beams(scan);
        if k == 0 {
            1.0
        } else {
            (log_likelihood / k as f64).exp()
        }
    }
}
