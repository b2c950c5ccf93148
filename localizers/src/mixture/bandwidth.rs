//! The kernel bandwidth of the predicted-belief density estimate.
//!
//! Per axis, Silverman's normal-reference rule in d = 3 dimensions,
//! `h = sigma * (4 / ((d + 2) * n_eff))^(1 / (d + 4))`, with `sigma` the weighted standard
//! deviation (for the heading, the circular one `sqrt(-2 ln R)`, `R` the mean resultant length)
//! and `n_eff = (sum w)^2 / sum w^2`. The rule is optimal for a unimodal Gaussian belief; a
//! global-localization belief is many modes and the rule would smear them into one, so the
//! result is clamped into `[floor, ceiling]` per axis (defaults 5 cm to 30 cm, 2 to 10 degrees).
//! The floors stop a converged cloud from giving a kernel narrower than the map cell and the
//! motion noise can resolve; the ceilings keep the kernel "narrow", as the chapter asks, bind
//! for multimodal beliefs (where the global spread says nothing about a mode's width), bound
//! the number of neighbours a query visits, and keep `cutoff * h_theta < pi` so the wrapped
//! heading is handled by one extra query at most.

use serde::{Deserialize, Serialize};

use crate::core::LocalizerError;
use crate::core::Pose2;

/// Floors, ceilings and truncation of the kernel density estimate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KdeConfig {
    /// Smallest position bandwidth, m.
    pub min_bandwidth_xy: f64,
    /// Largest position bandwidth, m.
    pub max_bandwidth_xy: f64,
    /// Smallest heading bandwidth, rad.
    pub min_bandwidth_theta: f64,
    /// Largest heading bandwidth, rad (`cutoff * max_bandwidth_theta` must stay below pi).
    pub max_bandwidth_theta: f64,
    /// The Gaussian kernel is truncated at this many bandwidths (Mahalanobis radius), in
    /// [1, 5]; the k-d tree query radius.
    pub cutoff: f64,
}

impl Default for KdeConfig {
    fn default() -> Self {
        Self {
            min_bandwidth_xy: 0.05,
            max_bandwidth_xy: 0.3,
            min_bandwidth_theta: 2f64.to_radians(),
            max_bandwidth_theta: 10f64.to_radians(),
            cutoff: 3.0,
        }
    }
}

impl KdeConfig {
    /// Refuses bandwidth limits that are not positive and ordered, and a truncation outside
    /// [1, 5] or too wide for the heading wrap.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        for (name, v) in [
            ("min_bandwidth_xy", self.min_bandwidth_xy),
            ("min_bandwidth_theta", self.min_bandwidth_theta),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(LocalizerError::invalid(name, "a finite bandwidth > 0", v));
            }
        }
        if !(self.max_bandwidth_xy.is_finite() && self.max_bandwidth_xy >= self.min_bandwidth_xy) {
            return Err(LocalizerError::invalid(
                "max_bandwidth_xy",
                "a finite bandwidth >= min_bandwidth_xy",
                self.max_bandwidth_xy,
            ));
        }
        if !(self.max_bandwidth_theta.is_finite()
            && self.max_bandwidth_theta >= self.min_bandwidth_theta)
        {
            return Err(LocalizerError::invalid(
                "max_bandwidth_theta",
                "a bandwidth >= min_bandwidth_theta",
                self.max_bandwidth_theta,
            ));
        }
        if !(1.0..=5.0).contains(&self.cutoff) {
            return Err(LocalizerError::invalid(
                "cutoff",
                "a truncation radius in [1, 5]",
                self.cutoff,
            ));
        }
        if self.cutoff * self.max_bandwidth_theta >= std::f64::consts::PI {
            return Err(LocalizerError::invalid(
                "max_bandwidth_theta",
                "cutoff * max_bandwidth_theta < pi",
                self.max_bandwidth_theta,
            ));
        }
        Ok(())
    }
}

/// Per-axis kernel standard deviations: x and y in metres, heading in radians.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bandwidth {
    /// Along x, m.
    pub x: f64,
    /// Along y, m.
    pub y: f64,
    /// Along the heading, rad.
    pub theta: f64,
}

impl Bandwidth {
    /// Silverman's rule per axis over the weighted poses, clamped by `config` (see the module
    /// docs). `weights` need not be normalised; they must be finite, non-negative and not all
    /// zero (checked by the caller, [`PoseKde::new`](super::kde::PoseKde::new)).
    pub fn silverman(poses: &[Pose2], weights: &[f64], config: &KdeConfig) -> Self {
        let total: f64 = weights.iter().sum();
        let sum_sq: f64 = weights.iter().map(|w| w * w).sum();
        let n_eff = if sum_sq > 0.0 {
            total * total / sum_sq
        } else {
            1.0
        };
        let (mut mx, mut my, mut mc, mut ms) = (0.0, 0.0, 0.0, 0.0);
        for (p, w) in poses.iter().zip(weights) {
            mx += w * p.x;
            my += w * p.y;
            mc += w * p.theta.cos();
            ms += w * p.theta.sin();
        }
        let (mx, my) = (mx / total, my / total);
        let (mut vx, mut vy) = (0.0, 0.0);
        for (p, w) in poses.iter().zip(weights) {
            vx += w * (p.x - mx).powi(2);
            vy += w * (p.y - my).powi(2);
        }
        let (sx, sy) = ((vx / total).sqrt(), (vy / total).sqrt());
        let resultant = (mc.hypot(ms) / total).clamp(1e-300, 1.0);
        let st = (-2.0 * resultant.ln()).sqrt();
        let factor = (4.0 / (5.0 * n_eff)).powf(1.0 / 7.0);
        Self {
            x: (sx * factor).clamp(config.min_bandwidth_xy, config.max_bandwidth_xy),
            y: (sy * factor).clamp(config.min_bandwidth_xy, config.max_bandwidth_xy),
            theta: (st * factor).clamp(config.min_bandwidth_theta, config.max_bandwidth_theta),
        }
    }
}
