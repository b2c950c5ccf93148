//! The scorecard's COST table: one row per localizer label, from the summary's per-label cost
//! figures ([`Summary::cost_by_localizer`]).

use super::format::{num, table};
use crate::results::Summary;

/// The COST table: one row per localizer label over every run of the summary whose world was
/// simulated. A label may carry different parameters in different scenarios (the twin rooms
/// give every filter 2000 particles); the per-(scenario, localizer) figures are in
/// `summary.json`.
pub fn cost_table(s: &Summary) -> String {
    let costs = s.cost_by_localizer();
    if costs.is_empty() {
        return String::new();
    }
    let rows: Vec<Vec<String>> = costs
        .iter()
        .map(|c| {
            let f = &c.figures;
            vec![
                c.localizer.clone(),
                f.runs.to_string(),
                format!("{:.0}%", 100.0 * f.corrected_share),
                format!(
                    "{} / {}",
                    num(f.ms_per_update_median, 2),
                    num(f.ms_per_update_p95, 2)
                ),
                format!("{:.0} / {}", f.particles_mean, f.particles_max),
                f.memory_bytes.map_or("-".into(), |b| {
                    format!("{:.2}", b as f64 / (1024.0 * 1024.0))
                }),
            ]
        })
        .collect();
    let mut out = String::from(
        "COST (per localizer over all runs; ms per correcting update: wall clock, or an external process's CPU time)\n",
    );
    out.push_str(&table(
        &[
            "localizer",
            "runs",
            "corrected",
            "ms med / max p95",
            "particles mean / max",
            "peak MiB",
        ],
        &rows,
    ));
    out
}
