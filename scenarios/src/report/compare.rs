//! `locbench compare BASELINE NEW`: what got better or worse, and whether anything regressed
//! beyond its tolerance (the CI gate).
//!
//! Every (scenario, localizer) of the baseline must be in NEW (missing: a regression). Where
//! both hold at least two trials that were simulated, they are compared trial by trial
//! (`compare_paired`: McNemar's exact test for success and wrong mode, the 95% interval of
//! the mean paired difference for RMSE, times, detection latency, false alarms and cost);
//! otherwise by their aggregates:
//! - success rate: regression when NEW's Wilson 95% interval lies entirely below BASELINE's;
//! - more failed (diverged/NaN) runs: regression;
//! - position RMSE (median across seeds): regression when worse by more than
//!   `rmse_share` (default 20%) and by more than `rmse_floor_m`;
//! - time to converge / to recover (median): regression when worse by more than `time_share`
//!   (default 50%) and by more than `time_floor_s`, or when it became censored (never);
//! - wall-clock cost is ignored unless `cost_share` is set (machines differ).

use std::path::Path;

use serde::Deserialize;

use super::compare_paired::compare_runs;
use super::finding::{Finding, Pair};
use crate::results::RunResult;
use crate::results::{Aggregate, Summary};

/// Tolerances of a comparison (`--tolerances FILE`: a YAML mapping of these keys, every one
/// optional).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Tolerances {
    /// Allowed relative increase of the position RMSE.
    pub rmse_share: f64,
    /// ... and never less than this, metres.
    pub rmse_floor_m: f64,
    /// Allowed relative increase of convergence, recovery and detection times.
    pub time_share: f64,
    /// ... and never less than this, seconds.
    pub time_floor_s: f64,
    /// Allowed relative increase of the false alarms per minute localized.
    pub false_alarm_share: f64,
    /// ... and never less than this, per minute.
    pub false_alarm_floor_per_min: f64,
    /// Allowed relative increase of the median update time (`None`: not compared).
    pub cost_share: Option<f64>,
    /// Significance of the paired tests (McNemar's p below it flags a change).
    pub alpha: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rmse_share: 0.2,
            rmse_floor_m: 0.01,
            time_share: 0.5,
            time_floor_s: 1.0,
            false_alarm_share: 0.5,
            false_alarm_floor_per_min: 0.5,
            cost_share: None,
            alpha: 0.05,
        }
    }
}

/// A tolerances file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum TolerancesError {
    /// It could not be read.
    #[error("{file}: cannot read: {error}")]
    Io {
        /// The file.
        file: String,
        /// Why.
        error: std::io::Error,
    },
    /// It does not parse (unknown key, wrong type).
    #[error("{file}: {message}")]
    Invalid {
        /// The file.
        file: String,
        /// What is wrong, with the line where the parser knows it.
        message: String,
    },
    /// It parses, but a value is out of range.
    #[error("{file}: {problem}")]
    OutOfRange {
        /// The file.
        file: String,
        /// Which value, and what was expected.
        problem: ToleranceValueError,
    },
}

/// A tolerance that cannot gate anything: negative, NaN or infinite, or a significance level
/// outside (0, 1).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ToleranceValueError {
    /// A share or floor that is negative or not finite.
    #[error("`{key}`: expected a finite value >= 0, found {value}")]
    NotFiniteNonNegative {
        /// The tolerance's name (as in the file).
        key: &'static str,
        /// Its value.
        value: f64,
    },
    /// `alpha` outside (0, 1).
    #[error("`alpha`: expected a significance in (0, 1), found {0}")]
    Alpha(f64),
}

impl Tolerances {
    /// Reads a tolerances file; keys it lacks keep their defaults.
    pub fn from_yaml_file(path: &Path) -> Result<Tolerances, TolerancesError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| TolerancesError::Io {
            file: file.clone(),
            error,
        })?;
        let t: Tolerances =
            serde_saphyr::from_str(&text).map_err(|e| TolerancesError::Invalid {
                file: file.clone(),
                message: e.to_string(),
            })?;
        t.validate()
            .map_err(|problem| TolerancesError::OutOfRange { file, problem })?;
        Ok(t)
    }

    /// Refuses negative or non-finite tolerances and an `alpha` outside (0, 1).
    pub fn validate(&self) -> Result<(), ToleranceValueError> {
        for (k, v) in [
            ("rmse_share", self.rmse_share),
            ("rmse_floor_m", self.rmse_floor_m),
            ("time_share", self.time_share),
            ("time_floor_s", self.time_floor_s),
            ("false_alarm_share", self.false_alarm_share),
            ("false_alarm_floor_per_min", self.false_alarm_floor_per_min),
            ("cost_share", self.cost_share.unwrap_or(0.0)),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ToleranceValueError::NotFiniteNonNegative { key: k, value: v });
            }
        }
        if !(self.alpha > 0.0 && self.alpha < 1.0) {
            return Err(ToleranceValueError::Alpha(self.alpha));
        }
        Ok(())
    }
}

/// The outcome of a comparison.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Comparison {
    /// Changes beyond tolerance for the worse.
    pub regressions: Vec<Finding>,
    /// Changes beyond tolerance for the better.
    pub improvements: Vec<Finding>,
    /// Pairs compared.
    pub compared: usize,
    /// Of them, pairs compared trial by trial (the rest by their aggregates).
    pub paired: usize,
    /// Changes for the worse that too few trials cannot decide (not a regression, but not to
    /// be missed: give the scenario more trials).
    pub undecided: Vec<Finding>,
}

