//! Cost figures over a set of runs: what an aggregate reports per (scenario, localizer) and
//! the scorecard's COST table per localizer label, computed in one place.

use super::run::RunResult;
use super::summary::Summary;
use crate::scoring::quantile;

/// The cost of a set of runs.
#[derive(Debug, Clone, PartialEq)]
pub struct CostFigures {
    /// Runs the figures are over.
    pub runs: u32,
    /// Median over runs of each run's median update time, milliseconds (wall clock, or an
    /// external process's CPU time).
    pub ms_per_update_median: Option<f64>,
    /// Largest p95 update time of any run, milliseconds.
    pub ms_per_update_p95: Option<f64>,
    /// Mean over runs of each run's mean particle count.
    pub particles_mean: f64,
    /// Largest particle count of any run.
    pub particles_max: u32,
    /// Mean share of the scans that were corrections (not skipped for too little motion).
    pub corrected_share: f64,
    /// Largest memory estimate of any run, bytes.
    pub memory_bytes: Option<u64>,
}

impl CostFigures {
    /// The figures over `runs`.
    pub fn over(runs: &[&RunResult]) -> CostFigures {
        let n = runs.len() as u32;
        let medians: Vec<f64> = runs
            .iter()
            .filter_map(|r| r.cost.ms_per_update_median)
            .collect();
        CostFigures {
            runs: n,
            ms_per_update_median: quantile(&medians, 0.5),
            ms_per_update_p95: runs
                .iter()
                .filter_map(|r| r.cost.ms_per_update_p95)
                .reduce(f64::max),
            particles_mean: runs.iter().map(|r| r.cost.particles_mean).sum::<f64>()
                / f64::from(n.max(1)),
            particles_max: runs.iter().map(|r| r.cost.particles_max).max().unwrap_or(0),
            corrected_share: runs.iter().map(|r| r.cost.corrected_share).sum::<f64>()
                / f64::from(n.max(1)),
            memory_bytes: runs.iter().filter_map(|r| r.cost.memory_bytes).max(),
        }
    }
}

/// The cost of one localizer label over every run of a summary (its scenarios may give it
/// different parameters: the per-scenario figures are in the aggregates).
#[derive(Debug, Clone, PartialEq)]
pub struct LocalizerCost {
    /// The localizer label.
    pub localizer: String,
    /// Its figures over the runs whose world was simulated.
    pub figures: CostFigures,
}

impl Summary {
    /// The cost of each localizer label, in the aggregates' order of first appearance. Runs
    /// whose world could not be simulated replayed nothing and are left out.
    pub fn cost_by_localizer(&self) -> Vec<LocalizerCost> {
        let mut labels: Vec<&str> = Vec::new();
        for a in &self.aggregates {
            if !labels.contains(&a.localizer.as_str()) {
                labels.push(&a.localizer);
            }
        }
        labels
            .into_iter()
            .map(|l| {
                let runs: Vec<&RunResult> = self
                    .runs
                    .iter()
                    .filter(|r| r.key.localizer == l && r.simulation_failure.is_none())
                    .collect();
                LocalizerCost {
                    localizer: l.to_string(),
                    figures: CostFigures::over(&runs),
                }
            })
            .collect()
    }
}
