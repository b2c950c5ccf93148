//! The likelihood-field score the proposal ranks its candidates with, precomputed once per map.
//!
//! Per cell it stores `log(z_hit * N(d; 0, sigma_hit) + z_rand / range_max)` with `d` the exact
//! distance to the nearest obstacle clamped at `laser_likelihood_max_dist` (Probabilistic
//! Robotics, Table 6.3), so scoring a pose is one transform and one lookup per beam. The filter's
//! own sensor model weights the injected particles afterwards; this table only has to rank
//! candidates the same way, cheaply.

use crate::core::DistanceField;
use crate::core::OccupancyGrid;
use crate::core::Pose2;

use super::base_scan::BaseScan;

/// Per-cell log-likelihood of a beam endpoint, and the geometry to look it up.
#[derive(Debug, Clone)]
pub struct LikelihoodScorer {
    width: usize,
    height: usize,
    inv_resolution: f64,
    origin_x: f64,
    origin_y: f64,
    /// Log-likelihood of an endpoint off the map (distance = `laser_likelihood_max_dist`).
    outside: f32,
    log_q: Vec<f32>,
}

impl LikelihoodScorer {
    /// The table for `map`. Parameters are those of Nav2's likelihood field: `z_hit`,
    /// `z_rand` (weights), `sigma_hit` (m), `laser_likelihood_max_dist` (m) and `range_max`
    /// (m, the sensor's, for the uniform `z_rand` density). Validation is the caller's
    /// ([`FromSensorConfig::validate`](super::config::FromSensorConfig::validate)).
    pub fn new(
        map: &OccupancyGrid,
        z_hit: f64,
        z_rand: f64,
        sigma_hit: f64,
        laser_likelihood_max_dist: f64,
        range_max: f64,
    ) -> Self {
        let field = DistanceField::new(map, laser_likelihood_max_dist);
        let norm = 1.0 / ((2.0 * std::f64::consts::PI).sqrt() * sigma_hit);
        let q = |d: f64| {
            (z_hit * norm * (-0.5 * (d / sigma_hit).powi(2)).exp() + z_rand / range_max).ln() as f32
        };
        let log_q = field.distances().iter().map(|&d| q(d as f64)).collect();
        let o = map.origin();
        Self {
            width: map.width(),
            height: map.height(),
            inv_resolution: 1.0 / map.resolution(),
            origin_x: o.x,
            origin_y: o.y,
            outside: q(laser_likelihood_max_dist),
            log_q,
        }
    }

    /// Log-likelihood of an endpoint at world point (x, y).
    #[inline]
    pub fn log_q_at(&self, x: f64, y: f64) -> f32 {
        let gx = (x - self.origin_x) * self.inv_resolution;
        let gy = (y - self.origin_y) * self.inv_resolution;
        // Bounds first, so the casts below truncate non-negative values, which is floor
        // without a libm call (baseline x86-64 has no rounding instruction).
        if !(gx >= 0.0 && gy >= 0.0 && gx < self.width as f64 && gy < self.height as f64) {
            return self.outside;
        }
        self.log_q[gy as usize * self.width + gx as usize]
    }

    /// Sum of the endpoint log-likelihoods of the beams `subset` (indices into `scan.beams`)
    /// with the base at `pose`.
    pub fn score(&self, pose: &Pose2, scan: &BaseScan, subset: &[usize]) -> f64 {
        let (s, c) = pose.theta.sin_cos();
        let mut total = 0.0f64;
        for &i in subset {
            let b = &scan.beams[i];
            let x = pose.x + c * b.x - s * b.y;
            let y = pose.y + s * b.x + c * b.y;
            total += self.log_q_at(x, y) as f64;
        }
        total
    }

    /// Like [`LikelihoodScorer::score`] but without the `drop` worst beams (a least-trimmed
    /// sum): a person or an unmapped object costs the truth the same few beams it costs every
    /// candidate, instead of deciding the ranking. Returns 0 when `drop` covers the subset.
    pub fn score_trimmed(
        &self,
        pose: &Pose2,
        scan: &BaseScan,
        subset: &[usize],
        drop: usize,
    ) -> f64 {
        let (s, c) = pose.theta.sin_cos();
        self.score_trimmed_cs(pose.x, pose.y, c, s, scan, subset, drop)
    }

    /// [`LikelihoodScorer::score_trimmed`] for a base at (x, y) whose heading has cosine `c`
    /// and sine `s` (so a caller holding them skips the trigonometry).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn score_trimmed_cs(
        &self,
        x: f64,
        y: f64,
        c: f64,
        s: f64,
        scan: &BaseScan,
        subset: &[usize],
        drop: usize,
    ) -> f64 {
        if drop >= subset.len() {
            return 0.0;
        }
        // The `drop` smallest terms so far (unordered) and the largest of them.
        const MAX_DROP: usize = 32;
        let k = drop.min(MAX_DROP);
        let mut worst = [0.0f32; MAX_DROP];
        let (mut filled, mut top, mut top_at) = (0usize, f32::NEG_INFINITY, 0usize);
        let mut total = 0.0f64;
        for &i in subset {
            let b = &scan.beams[i];
            let v = self.log_q_at(x + c * b.x - s * b.y, y + s * b.x + c * b.y);
            total += v as f64;
            if k == 0 {
                continue;
            }
            if filled < k {
                worst[filled] = v;
                filled += 1;
            } else if v < top {
                worst[top_at] = v;
            } else {
                continue;
            }
            // Recompute the largest of the kept worst terms (k is small).
            top = f32::NEG_INFINITY;
            for (j, &w) in worst[..filled].iter().enumerate() {
                if w > top {
                    top = w;
                    top_at = j;
                }
            }
        }
        total - worst[..filled].iter().map(|&w| w as f64).sum::<f64>()
    }

    /// Approximate heap size in bytes.
    pub fn memory_bytes(&self) -> usize {
        self.log_q.len() * std::mem::size_of::<f32>()
    }
}
