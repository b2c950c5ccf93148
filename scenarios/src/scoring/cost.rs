//! What a localizer costs: wall-clock time per update, hypotheses and memory. Wall-clock
//! figures are the only non-deterministic numbers in a result; everything else is bit-exact.

use serde::{Deserialize, Serialize};

use super::stats::quantile;
use super::trace::StepRecord;

/// Cost of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CostScore {
    /// Median wall-clock time of one update, milliseconds.
    pub ms_per_update_median: Option<f64>,
    /// 95th percentile of the update time, milliseconds.
    pub ms_per_update_p95: Option<f64>,
    /// Mean number of hypotheses after an update.
    pub particles_mean: f64,
    /// Largest number of hypotheses after an update.
    pub particles_max: u32,
    /// The localizer's own estimate of its memory, bytes (`None` if it gives none).
    pub memory_bytes: Option<u64>,
}

/// Scores the cost of a trace; `memory_bytes` comes from the localizer itself.
pub fn score_cost(steps: &[StepRecord], memory_bytes: Option<u64>) -> CostScore {
    let ms: Vec<f64> = steps.iter().map(|s| s.update_ms).collect();
    let particles_mean = if steps.is_empty() {
        0.0
    } else {
        steps.iter().map(|s| s.particle_count as f64).sum::<f64>() / steps.len() as f64
    };
    CostScore {
        ms_per_update_median: quantile(&ms, 0.5),
        ms_per_update_p95: quantile(&ms, 0.95),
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
    }
}
