//! Augmented MCL's recovery part (Table 8.3): a [`SurpriseDetector`] fed with `w_avg` and an
//! [`Injector`] for the slots it frees.

use crate::core::error::LocalizerError;
use crate::core::localizer::Diagnostics;
use crate::core::pose::Pose2;
use crate::core::rng::FilterRng;
use crate::models::prepared_scan::PreparedScan;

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

    fn report(&self, d: &mut Diagnostics) {
        d.w_fast = Some(self.detector.w_fast);
        d.w_slow = Some(self.detector.w_slow);
        d.p_inject = Some(self.last_p);
    }
}
