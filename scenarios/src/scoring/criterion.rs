//! The one definition of "localized" every task shares.

use serde::{Deserialize, Serialize};

use super::trace::StepRecord;

/// Localized means position error <= `max_position_error_m` and heading error <=
/// `max_heading_error_deg`, in the map frame with no trajectory alignment (the suite's
/// definition; defaults 0.3 m and 10 deg). `hold_s` is how long a condition must last to count
/// as converged or recovered (default 2 s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LocalizedCriterion {
    /// Largest position error still counted as localized, metres.
    pub max_position_error_m: f64,
    /// Largest heading error still counted as localized, degrees.
    pub max_heading_error_deg: f64,
    /// How long a state must hold to count as converged / recovered / wrong-mode, seconds.
    pub hold_s: f64,
    /// Mode mass at or above which an estimate counts as confident (wrong-mode detection).
    pub confident_mass: f64,
    /// Share of the belief mass a region must hold to count as a mode (twin rooms).
    pub mode_mass: f64,
}

impl Default for LocalizedCriterion {
    fn default() -> Self {
        Self {
            max_position_error_m: 0.3,
            max_heading_error_deg: 10.0,
            hold_s: 2.0,
            confident_mass: 0.7,
            mode_mass: 0.2,
        }
    }
}

impl LocalizedCriterion {
    /// True when step `s` is localized under this criterion (false without an estimate).
    pub fn is_localized(&self, s: &StepRecord) -> bool {
        match (s.position_error(), s.heading_error()) {
            (Some(p), Some(h)) => {
                p <= self.max_position_error_m && h.to_degrees() <= self.max_heading_error_deg
            }
            _ => false,
        }
    }

    /// True when step `s` is confident (mass >= `confident_mass`) but not localized.
    pub fn is_wrong_confident(&self, s: &StepRecord) -> bool {
        s.estimate.is_some() && s.mass >= self.confident_mass && !self.is_localized(s)
    }
}

/// The first index `i >= from` at which `pred` starts a run of consecutive true steps that
/// lasts at least `hold_s` seconds (from `steps[i].t` to the last step of the run), if any.
/// A run cut short by the end of the trace does not count: the claim could not be checked.
pub fn first_held(
    steps: &[StepRecord],
    from: usize,
    hold_s: f64,
    pred: impl Fn(&StepRecord) -> bool,
) -> Option<usize> {
    let mut start: Option<usize> = None;
    for (i, s) in steps.iter().enumerate().skip(from) {
        if pred(s) {
            let st = *start.get_or_insert(i);
            // A small epsilon so 2.0 s held over 10 Hz ticks is not lost to float rounding.
            if s.t - steps[st].t >= hold_s - 1e-9 {
                return Some(st);
            }
        } else {
            start = None;
        }
    }
    None
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use localizers::Pose2;

    /// A step at time `t` with the truth at the origin and the estimate offset by `(dx, dth)`.
    pub fn step(t: f64, dx: Option<f64>, dth_deg: f64) -> StepRecord {
        StepRecord {
            t,
            true_pose: Pose2::new(0.0, 2.0, 0.5),
            estimate: dx.map(|d| Pose2::new(d, 2.0, 0.5 + dth_deg.to_radians())),
            mass: 1.0,
            p_inject: None,
            lost_signal: false,
            update_ms: 1.0,
            corrected: true,
            particle_count: 100,
            region_mass: None,
            telemetry: Default::default(),
        }
    }

    #[test]
    fn thresholds_are_inclusive_and_both_must_hold() {
        let c = LocalizedCriterion::default();
        assert!(c.is_localized(&step(0.0, Some(0.3), 0.0)));
        assert!(!c.is_localized(&step(0.0, Some(0.3001), 0.0)));
        assert!(c.is_localized(&step(0.0, Some(0.0), 9.99)));
        assert!(!c.is_localized(&step(0.0, Some(0.0), 10.01)));
        assert!(!c.is_localized(&step(0.0, Some(0.0), -10.01)));
        assert!(!c.is_localized(&step(0.0, None, 0.0)));
    }

    #[test]
    fn first_held_needs_the_full_hold_inside_the_trace() {
        // 10 Hz, localized from t = 0.5 to 2.4 (1.9 s: too short), then again from 3.0 on.
        let steps: Vec<_> = (0..60)
            .map(|i| {
                let t = i as f64 * 0.1;
                let ok = (0.45..2.45).contains(&t) || t >= 2.95;
                step(t, Some(if ok { 0.0 } else { 1.0 }), 0.0)
            })
            .collect();
        let c = LocalizedCriterion::default();
        assert_eq!(first_held(&steps, 0, 2.0, |s| c.is_localized(s)), Some(30));
        // Starting the search at 55 leaves only 0.4 s of trace: censored.
        assert_eq!(first_held(&steps, 55, 2.0, |s| c.is_localized(s)), None);
    }
}
