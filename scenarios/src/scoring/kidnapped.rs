//! The kidnapped robot: does the localizer notice, and how long until it is right again?

use serde::{Deserialize, Serialize};

use super::criterion::{LocalizedCriterion, first_held};
use super::trace::StepRecord;

/// Kidnapped-robot scores of one run. A run that never recovered within the horizon is
/// censored (`recovered == false`, times `None`), never dropped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KidnapScore {
    /// Time of the kidnap (teleport), seconds.
    pub kidnap_t: f64,
    /// Whether the step just before the kidnap was localized (the precondition the task
    /// means to set up; runs where it fails are still scored).
    pub localized_before: bool,
    /// Whether the localizer signalled (p_inject > 0 or its own lost flag) after the kidnap.
    pub detected: bool,
    /// Time from the kidnap to the first signalling step, seconds.
    pub detection_latency_s: Option<f64>,
    /// Filter steps from the kidnap to the first signalling step (1 = the first scan after).
    pub detection_steps: Option<u32>,
    /// Localized again and staying so for `hold_s` within the horizon.
    pub recovered: bool,
    /// Time from the kidnap to the start of the held localized run, seconds.
    pub recovery_time_s: Option<f64>,
    /// Filter steps from the kidnap to the start of the held run (1 = the first scan after).
    pub recovery_steps: Option<u32>,
    /// The latest recovery time this run could have shown, seconds: from the kidnap to the
    /// last scan, less the hold. A censored run says "recovery > horizon", no more; runs
    /// with different kidnap times are censored at different horizons.
    #[serde(default)]
    pub recovery_horizon_s: f64,
}

/// Scores a kidnapped-robot trace, with the kidnap at `kidnap_t` seconds. The first step at
/// or after `kidnap_t` is the first one whose scan was taken at the new place.
pub fn score_kidnap(steps: &[StepRecord], kidnap_t: f64, c: &LocalizedCriterion) -> KidnapScore {
    let k = steps.partition_point(|s| s.t < kidnap_t);
    let localized_before = k > 0 && c.is_localized(&steps[k - 1]);
    let detect = steps
        .iter()
        .enumerate()
        .skip(k)
        .find(|(_, s)| s.lost_signal || s.p_inject.is_some_and(|p| p > 0.0))
        .map(|(i, _)| i);
    let rec = first_held(steps, k, c.hold_s, |s| c.is_localized(s));
    KidnapScore {
        kidnap_t,
        localized_before,
        detected: detect.is_some(),
        detection_latency_s: detect.map(|i| steps[i].t - kidnap_t),
        detection_steps: detect.map(|i| (i - k + 1) as u32),
        recovered: rec.is_some(),
        recovery_time_s: rec.map(|i| steps[i].t - kidnap_t),
        recovery_steps: rec.map(|i| (i - k + 1) as u32),
        recovery_horizon_s: steps
            .last()
            .map_or(0.0, |l| (l.t - kidnap_t - c.hold_s).max(0.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scoring::criterion::tests::step;

    fn trace(recover_from: Option<f64>) -> Vec<StepRecord> {
        // 10 Hz for 10 s; kidnapped at 3.0 s. Localized before, 4 m off after, until
        // `recover_from`. p_inject turns positive from 3.2 s.
        (0..100)
            .map(|i| {
                let t = i as f64 * 0.1;
                let ok = t < 2.95 || recover_from.is_some_and(|r| t >= r - 0.05);
                let mut s = step(t, Some(if ok { 0.05 } else { 4.0 }), 0.0);
                s.p_inject = Some(if t >= 3.15 { 0.3 } else { 0.0 });
                s
            })
            .collect()
    }

    #[test]
    fn detection_and_recovery_are_counted_from_the_kidnap() {
        let s = score_kidnap(&trace(Some(4.5)), 3.0, &LocalizedCriterion::default());
        assert!(s.localized_before);
        assert!(s.detected);
        // First step at or after 3.0 s is index 30; p_inject > 0 first at index 32.
        assert_eq!(s.detection_steps, Some(3));
        assert!((s.detection_latency_s.unwrap() - 0.2).abs() < 1e-9);
        assert!(s.recovered);
        assert_eq!(s.recovery_steps, Some(16));
        assert!((s.recovery_time_s.unwrap() - 1.5).abs() < 1e-9);
    }

    #[test]
    fn recovery_too_late_to_hold_is_censored() {
        // Localized again only from 8.5 s: 1.4 s of trace left, less than the 2 s hold.
        let s = score_kidnap(&trace(Some(8.5)), 3.0, &LocalizedCriterion::default());
        assert!(!s.recovered);
        assert_eq!(s.recovery_time_s, None);
        // Last scan 9.9 s, kidnap 3.0 s, hold 2 s: a recovery starting after 4.9 s cannot hold.
        assert!((s.recovery_horizon_s - 4.9).abs() < 1e-9, "{s:?}");
        let s = score_kidnap(&trace(None), 3.0, &LocalizedCriterion::default());
        assert!(!s.recovered && s.detected);
    }

    #[test]
    fn lost_signal_counts_as_detection() {
        let mut steps = trace(None);
        for s in &mut steps {
            s.p_inject = None;
        }
        steps[35].lost_signal = true;
        let s = score_kidnap(&steps, 3.0, &LocalizedCriterion::default());
        assert_eq!(s.detection_steps, Some(6));
    }
}
