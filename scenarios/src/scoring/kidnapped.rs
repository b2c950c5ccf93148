//! The kidnapped robot: does the localizer notice, and how long until it is right again?

use serde::{Deserialize, Serialize};

use super::criterion::{LocalizedCriterion, first_held};
use super::trace::{StepRecord, corrections_between, step_duration};

/// Kidnapped-robot scores of one run. A run that never recovered within the horizon is
/// censored (`recovered == false`, times `None`), never dropped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KidnapScore {
    /// Time of the kidnap (teleport), seconds.
    pub kidnap_t: f64,
    /// Whether the step just before the kidnap was localized (the precondition the task
    /// means to set up; runs where it fails are still scored).
    pub localized_before: bool,
    /// Whether the localizer's lost signal (p_inject > 0 or its own lost flag) rose after the
    /// kidnap from a state where it had been quiet for at least `hold_s`: a signal that was
    /// already on, or flickering, at the kidnap says nothing about the kidnap.
    pub detected: bool,
    /// Time from the kidnap to that rise, seconds.
    pub detection_latency_s: Option<f64>,
    /// Filter corrections from the kidnap through that rise (1 = the first correction after;
    /// see [`corrections_between`]).
    pub detection_steps: Option<u32>,
    /// Rises of the signal before the kidnap while localized: false alarms.
    #[serde(default)]
    pub false_alarms: u32,
    /// Time localized before the kidnap, seconds (the false alarms' exposure).
    #[serde(default)]
    pub localized_before_s: f64,
    /// Localized again and staying so for `hold_s` within the horizon.
    pub recovered: bool,
    /// Time from the kidnap to the start of the held localized run, seconds.
    pub recovery_time_s: Option<f64>,
    /// Filter corrections from the kidnap through the start of the held run (1 = the first
    /// correction after).
    pub recovery_steps: Option<u32>,
    /// The latest recovery time this run could have shown, seconds: from the kidnap to the
    /// last scan, less the hold. A censored run says "recovery > horizon", no more; runs
    /// with different kidnap times are censored at different horizons.
    #[serde(default)]
    pub recovery_horizon_s: f64,
}

/// The localizer's lost signal at each step: `p_inject > 0` or its own lost flag, as of its
/// latest correction (a scan skipped by the update gate reports neither, and the state the
/// filter was in holds until it corrects again).
pub fn signal(steps: &[StepRecord]) -> Vec<bool> {
    let mut state = false;
    steps
        .iter()
        .map(|s| {
            if s.corrected || s.p_inject.is_some() || s.lost_signal {
                state = s.lost_signal || s.p_inject.is_some_and(|p| p > 0.0);
            }
            state
        })
        .collect()
}

/// Scores a kidnapped-robot trace, with the kidnap at `kidnap_t` seconds. The first step at
/// or after `kidnap_t` is the first one whose scan was taken at the new place.
pub fn score_kidnap(steps: &[StepRecord], kidnap_t: f64, c: &LocalizedCriterion) -> KidnapScore {
    let k = steps.partition_point(|s| s.t < kidnap_t);
    let localized_before = k > 0 && c.is_localized(&steps[k - 1]);
    let on = signal(steps);
    // Quiet since when: the time of the first step of the current quiet stretch.
    let mut quiet_since: Option<f64> = steps.first().map(|s| s.t);
    let mut detect = None;
    let mut false_alarms = 0;
    let mut localized_before_s = 0.0;
    for (i, s) in steps.iter().enumerate() {
        if i < k && c.is_localized(s) {
            localized_before_s += step_duration(steps, i);
        }
        let rose = on[i] && (i == 0 || !on[i - 1]);
        if rose {
            let quiet_long = quiet_since.is_some_and(|q| s.t - q >= c.hold_s - 1e-9);
            if i < k {
                if c.is_localized(s) {
                    false_alarms += 1;
                }
            } else if quiet_long && detect.is_none() {
                detect = Some(i);
            }
            quiet_since = None;
        } else if !on[i] && quiet_since.is_none() {
            quiet_since = Some(s.t);
        }
    }
    let rec = first_held(steps, k, c.hold_s, |s| c.is_localized(s));
    KidnapScore {
        kidnap_t,
        localized_before,
        detected: detect.is_some(),
        detection_latency_s: detect.map(|i| steps[i].t - kidnap_t),
        detection_steps: detect.map(|i| corrections_between(steps, k, i)),
        false_alarms,
        localized_before_s,
        recovered: rec.is_some(),
        recovery_time_s: rec.map(|i| steps[i].t - kidnap_t),
        recovery_steps: rec.map(|i| corrections_between(steps, k, i)),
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

    /// Guards the one meaning of "steps": corrections, not scans. With the filter correcting
    /// at every fifth scan (an update gate), recovery 15 scans after the kidnap is 3 steps; it
    /// used to be reported as 16.
    #[test]
    fn steps_count_corrections_not_scans() {
        let mut t = trace(Some(4.5));
        for (i, s) in t.iter_mut().enumerate() {
            s.corrected = i % 5 == 0;
        }
        let s = score_kidnap(&t, 3.0, &LocalizedCriterion::default());
        // Kidnap at scan 30 (a correction), recovered from scan 45: corrections 30, 35, 40, 45.
        assert_eq!(s.recovery_time_s.map(|x| (x * 10.0).round()), Some(15.0));
        assert_eq!(s.recovery_steps, Some(4));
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

    /// Guards "detected" against the base rate: uniform AMCL had p_inject > 0 on 42% of its
    /// corrections before any kidnap and was "detected" in every run; now a signal already on
    /// at the kidnap is no detection, and its rises while localized are false alarms.
    #[test]
    fn a_signal_that_was_already_on_is_no_detection_and_rises_before_are_false_alarms() {
        let mut steps = trace(Some(4.5));
        // Flickering before the kidnap: on at 1.0-1.2 s and from 2.5 s on, through the kidnap.
        for s in &mut steps {
            let on = (1.0..1.25).contains(&s.t) || s.t >= 2.45;
            s.p_inject = Some(if on { 0.3 } else { 0.0 });
        }
        let c = LocalizedCriterion::default();
        let r = score_kidnap(&steps, 3.0, &c);
        assert!(!r.detected, "{r:?}");
        assert_eq!(
            r.false_alarms, 2,
            "rises at 1.0 s and 2.5 s, both localized"
        );
        // Localized 0.0-2.9 s: 30 steps of 0.1 s.
        assert!((r.localized_before_s - 3.0).abs() < 1e-9, "{r:?}");
        // Quiet from 3.0 s for 2 s, then on again at 5.5 s: that rise is a detection.
        for s in &mut steps {
            if (3.0..5.45).contains(&s.t) {
                s.p_inject = Some(0.0);
            }
        }
        let r = score_kidnap(&steps, 3.0, &c);
        assert!(r.detected);
        assert!((r.detection_latency_s.unwrap() - 2.5).abs() < 1e-9, "{r:?}");
        // Gated scans (no correction, no p_inject) hold the state: no flicker, no extra rise.
        let mut gated = trace(Some(4.5));
        for (i, s) in gated.iter_mut().enumerate() {
            if i % 3 != 0 {
                s.corrected = false;
                s.p_inject = None;
            }
        }
        let r = score_kidnap(&gated, 3.0, &c);
        assert_eq!(r.false_alarms, 0);
        assert!(r.detected);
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
