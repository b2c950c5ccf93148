//! A kernel density estimate of the predicted belief over (x, y, heading), evaluated with a k-d
//! tree: Mixture-MCL's weight for a sensor-proposed particle (the chapter's derivation, step 2:
//! "convolving the previous particle set with a narrow Gaussian kernel ... at O(M log M) with a
//! k-d tree").
//!
//! # Estimator
//! `bel(x) ~= sum_i w_i K_h(x - x_i) / sum_i w_i`, with `x_i` the propagated particles and
//! `K_h` a product Gaussian with per-axis standard deviations `h` ([`Bandwidth`]), truncated at
//! Mahalanobis radius `c` (`cutoff`) and renormalised so that it still integrates to one:
//! `K_h(u) = exp(-|u / h|^2 / 2) / ((2 pi)^(3/2) h_x h_y h_theta P(chi^2_3 <= c^2))` for
//! `|u / h| <= c`, else 0. The unit is 1 / (m^2 rad).
//!
//! # Heading wrap
//! Points are stored in scaled coordinates `(x / h_x, y / h_y, theta / h_theta)` with theta in
//! (-pi, pi]. A query within `c h_theta` of the seam is also run shifted by 2 pi; since
//! `c h_theta < pi` the two result sets are disjoint, so every neighbour is counted once with
//! its wrapped heading difference.
//!
//! # Cost
//! Building the tree is O(M log M); each query is O(log M + k) for k neighbours inside the
//! cutoff, so weighting `phi M` sensor particles is O(M log M) overall.

use kiddo::{ImmutableKdTree, SquaredEuclidean};

use crate::core::LocalizerError;
use crate::core::{Pose2, normalize_angle};

use super::bandwidth::{Bandwidth, KdeConfig};

/// The density estimate of a weighted pose set.
#[derive(Debug, Clone)]
pub struct PoseKde {
    tree: ImmutableKdTree<f64, 3>,
    weights: Vec<f64>,
    bandwidth: Bandwidth,
    cutoff: f64,
    norm: f64,
}

