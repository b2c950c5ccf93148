//! `locbench compare BASELINE NEW`: what got better or worse, and whether anything regressed
//! beyond its tolerance (the CI gate).
//!
//! Rules, per (scenario, localizer) present in the baseline:
//! - missing in NEW: regression;
//! - success rate: regression when NEW's Wilson 95% interval lies entirely below BASELINE's;
//! - more failed (diverged/NaN) runs: regression;
//! - position RMSE (median across seeds): regression when worse by more than
//!   `rmse_share` (default 20%) and by more than 1 cm;
//! - time to converge / to recover (median): regression when worse by more than `time_share`
//!   (default 50%) and by more than 1 s, or when it became censored (never);
//! - wall-clock cost is ignored unless `cost_share` is set (machines differ).

use super::summary::{Aggregate, Summary};

/// Tolerances of a comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Allowed relative increase of the position RMSE.
    pub rmse_share: f64,
    /// Allowed relative increase of convergence / recovery times.
    pub time_share: f64,
    /// Allowed relative increase of the median update time (`None`: not compared).
    pub cost_share: Option<f64>,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rmse_share: 0.2,
            time_share: 0.5,
            cost_share: None,
        }
    }
}

/// The outcome of a comparison.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Comparison {
    /// Changes beyond tolerance for the worse.
    pub regressions: Vec<String>,
    /// Changes beyond tolerance for the better.
    pub improvements: Vec<String>,
    /// Pairs compared.
    pub compared: usize,
}

impl Comparison {
    /// The report as text.
    pub fn render(&self) -> String {
        let mut s = format!("compared {} (scenario, localizer) pairs\n", self.compared);
        for r in &self.improvements {
            s.push_str(&format!("  better: {r}\n"));
        }
        for r in &self.regressions {
            s.push_str(&format!("  WORSE:  {r}\n"));
        }
        if self.regressions.is_empty() {
            s.push_str("no regression beyond tolerance\n");
        } else {
            s.push_str(&format!(
                "{} regression(s) beyond tolerance\n",
                self.regressions.len()
            ));
        }
        s
    }
}

fn rel(old: f64, new: f64) -> f64 {
    if old.abs() < 1e-12 {
        if new.abs() < 1e-12 {
            0.0
        } else {
            f64::INFINITY
        }
    } else {
        (new - old) / old.abs()
    }
}

fn metric(
    c: &mut Comparison,
    id: &str,
    what: &str,
    old: Option<f64>,
    new: Option<f64>,
    share: f64,
    abs_floor: f64,
) {
    match (old, new) {
        (Some(o), Some(n)) => {
            let r = rel(o, n);
            if r > share && n - o > abs_floor {
                c.regressions.push(format!(
                    "{id}: {what} {o:.3} -> {n:.3} (+{:.0}%, tolerance {:.0}%)",
                    100.0 * r,
                    100.0 * share
                ));
            } else if -r > share && o - n > abs_floor {
                c.improvements
                    .push(format!("{id}: {what} {o:.3} -> {n:.3} ({:.0}%)", 100.0 * r));
            }
        }
        (Some(o), None) => c
            .regressions
            .push(format!("{id}: {what} {o:.3} -> never/none")),
        (None, Some(n)) => c
            .improvements
            .push(format!("{id}: {what} never/none -> {n:.3}")),
        (None, None) => {}
    }
}

fn compare_pair(c: &mut Comparison, b: &Aggregate, n: &Aggregate, t: &Tolerances) {
    let id = format!("{} / {}", b.scenario, b.localizer);
    if n.success.clearly_below(&b.success) {
        c.regressions.push(format!(
            "{id}: success {}/{} [{:.2}-{:.2}] -> {}/{} [{:.2}-{:.2}] (intervals no longer overlap)",
            b.success.successes, b.success.trials, b.success.lo95, b.success.hi95,
            n.success.successes, n.success.trials, n.success.lo95, n.success.hi95
        ));
    } else if b.success.clearly_below(&n.success) {
        c.improvements.push(format!(
            "{id}: success {:.2} -> {:.2}",
            b.success.rate, n.success.rate
        ));
    }
    if n.failures > b.failures {
        c.regressions.push(format!(
            "{id}: failed runs {} -> {}",
            b.failures, n.failures
        ));
    }
    metric(
        c,
        &id,
        "rmse_position_m",
        b.rmse_position_m.median,
        n.rmse_position_m.median,
        t.rmse_share,
        0.01,
    );
    if let (Some(bs), Some(ns)) = (&b.converge_time_s, &n.converge_time_s) {
        metric(
            c,
            &id,
            "converge_time_s (median)",
            bs.median,
            ns.median,
            t.time_share,
            1.0,
        );
    }
    if let (Some(bs), Some(ns)) = (&b.recovery_time_s, &n.recovery_time_s) {
        metric(
            c,
            &id,
            "recovery_time_s (median)",
            bs.median,
            ns.median,
            t.time_share,
            1.0,
        );
    }
    if let Some(share) = t.cost_share {
        metric(
            c,
            &id,
            "ms_per_update (median)",
            b.ms_per_update_median,
            n.ms_per_update_median,
            share,
            0.05,
        );
    }
}

/// Compares NEW against BASELINE.
pub fn compare(baseline: &Summary, new: &Summary, t: &Tolerances) -> Comparison {
    let mut c = Comparison::default();
    for b in &baseline.aggregates {
        match new.aggregate(&b.scenario, &b.localizer) {
            None => c
                .regressions
                .push(format!("{} / {}: missing in NEW", b.scenario, b.localizer)),
            Some(n) => {
                c.compared += 1;
                compare_pair(&mut c, b, n, t);
            }
        }
    }
    c
}
