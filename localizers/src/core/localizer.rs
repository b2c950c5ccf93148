//! The trait every localizer implements, and what an update reports.

use serde::{Deserialize, Serialize};

use super::error::LocalizerError;
use super::pose::Pose2;
use super::scan::LaserScan;

/// How a localizer starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Initialization {
    /// Global localization: the pose is unknown; start uniform over free space.
    Global,
    /// Position tracking: start at `mean` with covariance `covariance` over (x, y, theta),
    /// in m^2 and rad^2.
    Tracking {
        /// Initial estimate in the map frame.
        mean: Pose2,
        /// 3x3 covariance over (x, y, theta).
        covariance: [[f64; 3]; 3],
    },
}

/// A localizer's published pose: the dominant mode's mean and covariance together with the
/// share of the belief behind it, never the mean of a multimodal set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The estimate in the map frame.
    pub pose: Pose2,
    /// Covariance over (x, y, theta) of the dominant mode, m^2 and rad^2.
    pub covariance: [[f64; 3]; 3],
    /// Probability mass of the dominant mode, in [0, 1].
    pub mass: f64,
}

/// A pose hypothesis with its normalized weight, for plots.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WeightedPose {
    /// The hypothesis.
    pub pose: Pose2,
    /// Its normalized weight.
    pub weight: f64,
}

/// What one update did, for scoring and plotting. Fields a localizer has no notion of stay
/// `None` (a grid has no effective sample size).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Diagnostics {
    /// Number of hypotheses after the update (particles, or cells with mass).
    pub particle_count: usize,
    /// Effective sample size 1 / sum(w^2) of the normalized weights before resampling.
    pub ess: Option<f64>,
    /// Mean unnormalized (per-beam geometric-mean) weight: the evidence estimate.
    pub w_avg: Option<f64>,
    /// Short-term smoothed `w_avg` of the surprise detector.
    pub w_fast: Option<f64>,
    /// Long-term smoothed `w_avg` of the surprise detector.
    pub w_slow: Option<f64>,
    /// Injection probability max(0, 1 - w_fast / w_slow) this update.
    pub p_inject: Option<f64>,
    /// Number of particles injected this update.
    pub injected: usize,
    /// Number of beams rejected by `test_range_measurement` this update.
    pub rejected_beams: usize,
    /// Whether the localizer itself flags that it is lost (its own signal, if any).
    pub lost_signal: bool,
    /// Whether a measurement update ran (a delayed-update filter may skip some ticks).
    pub corrected: bool,
    /// The weighted hypotheses, filled only when requested (for plots).
    pub particles: Option<Vec<WeightedPose>>,
}

/// A localizer: it sees odometry poses, scans and the map it was built with, nothing else.
///
/// The harness calls [`Localizer::initialize`] once, then [`Localizer::update`] at the scan
/// rate with the latest odometry pose (odom frame) and the scan taken at that instant.
///
/// **The estimate contract.** After `update`, [`Localizer::estimate`] is the robot's pose in
/// the map frame *at that update's odometry pose*. A localizer that corrects only now and then
/// (Nav2's `update_min_d` / `update_min_a`) reports its last correction composed with the
/// odometry since, `estimate_at_correction ⊕ (odom_at_correction⁻¹ ⊕ odom_now)` (see
/// [`Pose2::carried_by_odometry`]): what a ROS user gets from map->odom and odom->base_link.
/// It is scored at every scan, so a localizer that returned the stale correction would be
/// scored on its lag, not on its filter.
pub trait Localizer: Send {
    /// A short name for reports, e.g. `amcl`.
    fn name(&self) -> &str;

    /// Resets the belief.
    fn initialize(&mut self, init: &Initialization) -> Result<(), LocalizerError>;

    /// One filter step. `odom_pose` is the robot's odometry pose in the odom frame at the
    /// time of `scan`; the localizer forms its own control from the previous one. When
    /// `want_particles` is true the diagnostics carry the hypotheses.
    fn update(
        &mut self,
        odom_pose: &Pose2,
        scan: &LaserScan,
        want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError>;

    /// The current estimate, if the localizer has one.
    fn estimate(&self) -> Option<Estimate>;

    /// Resets the belief to exactly these hypotheses with equal weights (e.g. the twin rooms'
    /// mirrored pairs). Localizers that cannot represent it refuse by default.
    fn initialize_particles(&mut self, poses: &[Pose2]) -> Result<(), LocalizerError> {
        Err(LocalizerError::invalid(
            "initialization",
            format!(
                "Global or Tracking ({} has no particle initialization)",
                self.name()
            ),
            format!("{} particles", poses.len()),
        ))
    }

    /// Approximate heap bytes of the belief and precomputed tables (for cost scoring), if known.
    fn memory_bytes(&self) -> Option<usize> {
        None
    }

    /// The belief's hypotheses after the latest update (particles, or cells with mass), for
    /// pictures and bags. Asked outside the timed update, so recording them costs the
    /// localizer nothing in its scores. `None` (the default) when it has none to show.
    fn particles(&self) -> Option<Vec<WeightedPose>> {
        None
    }
}
