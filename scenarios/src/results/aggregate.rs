//! The per-(scenario, localizer) aggregates of `summary.json`: success rates with Wilson
//! intervals and spreads across seeds, each distinct experiment counted once.

use serde::{Deserialize, Serialize};

use super::cost::CostFigures;
use super::run::RunResult;
use super::task::TaskKind;
use crate::scoring::{LocalizedCriterion, Rate, Spread};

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

/// The spread of values where a missing one is censored (a time never reached).
fn spread(v: impl Iterator<Item = Option<f64>>) -> Spread {
    Spread::of(&v.collect::<Vec<_>>())
}

/// The spread of the values present (a run with no estimate has no RMSE: it is left out, not
/// censored).
fn present(v: impl Iterator<Item = Option<f64>>) -> Spread {
    Spread::of(&v.flatten().map(Some).collect::<Vec<_>>())
}

/// Aggregates the runs of one (scenario, localizer). Runs whose simulation failed are counted
/// apart and left out of every figure; a run that repeats an earlier trial step for step is
/// not another sample and is counted once.
pub fn aggregate(all: &[&RunResult]) -> Aggregate {
    let first = all[0];
    let simulated: Vec<&RunResult> = all
        .iter()
        .copied()
        .filter(|r| r.simulation_failure.is_none())
        .collect();
    let mut seen = std::collections::HashSet::new();
    let runs: Vec<&RunResult> = simulated
        .iter()
        .copied()
        .filter(|r| r.trace_digest.as_ref().is_none_or(|d| seen.insert(d)))
        .collect();
    let n = runs.len() as u32;
    let cost = CostFigures::over(&runs);
    let mut a = Aggregate {
        scenario: first.key.scenario.clone(),
        localizer: first.key.localizer.clone(),
        task: first.task,
        runs: n,
        simulation_failures: (all.len() - simulated.len()) as u32,
        repeated_trials: (simulated.len() - runs.len()) as u32,
        criterion: all.iter().find_map(|r| r.criterion),
        failures: count(&runs, |r| r.failure.is_some()),
        success: Rate::new(count(&runs, RunResult::success), n),
        rmse_position_m: present(runs.iter().map(|r| r.tracking.rmse_position_m)),
        rmse_heading_deg: present(runs.iter().map(|r| r.tracking.rmse_heading_deg)),
        rmse_position_corrected_m: present(
            runs.iter().map(|r| r.tracking.rmse_position_corrected_m),
        ),
        time_lost_s: spread(runs.iter().map(|r| Some(r.tracking.time_lost_s))),
        converge_time_s: None,
        converge_steps: None,
        wrong_mode: None,
        bimodal_s: None,
        bimodal_steps: None,
        recovery_time_s: None,
        recovery_steps: None,
        recovery_censored_after_s: None,
        detected: None,
        localized_before_kidnap: None,
        detection_latency_s: None,
        false_alarms_per_min: None,
        ms_per_update_median: cost.ms_per_update_median,
        ms_per_update_p95: cost.ms_per_update_p95,
        particles_mean: cost.particles_mean,
        particles_max: cost.particles_max,
        corrected_share: cost.corrected_share,
        memory_bytes: cost.memory_bytes,
    };
    match a.task {
        TaskKind::Tracking => {}
        TaskKind::Global => global_figures(&mut a, &runs),
        TaskKind::Kidnapped => kidnap_figures(&mut a, &runs),
    }
    a
}

/// How many of `runs` satisfy `f`.
fn count(runs: &[&RunResult], f: impl Fn(&RunResult) -> bool) -> u32 {
    runs.iter().filter(|r| f(r)).count() as u32
}

/// The global task's figures: time and steps to converge, wrong modes, time bimodal.
fn global_figures(a: &mut Aggregate, runs: &[&RunResult]) {
    let n = runs.len() as u32;
    let g = |f: fn(&crate::scoring::GlobalScore) -> Option<f64>| {
        spread(runs.iter().map(|r| r.global.as_ref().and_then(f)))
    };
    a.converge_time_s = Some(g(|g| g.time_to_converge_s));
    a.converge_steps = Some(g(|g| g.steps_to_converge.map(f64::from)));
    a.wrong_mode = Some(Rate::new(
        count(runs, |r| r.global.is_some_and(|g| g.wrong_mode)),
        n,
    ));
    if runs
        .iter()
        .any(|r| r.global.is_some_and(|g| g.bimodal_s.is_some()))
    {
        a.bimodal_s = Some(g(|g| g.bimodal_s));
        a.bimodal_steps = Some(g(|g| g.bimodal_steps.map(f64::from)));
    }
}

/// The kidnapped task's figures: recovery, detection and false alarms.
fn kidnap_figures(a: &mut Aggregate, runs: &[&RunResult]) {
    let n = runs.len() as u32;
    let k = |f: fn(&crate::scoring::KidnapScore) -> Option<f64>| {
        spread(runs.iter().map(|r| r.kidnap.as_ref().and_then(f)))
    };
    a.recovery_time_s = Some(k(|k| k.recovery_time_s));
    a.recovery_steps = Some(k(|k| k.recovery_steps.map(f64::from)));
    a.recovery_censored_after_s = runs
        .iter()
        .filter_map(|r| r.kidnap.filter(|k| !k.recovered))
        .map(|k| k.recovery_horizon_s)
        .reduce(f64::min);
    a.detected = Some(Rate::new(
        count(runs, |r| r.kidnap.is_some_and(|k| k.detected)),
        n,
    ));
    a.localized_before_kidnap = Some(Rate::new(
        count(runs, |r| r.kidnap.is_some_and(|k| k.localized_before)),
        n,
    ));
    a.detection_latency_s = Some(k(|k| k.detection_latency_s));
    let (alarms, secs) = runs
        .iter()
        .filter_map(|r| r.kidnap)
        .fold((0u32, 0.0f64), |(a, t), k| {
            (a + k.false_alarms, t + k.localized_before_s)
        });
    a.false_alarms_per_min = (secs > 0.0).then(|| f64::from(alarms) / (secs / 60.0));
}
