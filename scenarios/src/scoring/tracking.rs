//! Position tracking: how far the estimate strays from the truth while the robot drives.

use serde::{Deserialize, Serialize};

use super::criterion::LocalizedCriterion;
use super::stats::quantile;
use super::trace::{StepRecord, step_duration};

/// Share of steps that must be localized for a tracking run to count as a success.
pub const TRACKING_SUCCESS_SHARE: f64 = 0.95;

/// Tracking scores of one run. Errors are over the steps that had an estimate; steps without
/// one count as lost.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackingScore {
    /// Root-mean-square position error, metres.
    pub rmse_position_m: Option<f64>,
    /// Root-mean-square heading error, degrees.
    pub rmse_heading_deg: Option<f64>,
    /// 95th percentile of the position error, metres.
    pub p95_position_m: Option<f64>,
    /// 95th percentile of the heading error, degrees.
    pub p95_heading_deg: Option<f64>,
    /// Largest position error, metres.
    pub max_position_m: Option<f64>,
    /// Largest heading error, degrees.
    pub max_heading_deg: Option<f64>,
    /// Total time not localized (each step lasts until the next), seconds.
    pub time_lost_s: f64,
    /// Share of steps that were localized, in [0, 1].
    pub localized_share: f64,
    /// Steps that had no (finite) estimate.
    pub steps_without_estimate: u32,
    /// `localized_share >= TRACKING_SUCCESS_SHARE` (95%).
    pub success: bool,
    /// Position RMSE over the scans whose update ran a measurement correction only, metres:
    /// the filter's own accuracy, apart from the odometry drift between its corrections
    /// (`rmse_position_m` is over every scan, as a user of the estimate gets it).
    #[serde(default)]
    pub rmse_position_corrected_m: Option<f64>,
    /// Heading RMSE over the correcting scans only, degrees.
    #[serde(default)]
    pub rmse_heading_corrected_deg: Option<f64>,
}

