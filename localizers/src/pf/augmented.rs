//! Augmented MCL's recovery part (Table 8.3): a [`SurpriseDetector`] fed with `w_avg` and an
//! [`Injector`] for the slots it frees.
//!
//! Two behaviours of Table 8.3 worth knowing when choosing the gains (both measured on the
//! synthetic map in `tests/pf_filter.rs`, neither a bug of this port):
//! - `w_avg` averages over *all* particles, including those injected last update, which
//!   mostly score badly. Injecting a share p lowers `w_avg` to about
//!   `(1 - p) w_good + p w_random`, which keeps `p_inject` near p until `w_slow` has adapted,
//!   i.e. for about `1 / recovery_alpha_slow` updates. With 0.1 / 0.001 a filter that has
//!   re-localized can keep injecting a large share for hundreds of updates; the chapter's
//!   0.5 / 0.05 extinguishes in tens.
//! - The detector is seeded with the first update's `w_avg`. If that value is unrepresentative
//!   (e.g. a tight tracking start before any motion noise), `w_slow` remembers it for
//!   `1 / recovery_alpha_slow` updates and `p_inject` stays a few percent above zero.

use crate::core::Diagnostics;
use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::Pose2;
use crate::models::PreparedScan;

use super::injector::Injector;
use super::recovery::{Recovery, RecoveryPlan, WeightingContext};
use super::surprise::SurpriseDetector;

/// Surprise detection plus injection.
pub struct AugmentedRecovery<I: Injector> {
    /// The detector (its averages are public for plots).
    pub detector: SurpriseDetector,
    /// Where injected poses come from.
    pub injector: I,
    last_p: f64,
}

impl<I: Injector> AugmentedRecovery<I> {
    /// Recovery with `detector` (use [`SurpriseDetector::validated`]) and `injector`.
    pub fn new(detector: SurpriseDetector, injector: I) -> Self {
        Self {
            detector,
            injector,
            last_p: 0.0,
        }
    }
}

impl<I: Injector> Recovery for AugmentedRecovery<I> {
    fn reset(&mut self) {
        self.detector.reset();
        self.last_p = 0.0;
    }

    fn after_weighting(
        &mut self,
        ctx: WeightingContext<'_>,
    ) -> Result<RecoveryPlan, LocalizerError> {
        self.last_p = self.detector.update(ctx.w_avg);
        Ok(RecoveryPlan {
            p_inject: self.last_p,
            force_resample: false,
        })
    }

    fn inject(
        &mut self,
        count: usize,
        scan: &PreparedScan,
        rng: &mut FilterRng,
        out: &mut Vec<Pose2>,
    ) {
        self.injector.inject(count, scan, rng, out);
    }

    fn memory_bytes(&self) -> usize {
        self.injector.memory_bytes()
    }

    fn report(&self, d: &mut Diagnostics) {
        d.w_fast = Some(self.detector.w_fast);
        d.w_slow = Some(self.detector.w_slow);
        d.p_inject = Some(self.last_p);
    }
}
