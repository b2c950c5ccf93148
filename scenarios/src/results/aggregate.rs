//! The per-(scenario, localizer) aggregates of `summary.json`: success rates with Wilson
//! intervals and spreads across seeds, each distinct experiment counted once.

use serde::{Deserialize, Serialize};

use super::run::RunResult;
use super::task::TaskKind;
use crate::scoring::{LocalizedCriterion, Rate, Spread, quantile};

/// Per-(scenario, localizer) statistics across seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Aggregate {
    /// Scenario variant.
    pub scenario: String,
    /// Localizer label.
    pub localizer: String,
    /// Task of the scenario.
    pub task: TaskKind,
    /// Number of runs (seeds) scored: trials whose world was simulated, each distinct
    /// experiment once.
    pub runs: u32,
    /// The criterion the runs were scored with ("localized", the hold), as recorded by them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub criterion: Option<LocalizedCriterion>,
    /// Trials whose world could not be simulated: no localizer ran on them, and they are in
    /// none of this aggregate's denominators.
    #[serde(default)]
    pub simulation_failures: u32,
    /// Trials whose run repeated an earlier trial's step for step (the same trace digest):
    /// counted once, so `runs` and every interval are over distinct experiments only.
    #[serde(default)]
    pub repeated_trials: u32,
    /// Runs stopped early (diverged, NaN, panic).
    pub failures: u32,
    /// Task success (tracking: localized >= 95% of steps; global: converged; kidnapped:
    /// recovered) with its Wilson 95% interval.
    pub success: Rate,
    /// Per-run position RMSE across seeds, metres (failed runs without any estimate excluded).
    pub rmse_position_m: Spread,
    /// Per-run heading RMSE across seeds, degrees.
    pub rmse_heading_deg: Spread,
    /// Per-run position RMSE over the correcting scans only, across seeds, metres: the
    /// filter's own accuracy apart from the odometry drift between corrections.
    #[serde(default = "Spread::empty")]
    pub rmse_position_corrected_m: Spread,
    /// Per-run time lost across seeds, seconds.
    pub time_lost_s: Spread,
    /// Global: time to converge across seeds (censored = never), seconds.
    pub converge_time_s: Option<Spread>,
    /// Global: filter steps to converge across seeds.
    pub converge_steps: Option<Spread>,
    /// Global: runs with a held, confident wrong mode.
    pub wrong_mode: Option<Rate>,
    /// Global with regions: time two modes each held >= 20% of the mass, seconds.
    pub bimodal_s: Option<Spread>,
    /// Global with regions: filter corrections with two modes of >= 20% each.
    #[serde(default)]
    pub bimodal_steps: Option<Spread>,
    /// Kidnapped: recovery time across seeds (censored = never within the horizon), seconds.
    pub recovery_time_s: Option<Spread>,
    /// Kidnapped: filter steps to recover.
    pub recovery_steps: Option<Spread>,
    /// Kidnapped: the shortest horizon at which a run was censored (never recovered), seconds:
    /// every censored run is known only to need longer than this (`None`: none censored).
    #[serde(default)]
    pub recovery_censored_after_s: Option<f64>,
    /// Kidnapped: runs whose localizer signalled after the kidnap.
    pub detected: Option<Rate>,
    /// Kidnapped: runs that were localized at the scan just before the kidnap (the task's
    /// precondition; a run where it fails is still scored).
    pub localized_before_kidnap: Option<Rate>,
    /// Kidnapped: detection latency (censored = never signalled), seconds.
    pub detection_latency_s: Option<Spread>,
    /// Kidnapped: false alarms of the lost signal per minute of localized driving before the
    /// kidnap, pooled over runs (rises of the signal while localized, over the time
    /// localized); `None` without any such time.
    #[serde(default)]
    pub false_alarms_per_min: Option<f64>,
    /// Median over runs of the per-run median update time, milliseconds (wall clock).
    pub ms_per_update_median: Option<f64>,
    /// Largest per-run p95 update time, milliseconds (wall clock).
    pub ms_per_update_p95: Option<f64>,
    /// Mean hypotheses per update, averaged over runs.
    pub particles_mean: f64,
    /// Largest hypothesis count after any update of any run.
    #[serde(default)]
    pub particles_max: u32,
    /// Share of scans that ran a correction, averaged over runs.
    #[serde(default)]
    pub corrected_share: f64,
    /// Largest memory estimate over runs (each run's peak), bytes.
    pub memory_bytes: Option<u64>,
}

fn spread(v: impl Iterator<Item = Option<f64>>) -> Spread {
    Spread::of(&v.collect::<Vec<_>>())
}

