//! What a localizer costs: wall-clock time per update, hypotheses and memory. Wall-clock
//! figures are the only non-deterministic numbers in a result; everything else is bit-exact.

use serde::{Deserialize, Serialize};

use super::stats::quantile;
use super::trace::StepRecord;

/// Cost of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CostScore {
    /// Median wall-clock time of one correcting update (a scan the localizer used),
    /// milliseconds. Gated filters skip most scans at near-zero cost; those are left out so
    /// the figure is what a correction costs.
    pub ms_per_update_median: Option<f64>,
    /// 95th percentile of the correcting update time, milliseconds.
    pub ms_per_update_p95: Option<f64>,
    /// Share of scans on which the localizer ran a correction, in [0, 1].
    #[serde(default)]
    pub corrected_share: f64,
    /// Mean number of hypotheses after an update.
    pub particles_mean: f64,
    /// Largest number of hypotheses after an update.
    pub particles_max: u32,
    /// The localizer's own estimate of its memory, the peak over the run, bytes (`None` if
    /// it gives none).
    pub memory_bytes: Option<u64>,
}

/// Scores the cost of a trace; `memory_bytes` comes from the localizer itself. Update times
/// are taken over the correcting updates only (none corrected: no time is reported).
pub fn score_cost(steps: &[StepRecord], memory_bytes: Option<u64>) -> CostScore {
    let ms: Vec<f64> = steps
        .iter()
        .filter(|s| s.corrected)
        .map(|s| s.update_ms)
        .collect();
    let corrected_share = if steps.is_empty() {
        0.0
    } else {
        ms.len() as f64 / steps.len() as f64
    };
    let particles_mean = if steps.is_empty() {
        0.0
    } else {
        steps.iter().map(|s| s.particle_count as f64).sum::<f64>() / steps.len() as f64
    };
    CostScore {
        ms_per_update_median: quantile(&ms, 0.5),
        ms_per_update_p95: quantile(&ms, 0.95),
        corrected_share,
        particles_mean,
        particles_max: steps
            .iter()
            .map(|s| s.particle_count as u32)
            .max()
            .unwrap_or(0),
        memory_bytes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scoring::criterion::tests::step;

    #[test]
    fn cost_from_hand_values() {
        let mut steps: Vec<_> = (0..5).map(|i| step(i as f64, Some(0.0), 0.0)).collect();
        for (i, s) in steps.iter_mut().enumerate() {
            s.update_ms = [5.0, 1.0, 3.0, 2.0, 4.0][i];
            s.particle_count = [100, 200, 300, 400, 500][i];
        }
        let c = score_cost(&steps, Some(1024));
        assert_eq!(c.ms_per_update_median, Some(3.0));
        // h = 4 * 0.95 = 3.8: 4 + 0.8 * (5 - 4)
        assert!((c.ms_per_update_p95.unwrap() - 4.8).abs() < 1e-12);
        assert_eq!(c.particles_mean, 300.0);
        assert_eq!(c.particles_max, 500);
        assert_eq!(c.memory_bytes, Some(1024));
        assert_eq!(c.corrected_share, 1.0);
    }

    #[test]
    fn skipped_scans_do_not_count_as_updates() {
        // A gated filter: corrections cost 8 and 10 ms, the three skipped scans ~0 ms.
        let mut steps: Vec<_> = (0..5).map(|i| step(i as f64, Some(0.0), 0.0)).collect();
        for (i, s) in steps.iter_mut().enumerate() {
            s.update_ms = [8.0, 0.01, 0.01, 10.0, 0.01][i];
            s.corrected = [true, false, false, true, false][i];
        }
        let c = score_cost(&steps, None);
        assert_eq!(c.ms_per_update_median, Some(9.0));
        assert!((c.corrected_share - 0.4).abs() < 1e-12);
        for s in &mut steps {
            s.corrected = false;
        }
        let none = score_cost(&steps, None);
        assert_eq!(none.ms_per_update_median, None);
        assert_eq!(none.corrected_share, 0.0);
    }
}