/// Scores a tracking trace. An empty trace scores as a failure with no errors.
pub fn score_tracking(steps: &[StepRecord], c: &LocalizedCriterion) -> TrackingScore {
    let pos: Vec<f64> = steps
        .iter()
        .filter_map(StepRecord::position_error)
        .collect();
    let head: Vec<f64> = steps
        .iter()
        .filter_map(StepRecord::heading_error)
        .map(f64::to_degrees)
        .collect();
    let corrected = |f: fn(&StepRecord) -> Option<f64>| -> Vec<f64> {
        steps.iter().filter(|s| s.corrected).filter_map(f).collect()
    };
    let pos_corr = corrected(StepRecord::position_error);
    let head_corr: Vec<f64> = corrected(StepRecord::heading_error)
        .into_iter()
        .map(f64::to_degrees)
        .collect();
    let rmse = |v: &[f64]| {
        (!v.is_empty()).then(|| (v.iter().map(|e| e * e).sum::<f64>() / v.len() as f64).sqrt())
    };
    let max = |v: &[f64]| v.iter().copied().reduce(f64::max);
    let mut time_lost_s = 0.0;
    let mut localized = 0usize;
    for (i, s) in steps.iter().enumerate() {
        if c.is_localized(s) {
            localized += 1;
        } else {
            time_lost_s += step_duration(steps, i);
        }
    }
    let localized_share = if steps.is_empty() {
        0.0
    } else {
        localized as f64 / steps.len() as f64
    };
    TrackingScore {
        rmse_position_m: rmse(&pos),
        rmse_heading_deg: rmse(&head),
        p95_position_m: quantile(&pos, 0.95),
        p95_heading_deg: quantile(&head, 0.95),
        max_position_m: max(&pos),
        max_heading_deg: max(&head),
        time_lost_s,
        localized_share,
        steps_without_estimate: (steps.len() - pos.len()) as u32,
        success: !steps.is_empty() && localized_share >= TRACKING_SUCCESS_SHARE,
        rmse_position_corrected_m: rmse(&pos_corr),
        rmse_heading_corrected_deg: rmse(&head_corr),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scoring::criterion::tests::step;

    #[test]
    fn hand_computed_errors_and_time_lost() {
        // Four steps at 10 Hz with position errors 0.1, 0.2, 0.5 m and one missing estimate;
        // heading errors 0, 3, 4 deg.
        let steps = vec![
            step(0.0, Some(0.1), 0.0),
            step(0.1, Some(0.2), 3.0),
            step(0.2, Some(0.5), -4.0),
            step(0.3, None, 0.0),
        ];
        let s = score_tracking(&steps, &LocalizedCriterion::default());
        // sqrt((0.01 + 0.04 + 0.25) / 3) = sqrt(0.1) = 0.316228
        assert!((s.rmse_position_m.unwrap() - 0.1f64.sqrt()).abs() < 1e-9);
        // sqrt((0 + 9 + 16) / 3) = sqrt(25/3) = 2.886751
        assert!((s.rmse_heading_deg.unwrap() - (25.0f64 / 3.0).sqrt()).abs() < 1e-9);
        assert!((s.max_position_m.unwrap() - 0.5).abs() < 1e-9);
        assert!((s.max_heading_deg.unwrap() - 4.0).abs() < 1e-9);
        // p95 of [0.1, 0.2, 0.5]: h = 1.9 -> 0.2 + 0.9 * 0.3 = 0.47
        assert!((s.p95_position_m.unwrap() - 0.47).abs() < 1e-9);
        // Lost at step 2 (0.5 m) and step 3 (no estimate), each 0.1 s long.
        assert!((s.time_lost_s - 0.2).abs() < 1e-9);
        assert_eq!(s.localized_share, 0.5);
        assert_eq!(s.steps_without_estimate, 1);
        assert!(!s.success);
    }

    #[test]
    fn correcting_scans_are_scored_apart_as_well() {
        // Errors 0.1 (corrected), 0.3, 0.2 (corrected) m and 2 (corrected), 6, 4 (corrected)
        // deg: all scans sqrt(0.14 / 3) m, sqrt(56 / 3) deg; corrected sqrt(0.05 / 2) m,
        // sqrt(20 / 2) deg.
        let mut steps = vec![
            step(0.0, Some(0.1), 2.0),
            step(0.1, Some(0.3), 6.0),
            step(0.2, Some(0.2), 4.0),
        ];
        // `step` marks every scan corrected; the middle one is a gated scan here.
        steps[1].corrected = false;
        let s = score_tracking(&steps, &LocalizedCriterion::default());
        assert!((s.rmse_position_m.unwrap() - (0.14f64 / 3.0).sqrt()).abs() < 1e-9);
        assert!((s.rmse_position_corrected_m.unwrap() - 0.025f64.sqrt()).abs() < 1e-9);
        assert!((s.rmse_heading_deg.unwrap() - (56.0f64 / 3.0).sqrt()).abs() < 1e-9);
        assert!((s.rmse_heading_corrected_deg.unwrap() - 10.0f64.sqrt()).abs() < 1e-9);
        // No correction at all: no corrected figure, not a zero.
        steps.iter_mut().for_each(|s| s.corrected = false);
        let s = score_tracking(&steps, &LocalizedCriterion::default());
        assert_eq!(s.rmse_position_corrected_m, None);
    }

    #[test]
    fn always_localized_is_a_success() {
        let steps: Vec<_> = (0..20)
            .map(|i| step(i as f64 * 0.1, Some(0.05), 1.0))
            .collect();
        let s = score_tracking(&steps, &LocalizedCriterion::default());
        assert!(s.success);
        assert_eq!(s.time_lost_s, 0.0);
        assert_eq!(s.localized_share, 1.0);
    }

    #[test]
    fn empty_trace_fails() {
        let s = score_tracking(&[], &LocalizedCriterion::default());
        assert!(!s.success);
        assert_eq!(s.rmse_position_m, None);
    }
}
