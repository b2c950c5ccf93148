//! What the scorers read: one record per filter step, built by the runner from the sensor
//! log's truth and the localizer's outputs. Scoring never sees the world or the localizer.

use localizers::Pose2;
use serde::{Deserialize, Serialize};

/// One filter step as the scorers see it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// Simulated time of the scan, seconds since the start of the run.
    pub t: f64,
    /// Where the robot really was (map frame) when the scan was taken.
    pub true_pose: Pose2,
    /// The localizer's published estimate after this step (map frame), if any. `None` when
    /// the localizer had no estimate, failed, or produced a non-finite pose.
    pub estimate: Option<Pose2>,
    /// Probability mass of the estimate's mode, in [0, 1] (0 when there is no estimate).
    pub mass: f64,
    /// The localizer's injection probability this step (Augmented MCL's p_inject), if any.
    pub p_inject: Option<f64>,
    /// Whether the localizer itself flagged that it is lost this step.
    pub lost_signal: bool,
    /// Wall-clock cost of this update, milliseconds (not deterministic; cost scoring only).
    pub update_ms: f64,
    /// Whether this update ran a measurement correction. Filters with an update gate
    /// (Nav2's `update_min_d/a`) skip most scans; cost is scored over the corrections.
    #[serde(default)]
    pub corrected: bool,
    /// Hypotheses after the update (particles, or cells with mass).
    pub particle_count: usize,
    /// Belief mass inside each of the scenario's mode regions (e.g. rooms A and C for the twin
    /// rooms), in region order; `None` when the localizer gave no particles.
    pub region_mass: Option<Vec<f64>>,
    /// What the filter reported about itself at this step (what the chapter's exercises ask
    /// a user to watch); empty for localizers that have no such notion.
    #[serde(default)]
    pub telemetry: FilterTelemetry,
}

/// A particle filter's view of itself at one step, copied from its diagnostics: the figures
/// behind Augmented MCL's injection (Table 8.3's `w_fast`, `w_slow`), the weights' effective
/// sample size, and the beams `test_range_measurement` rejected.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FilterTelemetry {
    /// Effective sample size 1 / sum(w^2) of the normalized weights before resampling.
    pub ess: Option<f64>,
    /// Short-term average of the measurement likelihood (`w_fast`).
    pub w_fast: Option<f64>,
    /// Long-term average of the measurement likelihood (`w_slow`).
    pub w_slow: Option<f64>,
    /// Particles injected at this step.
    pub injected: usize,
    /// Beams rejected as unexpected obstacles at this step.
    pub rejected_beams: usize,
}

impl StepRecord {
    /// A step at `t` with no estimate (before initialisation or after a failure): no mass, no
    /// injection, no correction, no hypotheses.
    pub fn without_estimate(t: f64, true_pose: Pose2) -> StepRecord {
        StepRecord {
            t,
            true_pose,
            estimate: None,
            mass: 0.0,
            p_inject: None,
            lost_signal: false,
            update_ms: 0.0,
            corrected: false,
            particle_count: 0,
            region_mass: None,
            telemetry: FilterTelemetry::default(),
        }
    }

    /// Position error of the estimate in metres (`None` without an estimate).
    pub fn position_error(&self) -> Option<f64> {
        self.estimate.map(|e| e.distance(&self.true_pose))
    }

    /// Heading error of the estimate in radians, wrapped to [0, pi] (`None` without one).
    pub fn heading_error(&self) -> Option<f64> {
        self.estimate.map(|e| e.heading_error(&self.true_pose))
    }
}

/// A digest of what a run saw and did: per step the time, the true pose, the estimate, its
/// mass and the lost signal, as bits (not the update times, which are the machine's). Two runs
/// with the same digest are the same experiment repeated, not two samples: aggregates count
/// them once, so that no confidence interval is taken over copies.
pub fn trace_digest(steps: &[StepRecord]) -> String {
    use crate::seed::{FNV_OFFSET, fnv1a, splitmix64};
    let mut h = FNV_OFFSET;
    let mut put = |v: f64| h = fnv1a(h, &v.to_bits().to_le_bytes());
    for s in steps {
        put(s.t);
        for p in [Some(s.true_pose), s.estimate].into_iter().flatten() {
            put(p.x);
            put(p.y);
            put(p.theta);
        }
        put(if s.estimate.is_some() { 1.0 } else { 0.0 });
        put(s.mass);
        put(s.p_inject.unwrap_or(-1.0));
        put(f64::from(u8::from(s.lost_signal)));
    }
    format!("{:016x}", splitmix64(h))
}

/// Filter steps from step `from` through step `to` (inclusive): the corrections that ran
/// there (`corrected`), the one meaning of "steps" in every score. A filter gated by
/// `update_min_d` corrects at a fraction of the scans, so a count of scans would credit it
/// with steps it never took (the chapter's "about 5 steps" counts measurement updates).
pub fn corrections_between(steps: &[StepRecord], from: usize, to: usize) -> u32 {
    steps
        .get(from..=to)
        .map_or(0, |s| s.iter().filter(|s| s.corrected).count() as u32)
}

/// Duration of step `i` of a trace in seconds: the time until the next step (the last step
/// lasts as long as the one before it, or 0 for a one-step trace). Used for "time lost".
pub fn step_duration(steps: &[StepRecord], i: usize) -> f64 {
    if i + 1 < steps.len() {
        steps[i + 1].t - steps[i].t
    } else if i > 0 {
        steps[i].t - steps[i - 1].t
    } else {
        0.0
    }
}