impl Comparison {
    /// The report as text.
    pub fn render(&self) -> String {
        let mut s = format!(
            "compared {} (scenario, localizer) pairs, {} of them trial by trial\n",
            self.compared, self.paired
        );
        for r in &self.improvements {
            s.push_str(&format!("  better: {r}\n"));
        }
        for r in &self.undecided {
            s.push_str(&format!("  UNDECIDED: {r}\n"));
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

/// The aggregate rule for one field (`what`, shown as `label`, e.g. `recovery_time_s
/// (median)`): a regression when the median grew by more than `share` and `abs_floor`.
fn metric(
    c: &mut Comparison,
    id: &Pair,
    (what, label): (&str, &str),
    old: Option<f64>,
    new: Option<f64>,
    share: f64,
    abs_floor: f64,
) {
    match (old, new) {
        (Some(o), Some(n)) => {
            let r = rel(o, n);
            if r > share && n - o > abs_floor {
                c.regressions.push(id.finding(
                    what,
                    format!(
                        "{label} {o:.3} -> {n:.3} (+{:.0}%, tolerance {:.0}%)",
                        100.0 * r,
                        100.0 * share
                    ),
                ));
            } else if -r > share && o - n > abs_floor {
                let text = format!("{label} {o:.3} -> {n:.3} ({:.0}%)", 100.0 * r);
                c.improvements.push(id.finding(what, text));
            }
        }
        (Some(o), None) => c
            .regressions
            .push(id.finding(what, format!("{label} {o:.3} -> never/none"))),
        (None, Some(n)) => c
            .improvements
            .push(id.finding(what, format!("{label} never/none -> {n:.3}"))),
        (None, None) => {}
    }
}

fn compare_pair(c: &mut Comparison, b: &Aggregate, n: &Aggregate, t: &Tolerances) {
    let id = &Pair {
        scenario: &b.scenario,
        localizer: &b.localizer,
    };
    if n.success.clearly_below(&b.success) {
        c.regressions.push(id.finding(
            "success",
            format!(
                "success {}/{} [{:.2}-{:.2}] -> {}/{} [{:.2}-{:.2}] (intervals no longer overlap)",
                b.success.successes,
                b.success.trials,
                b.success.lo95,
                b.success.hi95,
                n.success.successes,
                n.success.trials,
                n.success.lo95,
                n.success.hi95
            ),
        ));
    } else if b.success.clearly_below(&n.success) {
        c.improvements.push(id.finding(
            "success",
            format!("success {:.2} -> {:.2}", b.success.rate, n.success.rate),
        ));
    }
    if n.failures > b.failures {
        c.regressions.push(id.finding(
            "failed runs",
            format!("failed runs {} -> {}", b.failures, n.failures),
        ));
    }
    metric(
        c,
        id,
        ("rmse_position_m", "rmse_position_m"),
        b.rmse_position_m.median,
        n.rmse_position_m.median,
        t.rmse_share,
        t.rmse_floor_m,
    );
    if let (Some(bs), Some(ns)) = (&b.converge_time_s, &n.converge_time_s) {
        metric(
            c,
            id,
            ("converge_time_s", "converge_time_s (median)"),
            bs.median,
            ns.median,
            t.time_share,
            t.time_floor_s,
        );
    }
    if let (Some(bs), Some(ns)) = (&b.recovery_time_s, &n.recovery_time_s) {
        metric(
            c,
            id,
            ("recovery_time_s", "recovery_time_s (median)"),
            bs.median,
            ns.median,
            t.time_share,
            t.time_floor_s,
        );
    }
    if let Some(share) = t.cost_share {
        metric(
            c,
            id,
            ("ms_per_update", "ms_per_update (median)"),
            b.ms_per_update_median,
            n.ms_per_update_median,
            share,
            0.05,
        );
    }
}

/// The runs of one (scenario, localizer).
fn runs_of<'a>(s: &'a Summary, a: &Aggregate) -> Vec<&'a RunResult> {
    s.runs
        .iter()
        .filter(|r| r.key.scenario == a.scenario && r.key.localizer == a.localizer)
        .collect()
}

/// Compares NEW against BASELINE.
pub fn compare(baseline: &Summary, new: &Summary, t: &Tolerances) -> Comparison {
    let mut c = Comparison::default();
    for b in &baseline.aggregates {
        match new.aggregate(&b.scenario, &b.localizer) {
            None => c.regressions.push(
                Pair {
                    scenario: &b.scenario,
                    localizer: &b.localizer,
                }
                .finding("missing", "missing in NEW".into()),
            ),
            Some(n) => {
                c.compared += 1;
                let id = Pair {
                    scenario: &b.scenario,
                    localizer: &b.localizer,
                };
                if compare_runs(&mut c, &id, &runs_of(baseline, b), &runs_of(new, n), t) {
                    c.paired += 1;
                } else {
                    compare_pair(&mut c, b, n, t);
                }
            }
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The aggregate rule names the field a finding is about as the paired rule does; its
    /// qualifier stays in the text. (The qualifier was once part of the name.)
    #[test]
    fn the_aggregate_rule_names_the_field_and_keeps_the_qualifier_in_the_text() {
        let p = Pair {
            scenario: "k",
            localizer: "amcl",
        };
        let mut c = Comparison::default();
        let field = ("recovery_time_s", "recovery_time_s (median)");
        metric(&mut c, &p, field, Some(1.0), Some(9.0), 0.2, 0.5);
        let g = &c.regressions[0];
        assert_eq!(g.what, "recovery_time_s");
        assert!(g.to_string().contains("(median) 1.000 -> 9.000"), "{g}");
    }
}
