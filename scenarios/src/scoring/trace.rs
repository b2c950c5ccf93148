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
