//! The extension point of the particle filter: a recovery/proposal part that runs after the
//! predicted particles are weighted and before they are resampled.
//!
//! - Plain MCL: [`NoRecovery`].
//! - Augmented MCL (Table 8.3): `AugmentedRecovery` feeds `w_avg` to a `SurpriseDetector`
//!   and asks for `p_inject`; the filter then draws the injected count, resamples the rest
//!   with the low-variance sampler and calls [`Recovery::inject`] for the injected poses.
//! - Mixture-MCL (Thrun et al. 2001): appends phi*M sensor-proposed poses to `poses` with log
//!   weights in `log_weights` (e.g. stream-normalized: shift each stream by its own
//!   log-sum-exp, plus ln(1 - phi) / ln(phi)), and sets `force_resample`.

use crate::core::Diagnostics;
use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::{OdometryControl, Pose2};
use crate::models::OdometryMotionParams;
use crate::models::PreparedScan;
use crate::models::SensorModel;

/// What the filter hands its recovery part after weighting. Lengths: `poses.len() ==
/// log_weights.len()`; the first `prior_poses.len()` entries are the propagated particles,
/// `poses[i]` propagated from `prior_poses[i]`.
pub struct WeightingContext<'a> {
    /// The propagated (predicted) poses `x_t^[i]`; a part may append poses.
    pub poses: &'a mut Vec<Pose2>,
    /// Unnormalized log importance weights: `ln w_{t-1}^[i] + log q_i / kappa`, where
    /// `w_{t-1}` is the normalized previous weight (uniform after a resampling). A part that
    /// appends a pose must append its log weight; the filter normalizes afterwards.
    pub log_weights: &'a mut Vec<f64>,
    /// Untempered log-likelihoods log q_i of the propagated particles.
    pub log_likelihoods: &'a [f64],
    /// The previous particle set x_{t-1}, before propagation.
    pub prior_poses: &'a [Pose2],
    /// Normalized weights of `prior_poses`.
    pub prior_weights: &'a [f64],
    /// The odometry control of this update.
    pub control: &'a OdometryControl,
    /// The motion model's noise parameters.
    pub motion: &'a OdometryMotionParams,
    /// The prepared scan (with range-test rejections applied).
    pub scan: &'a PreparedScan,
    /// The sensor model the filter weights with.
    pub sensor: &'a dyn SensorModel,
    /// The tempering exponent kappa >= 1 (weights are q^(1/kappa)).
    pub kappa: f64,
    /// The filter's generator (sequential, so results do not depend on thread count).
    pub rng: &'a mut FilterRng,
    /// Weighted mean of the per-particle level statistic (per-beam geometric mean of q, see
    /// `SensorModel::level`) over the propagated set, with the previous normalized weights:
    /// the evidence estimate, independent of the particle count.
    pub w_avg: f64,
    /// The number of particles the resampler aims for (M, or KLD's `max_particles`).
    pub target_count: usize,
}

/// What a recovery part asks of the resampling step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RecoveryPlan {
    /// Probability with which each of the N post-resampling slots is filled by
    /// [`Recovery::inject`] instead of by resampling (Table 8.3 line 12).
    pub p_inject: f64,
    /// Resample this update even if selective resampling would skip it.
    pub force_resample: bool,
}

/// A recovery or proposal part of the particle filter.
pub trait Recovery: Send {
    /// Forgets all state (called by `initialize`).
    fn reset(&mut self);

    /// Runs after weighting, before normalization and resampling.
    fn after_weighting(
        &mut self,
        ctx: WeightingContext<'_>,
    ) -> Result<RecoveryPlan, LocalizerError>;

    /// Appends `count` injected poses to `out` (called after resampling when the plan's
    /// coin flips chose `count > 0` slots).
    fn inject(
        &mut self,
        count: usize,
        scan: &PreparedScan,
        rng: &mut FilterRng,
        out: &mut Vec<Pose2>,
    );

    /// Fills the fields it knows (`w_fast`, `w_slow`, `p_inject`) of this update's report.
    fn report(&self, diagnostics: &mut Diagnostics);

    /// Approximate heap bytes of the part's precomputed tables (for cost scoring).
    fn memory_bytes(&self) -> usize {
        0
    }
}

/// Plain MCL: no recovery at all.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoRecovery;

impl Recovery for NoRecovery {
    fn reset(&mut self) {}

    fn after_weighting(
        &mut self,
        _ctx: WeightingContext<'_>,
    ) -> Result<RecoveryPlan, LocalizerError> {
        Ok(RecoveryPlan::default())
    }

    fn inject(&mut self, _: usize, _: &PreparedScan, _: &mut FilterRng, _: &mut Vec<Pose2>) {}

    fn report(&self, _diagnostics: &mut Diagnostics) {}
}