/// erf(x) by its Maclaurin series; accurate to about 1e-11 for |x| <= 3.6, the range a
/// cutoff in [1, 5] needs.
fn erf(x: f64) -> f64 {
    let x2 = x * x;
    let (mut term, mut sum) = (x, x);
    for n in 1..200 {
        term *= -x2 / n as f64;
        let add = term / (2 * n + 1) as f64;
        sum += add;
        if add.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    sum * 2.0 / std::f64::consts::PI.sqrt()
}

/// Probability mass of a standard trivariate normal inside radius `c`:
/// `P(chi^2_3 <= c^2) = erf(c / sqrt 2) - sqrt(2 / pi) c exp(-c^2 / 2)`.
pub fn truncated_mass_3d(c: f64) -> f64 {
    erf(c / std::f64::consts::SQRT_2)
        - (2.0 / std::f64::consts::PI).sqrt() * c * (-0.5 * c * c).exp()
}

impl PoseKde {
    /// The estimate of `poses` with `weights` (not necessarily normalised) and an explicit
    /// bandwidth and truncation. Refuses empty or mismatched inputs, non-finite poses, negative
    /// or all-zero weights, non-positive bandwidths, a cutoff outside [1, 5] and
    /// `cutoff * bandwidth.theta >= pi`.
    pub fn new(
        poses: &[Pose2],
        weights: &[f64],
        bandwidth: Bandwidth,
        cutoff: f64,
    ) -> Result<Self, LocalizerError> {
        if poses.is_empty() || poses.len() != weights.len() {
            return Err(LocalizerError::invalid(
                "poses/weights",
                "a non-empty pose set with one weight per pose",
                format!("{} poses, {} weights", poses.len(), weights.len()),
            ));
        }
        if let Some(p) = poses.iter().find(|p| !p.is_finite()) {
            return Err(LocalizerError::invalid(
                "poses",
                "finite poses",
                format!("{p:?}"),
            ));
        }
        if let Some(w) = weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
            return Err(LocalizerError::invalid("weights", "finite weights >= 0", w));
        }
        let total: f64 = weights.iter().sum();
        if !(total > 0.0 && total.is_finite()) {
            return Err(LocalizerError::invalid(
                "weights",
                "a positive finite sum",
                total,
            ));
        }
        for (name, h) in [
            ("bandwidth.x", bandwidth.x),
            ("bandwidth.y", bandwidth.y),
            ("bandwidth.theta", bandwidth.theta),
        ] {
            if !(h.is_finite() && h > 0.0) {
                return Err(LocalizerError::invalid(name, "a finite bandwidth > 0", h));
            }
        }
        if !(1.0..=5.0).contains(&cutoff) {
            return Err(LocalizerError::invalid(
                "cutoff",
                "a truncation radius in [1, 5]",
                cutoff,
            ));
        }
        if cutoff * bandwidth.theta >= std::f64::consts::PI {
            return Err(LocalizerError::invalid(
                "bandwidth.theta",
                "cutoff * bandwidth.theta < pi",
                bandwidth.theta,
            ));
        }
        let points: Vec<[f64; 3]> = poses
            .iter()
            .map(|p| {
                [
                    p.x / bandwidth.x,
                    p.y / bandwidth.y,
                    normalize_angle(p.theta) / bandwidth.theta,
                ]
            })
            .collect();
        let tree = ImmutableKdTree::new_from_slice(&points);
        let norm = 1.0
            / ((2.0 * std::f64::consts::PI).powf(1.5)
                * bandwidth.x
                * bandwidth.y
                * bandwidth.theta
                * truncated_mass_3d(cutoff));
        Ok(Self {
            tree,
            weights: weights.iter().map(|w| w / total).collect(),
            bandwidth,
            cutoff,
            norm,
        })
    }

    /// The estimate with Silverman's per-axis bandwidth clamped by `config`
    /// ([`Bandwidth::silverman`]).
    pub fn from_particles(
        poses: &[Pose2],
        weights: &[f64],
        config: &KdeConfig,
    ) -> Result<Self, LocalizerError> {
        config.validate()?;
        if poses.len() != weights.len() {
            return Err(LocalizerError::invalid(
                "poses/weights",
                "one weight per pose",
                format!("{} poses, {} weights", poses.len(), weights.len()),
            ));
        }
        if weights.iter().any(|w| !(w.is_finite() && *w >= 0.0))
            || weights.iter().sum::<f64>() <= 0.0
        {
            return Err(LocalizerError::invalid(
                "weights",
                "finite weights >= 0 with a positive sum",
                "bad weights",
            ));
        }
        let bandwidth = Bandwidth::silverman(poses, weights, config);
        Self::new(poses, weights, bandwidth, config.cutoff)
    }

    /// The kernel bandwidth in use.
    pub fn bandwidth(&self) -> Bandwidth {
        self.bandwidth
    }

    /// The truncation radius in bandwidths.
    pub fn cutoff(&self) -> f64 {
        self.cutoff
    }

    /// The density at `pose`, in 1 / (m^2 rad); exactly 0 farther than the cutoff from every
    /// particle.
    pub fn density(&self, pose: &Pose2) -> f64 {
        let h = &self.bandwidth;
        let theta = normalize_angle(pose.theta);
        let reach = self.cutoff * h.theta;
        let r2 = self.cutoff * self.cutoff;
        let mut sum = self.kernel_sum([pose.x / h.x, pose.y / h.y, theta / h.theta], r2);
        if theta + reach > std::f64::consts::PI {
            let shifted = theta - 2.0 * std::f64::consts::PI;
            sum += self.kernel_sum([pose.x / h.x, pose.y / h.y, shifted / h.theta], r2);
        } else if theta - reach < -std::f64::consts::PI {
            let shifted = theta + 2.0 * std::f64::consts::PI;
            sum += self.kernel_sum([pose.x / h.x, pose.y / h.y, shifted / h.theta], r2);
        }
        sum * self.norm
    }

    /// The densities at many poses.
    pub fn densities(&self, poses: &[Pose2]) -> Vec<f64> {
        poses.iter().map(|p| self.density(p)).collect()
    }

    /// `sum_i w_i exp(-d_i^2 / 2)` over the stored points within scaled radius sqrt(r2) of `q`.
    /// The summation order is the tree's traversal order, a pure function of the tree and
    /// the query, so the result is reproducible (no threads are involved).
    fn kernel_sum(&self, q: [f64; 3], r2: f64) -> f64 {
        self.tree
            .within_unsorted::<SquaredEuclidean>(&q, r2)
            .iter()
            .map(|n| self.weights[n.item as usize] * (-0.5 * n.distance).exp())
            .sum()
    }

    /// Approximate heap size in bytes.
    pub fn memory_bytes(&self) -> usize {
        self.weights.len() * (std::mem::size_of::<f64>() * 4 + std::mem::size_of::<u64>())
    }
}