/// Aggregates the runs of one (scenario, localizer). Runs whose simulation failed are counted
/// apart and left out of every figure.
pub fn aggregate(all: &[&RunResult]) -> Aggregate {
    let first = all[0];
    let simulated: Vec<&RunResult> = all
        .iter()
        .copied()
        .filter(|r| r.simulation_failure.is_none())
        .collect();
    // A run that repeats an earlier trial step for step is not another sample.
    let mut seen = std::collections::HashSet::new();
    let runs: Vec<&RunResult> = simulated
        .iter()
        .copied()
        .filter(|r| r.trace_digest.as_ref().is_none_or(|d| seen.insert(d)))
        .collect();
    let n = runs.len() as u32;
    let count = |f: &dyn Fn(&RunResult) -> bool| runs.iter().filter(|r| f(r)).count() as u32;
    let task = first.task;
    let global = task == TaskKind::Global;
    let kid = task == TaskKind::Kidnapped;
    let medians: Vec<f64> = runs
        .iter()
        .filter_map(|r| r.cost.ms_per_update_median)
        .collect();
    let p95s = runs
        .iter()
        .filter_map(|r| r.cost.ms_per_update_p95)
        .reduce(f64::max);
    let has_bimodal = runs
        .iter()
        .any(|r| r.global.is_some_and(|g| g.bimodal_s.is_some()));
    Aggregate {
        scenario: first.key.scenario.clone(),
        localizer: first.key.localizer.clone(),
        task,
        runs: n,
        simulation_failures: (all.len() - simulated.len()) as u32,
        repeated_trials: (simulated.len() - runs.len()) as u32,
        criterion: all.iter().find_map(|r| r.criterion),
        failures: count(&|r| r.failure.is_some()),
        success: Rate::new(count(&|r| r.success()), n),
        rmse_position_m: Spread::of(
            &runs
                .iter()
                .filter_map(|r| r.tracking.rmse_position_m.map(Some))
                .collect::<Vec<_>>(),
        ),
        rmse_heading_deg: Spread::of(
            &runs
                .iter()
                .filter_map(|r| r.tracking.rmse_heading_deg.map(Some))
                .collect::<Vec<_>>(),
        ),
        rmse_position_corrected_m: Spread::of(
            &runs
                .iter()
                .filter_map(|r| r.tracking.rmse_position_corrected_m.map(Some))
                .collect::<Vec<_>>(),
        ),
        time_lost_s: spread(runs.iter().map(|r| Some(r.tracking.time_lost_s))),
        converge_time_s: global.then(|| {
            spread(
                runs.iter()
                    .map(|r| r.global.and_then(|g| g.time_to_converge_s)),
            )
        }),
        converge_steps: global.then(|| {
            spread(
                runs.iter()
                    .map(|r| r.global.and_then(|g| g.steps_to_converge).map(f64::from)),
            )
        }),
        wrong_mode: global
            .then(|| Rate::new(count(&|r| r.global.is_some_and(|g| g.wrong_mode)), n)),
        bimodal_s: (global && has_bimodal)
            .then(|| spread(runs.iter().map(|r| r.global.and_then(|g| g.bimodal_s)))),
        bimodal_steps: (global && has_bimodal).then(|| {
            spread(
                runs.iter()
                    .map(|r| r.global.and_then(|g| g.bimodal_steps).map(f64::from)),
            )
        }),
        recovery_time_s: kid.then(|| {
            spread(
                runs.iter()
                    .map(|r| r.kidnap.and_then(|k| k.recovery_time_s)),
            )
        }),
        recovery_steps: kid.then(|| {
            spread(
                runs.iter()
                    .map(|r| r.kidnap.and_then(|k| k.recovery_steps).map(f64::from)),
            )
        }),
        recovery_censored_after_s: runs
            .iter()
            .filter_map(|r| r.kidnap.filter(|k| !k.recovered))
            .map(|k| k.recovery_horizon_s)
            .reduce(f64::min),
        detected: kid.then(|| Rate::new(count(&|r| r.kidnap.is_some_and(|k| k.detected)), n)),
        localized_before_kidnap: kid
            .then(|| Rate::new(count(&|r| r.kidnap.is_some_and(|k| k.localized_before)), n)),
        detection_latency_s: kid.then(|| {
            spread(
                runs.iter()
                    .map(|r| r.kidnap.and_then(|k| k.detection_latency_s)),
            )
        }),
        false_alarms_per_min: {
            let (alarms, secs) = runs
                .iter()
                .filter_map(|r| r.kidnap)
                .fold((0u32, 0.0f64), |(a, t), k| {
                    (a + k.false_alarms, t + k.localized_before_s)
                });
            (kid && secs > 0.0).then(|| f64::from(alarms) / (secs / 60.0))
        },
        ms_per_update_median: quantile(&medians, 0.5),
        ms_per_update_p95: p95s,
        particles_mean: runs.iter().map(|r| r.cost.particles_mean).sum::<f64>()
            / f64::from(n.max(1)),
        particles_max: runs.iter().map(|r| r.cost.particles_max).max().unwrap_or(0),
        corrected_share: runs.iter().map(|r| r.cost.corrected_share).sum::<f64>()
            / f64::from(n.max(1)),
        memory_bytes: runs.iter().filter_map(|r| r.cost.memory_bytes).max(),
    }
}
