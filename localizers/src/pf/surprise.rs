//! The surprise detector of Augmented MCL (Table 8.3 lines 9-12): two exponential averages of
//! the evidence estimate `w_avg` at different rates, and the injection probability
//! `p_inject = max(0, 1 - w_fast / w_slow)`.

use crate::core::LocalizerError;

/// w_fast / w_slow with gains `recovery_alpha_fast` and `recovery_alpha_slow` (Nav2 names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurpriseDetector {
    /// Gain of the short-term average, in (0, 1].
    pub alpha_fast: f64,
    /// Gain of the long-term average, in [0, 1].
    pub alpha_slow: f64,
    /// Short-term average of `w_avg`.
    pub w_fast: f64,
    /// Long-term average of `w_avg`.
    pub w_slow: f64,
    seeded: bool,
}

impl SurpriseDetector {
    /// A detector with the given gains, unseeded. The gains are checked by
    /// [`SurpriseDetector::validated`]; this constructor accepts any (the chapter's blind
    /// detector alpha_fast = alpha_slow is a legitimate experiment).
    pub fn new(alpha_fast: f64, alpha_slow: f64) -> Self {
        Self {
            alpha_fast,
            alpha_slow,
            w_fast: 0.0,
            w_slow: 0.0,
            seeded: false,
        }
    }

    /// A detector for use in a filter: refuses gains outside [0, 1] and
    /// `recovery_alpha_slow > recovery_alpha_fast` (an inverted detector). Equal gains are
    /// accepted: the chapter's blind detector (`w_fast == w_slow`, `p_inject` always 0).
    pub fn validated(alpha_fast: f64, alpha_slow: f64) -> Result<Self, LocalizerError> {
        if !(alpha_fast.is_finite() && alpha_fast > 0.0 && alpha_fast <= 1.0) {
            return Err(LocalizerError::invalid(
                "recovery_alpha_fast",
                "a gain in (0, 1]",
                alpha_fast,
            ));
        }
        if !(alpha_slow.is_finite() && (0.0..=1.0).contains(&alpha_slow)) {
            return Err(LocalizerError::invalid(
                "recovery_alpha_slow",
                "a gain in [0, 1]",
                alpha_slow,
            ));
        }
        if alpha_slow > alpha_fast {
            return Err(LocalizerError::invalid(
                "recovery_alpha_slow",
                format!("a gain <= recovery_alpha_fast = {alpha_fast}"),
                alpha_slow,
            ));
        }
        Ok(Self::new(alpha_fast, alpha_slow))
    }

    /// Sets both averages to `w` (the steady state). The filter seeds with the first update's
    /// `w_avg`, so step one reports p_inject = 0 rather than an initialization artefact.
    pub fn seed(&mut self, w: f64) {
        self.w_fast = w;
        self.w_slow = w;
        self.seeded = true;
    }

    /// Whether the detector has been seeded.
    pub fn is_seeded(&self) -> bool {
        self.seeded
    }

    /// Forgets the averages.
    pub fn reset(&mut self) {
        *self = Self::new(self.alpha_fast, self.alpha_slow);
    }

    /// Feeds one `w_avg` (seeding on the first call) and returns the new `p_inject`.
    pub fn update(&mut self, w_avg: f64) -> f64 {
        if !self.seeded {
            self.seed(w_avg);
        } else {
            self.w_slow += self.alpha_slow * (w_avg - self.w_slow);
            self.w_fast += self.alpha_fast * (w_avg - self.w_fast);
        }
        self.p_inject()
    }

    /// `max(0, 1 - w_fast / w_slow)`; 0 while `w_slow` is not positive.
    pub fn p_inject(&self) -> f64 {
        if self.w_slow > 0.0 {
            (1.0 - self.w_fast / self.w_slow).max(0.0)
        } else {
            0.0
        }
    }
}
