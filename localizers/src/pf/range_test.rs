//! `test_range_measurement`, Probabilistic Robotics Table 8.4, in the direction the chapter's
//! prose gives: reject a beam when the posterior probability that an unmodelled object caused
//! it, `sum_i z_short p_short / sum_i p(z | x_i)` over a representative sample of the
//! predicted particles, exceeds `chi_rej`. (The printed pseudocode accumulates the hit mass
//! and accepts when the ratio is at most chi, which rejects the best-explained beams; we
//! follow the text and the figures.)
//!
//! Long readings are never rejected: a max-range reading is accepted without a test, and a
//! reading beyond the expected range has no short mass. Those are how a lost filter learns
//! it is lost.

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::Pose2;
use crate::models::BeamModel;
use crate::models::{BeamKind, PreparedScan};

/// The verdict on one beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RangeVerdict {
    /// Keep the beam.
    Accept,
    /// Drop the beam; `p_short` is the posterior probability it was caused by an unmodelled object.
    Reject {
        /// p(short | z) estimated over the sample.
        p_short: f64,
    },
}

/// Table 8.4 for one beam (`beam` indexes `scan.beams`) over `sample`.
pub fn test_range_measurement(
    scan: &PreparedScan,
    beam: usize,
    sample: &[Pose2],
    model: &BeamModel,
    chi_rej: f64,
) -> RangeVerdict {
    let b = &scan.beams[beam];
    if b.kind != BeamKind::Return {
        return RangeVerdict::Accept;
    }
    let (mut p, mut q) = (0.0, 0.0);
    for x in sample {
        let z_star = model.expected_range(scan, x, b.cos, b.sin);
        let t = model.terms(b.range, z_star, scan.range_max);
        p += t.short;
        q += t.total();
    }
    if q > 0.0 && p / q > chi_rej {
        RangeVerdict::Reject { p_short: p / q }
    } else {
        RangeVerdict::Accept
    }
}

/// The range test as the filter runs it: a beam model for the mixture, `chi_rej`, and the
/// size of the representative sample.
#[derive(Debug, Clone)]
pub struct RangeTest {
    /// The beam model whose components define p(short | z).
    pub model: BeamModel,
    /// Rejection threshold on p(short | z), in (0, 1].
    pub chi_rej: f64,
    /// Number of predicted particles in the representative sample (the chapter uses 48).
    pub sample_size: usize,
}

impl RangeTest {
    /// Draws the representative sample from the weighted predicted set with the low-variance
    /// comb (so it follows the weights), tests every selected beam and marks the rejected ones
    /// in `scan`. Returns the number rejected.
    pub fn apply(
        &self,
        scan: &mut PreparedScan,
        poses: &[Pose2],
        weights: &[f64],
        rng: &mut FilterRng,
    ) -> usize {
        if poses.is_empty() || self.sample_size == 0 {
            return 0;
        }
        let n = self.sample_size.min(poses.len());
        let step = 1.0 / n as f64;
        let r = rng.random::<f64>() * step;
        let (mut i, mut c) = (0usize, weights[0]);
        let mut sample = Vec::with_capacity(n);
        for m in 0..n {
            let u = r + m as f64 * step;
            while u > c && i + 1 < poses.len() {
                i += 1;
                c += weights[i];
            }
            sample.push(poses[i]);
        }
        let mask: Vec<bool> = (0..scan.beams.len())
            .map(|k| {
                matches!(
                    test_range_measurement(scan, k, &sample, &self.model, self.chi_rej),
                    RangeVerdict::Reject { .. }
                )
            })
            .collect();
        scan.set_rejected(&mask);
        scan.rejected_count()
    }
}
