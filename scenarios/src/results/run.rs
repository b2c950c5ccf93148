//! The result of one run (scenario variant, trial, localizer): its scores and its identity.

use serde::{Deserialize, Serialize};

use super::failure::{RunFailure, SimulationFailure, read_failure};
use super::key::RunKey;
use super::task::TaskKind;
use crate::scoring::{
    CostScore, GlobalScore, KidnapScore, LocalizedCriterion, StepRecord, TrackingScore, score_cost,
    score_global, score_kidnap, score_tracking, trace_digest,
};

/// The scores of one run. Everything but `cost`'s wall-clock fields is bit-identical for a
/// given master seed, whatever the thread count or run order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Which run.
    pub key: RunKey,
    /// The task.
    pub task: TaskKind,
    /// Localizer kind (`mcl`, `amcl`, ...).
    pub localizer_kind: String,
    /// Hash of the effective configuration of this run (scenario variant, localizer spec,
    /// master seed); resume reuses a stored result only when it matches.
    pub config_digest: String,
    /// Filter steps (scans) replayed.
    pub steps: u32,
    /// Simulated duration, seconds.
    pub duration_s: f64,
    /// Why the localizer was stopped early (diverged, NaN, panic), if it was: a scored failure.
    #[serde(default, deserialize_with = "read_failure")]
    pub failure: Option<RunFailure>,
    /// Error statistics over the whole run (every task).
    pub tracking: TrackingScore,
    /// Global-localization scores (global task).
    pub global: Option<GlobalScore>,
    /// Kidnapped-robot scores (kidnapped task).
    pub kidnap: Option<KidnapScore>,
    /// Cost.
    pub cost: CostScore,
    /// The last stderr lines of an external localizer process whose run failed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stderr_tail: Vec<String>,
    /// The criterion this run was scored with (absent in results of older builds).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub criterion: Option<LocalizedCriterion>,
    /// Why the world could not be simulated, when it could not: then nothing was replayed,
    /// the run is no localizer's result, and aggregates leave it out of every denominator.
    #[serde(
        default,
        deserialize_with = "read_failure",
        skip_serializing_if = "Option::is_none"
    )]
    pub simulation_failure: Option<SimulationFailure>,
    /// [`trace_digest`] of the run's steps: a run with the digest of an earlier trial of the
    /// same scenario and localizer repeats it, and aggregates count it once.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trace_digest: Option<String>,
}

impl RunResult {
    /// Scores a replay.
    #[allow(clippy::too_many_arguments)]
    pub fn score(
        key: RunKey,
        task: TaskKind,
        localizer_kind: &str,
        config_digest: String,
        steps: &[StepRecord],
        failure: Option<RunFailure>,
        memory_bytes: Option<u64>,
        kidnap_t: Option<f64>,
        c: &LocalizedCriterion,
    ) -> RunResult {
        RunResult {
            key,
            task,
            localizer_kind: localizer_kind.to_string(),
            config_digest,
            steps: steps.len() as u32,
            duration_s: steps.last().map_or(0.0, |s| s.t),
            failure,
            tracking: score_tracking(steps, c),
            global: (task == TaskKind::Global).then(|| score_global(steps, c)),
            kidnap: match (task, kidnap_t) {
                (TaskKind::Kidnapped, Some(t)) => Some(score_kidnap(steps, t, c)),
                _ => None,
            },
            cost: score_cost(steps, memory_bytes),
            stderr_tail: Vec::new(),
            criterion: Some(*c),
            simulation_failure: None,
            trace_digest: (!steps.is_empty()).then(|| trace_digest(steps)),
        }
    }

    /// The record of a run whose simulation failed (`why`): no steps, no localizer failure,
    /// never a success, and left out of the aggregates.
    pub fn simulation_failed(
        key: RunKey,
        task: TaskKind,
        localizer_kind: &str,
        config_digest: String,
        why: SimulationFailure,
        c: &LocalizedCriterion,
    ) -> RunResult {
        let mut r = RunResult::score(
            key,
            task,
            localizer_kind,
            config_digest,
            &[],
            None,
            None,
            None,
            c,
        );
        r.simulation_failure = Some(why);
        r
    }

    /// Did this run succeed at its task? Tracking: localized >= 95% of steps; global:
    /// converged; kidnapped: recovered. A failed (diverged) run never succeeds.
    pub fn success(&self) -> bool {
        if self.failure.is_some() || self.simulation_failure.is_some() {
            return false;
        }
        match self.task {
            TaskKind::Tracking => self.tracking.success,
            TaskKind::Global => self.global.is_some_and(|g| g.success),
            TaskKind::Kidnapped => self.kidnap.is_some_and(|k| k.recovered),
        }
    }

    /// A tracking run `s/<trial>/l` of localizer kind `mcl` scored from `steps` with the
    /// default criterion: the record the report modules' tests build their summaries from.
    #[cfg(test)]
    pub(crate) fn tracking_for_test(trial: u32, steps: &[StepRecord]) -> RunResult {
        let key = RunKey {
            scenario: "s".into(),
            trial,
            localizer: "l".into(),
        };
        let c = LocalizedCriterion::default();
        RunResult::score(
            key,
            TaskKind::Tracking,
            "mcl",
            "d".into(),
            steps,
            None,
            None,
            None,
            &c,
        )
    }

    /// A copy with the wall-clock fields cleared: what determinism tests compare.
    pub fn without_timing(&self) -> RunResult {
        let mut r = self.clone();
        r.cost.ms_per_update_median = None;
        r.cost.ms_per_update_p95 = None;
        r
    }
}
