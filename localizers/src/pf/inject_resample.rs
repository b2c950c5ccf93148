//! The resampling step of Table 8.3 lines 11-17: every new sample is, with probability
//! `p_inject`, a pose from the recovery part's injector, and otherwise a draw from the weighted
//! predicted set.
//!
//! With KLD-sampling (Fox 2003) the two are interleaved exactly as in Nav2/ROS AMCL
//! (`pf_update_resample`): each new sample, injected or resampled, goes into the KLD
//! histogram, and drawing stops once the count reaches the bound for the bins occupied so far.
//! Injected poses spread over many bins, so a surprised filter grows its set towards
//! `max_particles` by itself. The earlier design ran KLD on the resampled set first and then
//! replaced `p_inject` of those slots: after convergence that fixed M near `min_particles`, so
//! a kidnapped filter injected a share of 300 particles instead of up to 2000, and uniform
//! recovery was a lottery with a fraction of the tickets.
//!
//! Without KLD the count is fixed: `count` coin flips decide how many slots are injected and
//! the rest are laid down by the low-variance comb (Table 4.4), which targets the same
//! distribution as Table 8.3's independent draws with lower variance.

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::Pose2;
use crate::models::PreparedScan;

use super::kld::{KldParams, kld_resample_with};
use super::recovery::Recovery;
use super::resample::low_variance_resample;

/// How many particles to draw and where from.
pub struct ResampleTargets<'a> {
    /// KLD parameters, or `None` for a fixed count of `max_particles`.
    pub kld: Option<&'a KldParams>,
    /// KLD's lower bound on the count.
    pub min_particles: usize,
    /// The fixed count, or KLD's upper bound.
    pub max_particles: usize,
    /// Probability that a new sample is injected (Table 8.3 line 12).
    pub p_inject: f64,
}

/// Appends the new particle set to `out` (cleared first) and returns how many were injected.
/// `poses`/`weights` are the predicted set with normalized weights.
pub fn resample_with_injection<R: Recovery + ?Sized>(
    poses: &[Pose2],
    weights: &[f64],
    targets: &ResampleTargets<'_>,
    recovery: &mut R,
    scan: &PreparedScan,
    rng: &mut FilterRng,
    out: &mut Vec<Pose2>,
) -> usize {
    out.clear();
    let p = targets.p_inject;
    match targets.kld {
        Some(k) => {
            let mut buffer = InjectionBuffer::default();
            let max = targets.max_particles;
            let draw = kld_resample_with(
                poses,
                weights,
                k,
                targets.min_particles,
                max,
                p,
                rng,
                out,
                |drawn, rng| buffer.next(recovery, scan, rng, chunk_size(p, max - drawn)),
            );
            draw.injected
        }
        None => {
            let count = targets.max_particles;
            // Table 8.3 line 12: one coin per slot.
            let injected = if p > 0.0 {
                (0..count).filter(|_| rng.random::<f64>() < p).count()
            } else {
                0
            };
            low_variance_resample(poses, weights, count - injected, rng, out);
            if injected > 0 {
                let before = out.len();
                recovery.inject(injected, scan, rng, out);
                // A part that delivers fewer poses than asked leaves those slots empty;
                // report what was actually injected.
                return out.len() - before;
            }
            0
        }
    }
}

/// Injected poses requested per refill: the expected number still to come if KLD runs to its
/// upper bound (at least one), so one injector call per update usually suffices.
fn chunk_size(p_inject: f64, remaining: usize) -> usize {
    ((p_inject * remaining as f64).ceil() as usize).clamp(1, remaining.max(1))
}

/// Injected poses fetched from the recovery part in chunks (a sensor-driven injector costs
/// mostly per call, not per pose) and handed out one at a time in a random order. The order is
/// shuffled because an injector may lay its poses down systematically (a low-variance comb
/// over sorted candidates): taking a prefix of an unshuffled chunk would be biased.
#[derive(Default)]
struct InjectionBuffer {
    poses: Vec<Pose2>,
    exhausted: bool,
}

impl InjectionBuffer {
    fn next<R: Recovery + ?Sized>(
        &mut self,
        recovery: &mut R,
        scan: &PreparedScan,
        rng: &mut FilterRng,
        chunk: usize,
    ) -> Option<Pose2> {
        if self.poses.is_empty() && !self.exhausted {
            recovery.inject(chunk, scan, rng, &mut self.poses);
            // A part that injects nothing (e.g. Mixture-MCL's) turns injection off for the
            // rest of this resampling instead of being asked again for every sample.
            self.exhausted = self.poses.is_empty();
            shuffle(&mut self.poses, rng);
        }
        self.poses.pop()
    }
}

/// Fisher-Yates shuffle with the filter's generator (deterministic for a given seed).
fn shuffle(v: &mut [Pose2], rng: &mut FilterRng) {
    for i in (1..v.len()).rev() {
        let j = rng.random_range(0..=i);
        v.swap(i, j);
    }
}
