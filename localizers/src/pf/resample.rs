//! Resampling: the low-variance sampler (Probabilistic Robotics Table 4.4) for a fixed count,
//! and Vose's alias table for the i.i.d. draws KLD-sampling needs (its count is not known in
//! advance, so a comb with spacing 1/N cannot be laid down first).

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::Pose2;

/// Effective sample size 1 / sum(w^2) of normalized weights.
pub fn effective_sample_size(weights: &[f64]) -> f64 {
    let s: f64 = weights.iter().map(|w| w * w).sum();
    if s > 0.0 { 1.0 / s } else { 0.0 }
}

/// Table 4.4: appends `count` poses drawn from `poses` with probabilities `weights`
/// (normalized), using one uniform and a comb of spacing 1/count. O(M + count).
pub fn low_variance_resample(
    poses: &[Pose2],
    weights: &[f64],
    count: usize,
    rng: &mut FilterRng,
    out: &mut Vec<Pose2>,
) {
    if count == 0 || poses.is_empty() {
        return;
    }
    let step = 1.0 / count as f64;
    let r = rng.random::<f64>() * step;
    let last = poses.len() - 1;
    let mut i = 0usize;
    let mut c = weights[0];
    out.reserve(count);
    for m in 0..count {
        let u = r + m as f64 * step;
        // `i < last` guards the rounding of a cumulative sum that ends a hair below 1.
        while u > c && i < last {
            i += 1;
            c += weights[i];
        }
        out.push(poses[i]);
    }
}

/// Vose's alias table over normalized weights: O(M) to build, O(1) per i.i.d. draw.
#[derive(Debug, Clone)]
pub struct AliasTable {
    prob: Vec<f64>,
    alias: Vec<u32>,
}

impl AliasTable {
    /// The table for `weights` (normalized, non-empty).
    pub fn new(weights: &[f64]) -> Self {
        let n = weights.len();
        let mut prob: Vec<f64> = weights.iter().map(|w| w * n as f64).collect();
        let mut alias = vec![0u32; n];
        let mut small: Vec<u32> = Vec::new();
        let mut large: Vec<u32> = Vec::new();
        for (i, &p) in prob.iter().enumerate() {
            if p < 1.0 {
                small.push(i as u32);
            } else {
                large.push(i as u32);
            }
        }
        while let (Some(&s), Some(&l)) = (small.last(), large.last()) {
            small.pop();
            alias[s as usize] = l;
            prob[l as usize] = (prob[l as usize] + prob[s as usize]) - 1.0;
            if prob[l as usize] < 1.0 {
                large.pop();
                small.push(l);
            }
        }
        // Leftovers are 1 up to rounding.
        for i in large.into_iter().chain(small) {
            prob[i as usize] = 1.0;
        }
        Self { prob, alias }
    }

    /// One index drawn with probability proportional to its weight.
    pub fn draw(&self, rng: &mut FilterRng) -> usize {
        let n = self.prob.len();
        let i = rng.random_range(0..n);
        if rng.random::<f64>() < self.prob[i] {
            i
        } else {
            self.alias[i] as usize
        }
    }
}
