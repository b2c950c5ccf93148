//! The paired rules of `compare`: a (scenario, localizer) present in both summaries with at
//! least [`MIN_PAIRS`] trials simulated in both is compared trial by trial
//! ([`super::paired`]); with fewer, by its aggregates.
//!
//! - success, wrong mode: McNemar's exact test on the discordant trials; a regression when
//!   more trials were lost than won and p < `alpha`;
//! - position RMSE, convergence / recovery time, detection latency, false alarms per minute
//!   and (when asked) the update time: the 95% interval of the mean per-trial difference; a
//!   regression when the whole interval lies above the tolerance (the tolerance's share of the
//!   baseline's mean, or its floor if larger), an improvement when it lies below minus it.
//!
//! Times compare the trials where both sides had one (a recovery that became "never" is the
//! success test's business), and only with at least [`MIN_QUANTITY_PAIRS`] such trials.

use super::compare::{Comparison, Tolerances};
use super::finding::Pair;
use super::paired::{mcnemar_p, mean_diff};
use crate::results::RunResult;

/// Paired trials needed before a pair is compared trial by trial (with fewer the aggregate
/// rules decide).
pub const MIN_PAIRS: usize = 2;

/// Paired trials a measured quantity needs on both sides before its interval is trusted: a
/// t-interval over two differences that happen to agree is narrow (two convergence times
/// 11 s later on another seed's worlds were flagged).
pub const MIN_QUANTITY_PAIRS: usize = 3;

/// One measured quantity of a run, and how far it may worsen.
struct Quantity {
    what: &'static str,
    unit: &'static str,
    get: fn(&RunResult) -> Option<f64>,
    share: f64,
    floor: f64,
}

fn false_alarms_per_min(r: &RunResult) -> Option<f64> {
    r.kidnap
        .as_ref()
        .filter(|k| k.localized_before_s > 0.0)
        .map(|k| f64::from(k.false_alarms) * 60.0 / k.localized_before_s)
}

fn quantities(t: &Tolerances) -> Vec<Quantity> {
    let mut q = vec![
        Quantity {
            what: "rmse_position_m",
            unit: "m",
            get: |r| r.tracking.rmse_position_m,
            share: t.rmse_share,
            floor: t.rmse_floor_m,
        },
        Quantity {
            what: "converge_time_s",
            unit: "s",
            get: |r| r.global.and_then(|g| g.time_to_converge_s),
            share: t.time_share,
            floor: t.time_floor_s,
        },
        Quantity {
            what: "recovery_time_s",
            unit: "s",
            get: |r| r.kidnap.as_ref().and_then(|k| k.recovery_time_s),
            share: t.time_share,
            floor: t.time_floor_s,
        },
        Quantity {
            what: "detection_latency_s",
            unit: "s",
            get: |r| r.kidnap.as_ref().and_then(|k| k.detection_latency_s),
            share: t.time_share,
            floor: t.time_floor_s,
        },
        Quantity {
            what: "false_alarms_per_min",
            unit: "/min",
            get: false_alarms_per_min,
            share: t.false_alarm_share,
            floor: t.false_alarm_floor_per_min,
        },
    ];
    if let Some(share) = t.cost_share {
        q.push(Quantity {
            what: "ms_per_update",
            unit: "ms",
            get: |r| r.cost.ms_per_update_median,
            share,
            floor: 0.05,
        });
    }
    q
}

/// Compares one (scenario, localizer) trial by trial; `false` (nothing recorded) when fewer
/// than [`MIN_PAIRS`] trials were simulated on both sides, for the aggregate rules to decide.
pub(super) fn compare_runs(
    c: &mut Comparison,
    id: &Pair,
    base: &[&RunResult],
    new: &[&RunResult],
    t: &Tolerances,
) -> bool {
    // A baseline trial that repeats an earlier one step for step is not another sample (the
    // aggregates count it once; so do the tests).
    let mut seen = std::collections::HashSet::new();
    let pairs: Vec<(&RunResult, &RunResult)> = base
        .iter()
        .filter(|b| b.simulation_failure.is_none())
        .filter(|b| b.trace_digest.as_ref().is_none_or(|d| seen.insert(d)))
        .filter_map(|b| {
            new.iter()
                .find(|n| n.key.trial == b.key.trial && n.simulation_failure.is_none())
                .map(|n| (*b, *n))
        })
        .collect();
    if pairs.len() < MIN_PAIRS {
        return false;
    }
    let n = pairs.len();
    // `what` names the outcome in findings; `label` in their text.
    let mut yes_no = |what: &str, label: &str, good: fn(&RunResult) -> bool| {
        let lost = pairs.iter().filter(|(b, n)| good(b) && !good(n)).count() as u32;
        let won = pairs.iter().filter(|(b, n)| !good(b) && good(n)).count() as u32;
        let p = mcnemar_p(lost, won);
        let text = format!(
            "{label} lost in {lost} and gained in {won} of {n} paired trials (McNemar p = {p:.3})"
        );
        if p < t.alpha && lost > won {
            c.regressions.push(id.finding(what, text));
        } else if p < t.alpha && won > lost {
            c.improvements.push(id.finding(what, text));
        } else if lost > won && mcnemar_p(lost + won, 0) >= t.alpha {
            // Even all of them lost could not reach alpha: too few trials to decide.
            c.undecided.push(id.finding(
                what,
                format!("{text}: too few trials to decide at alpha {}", t.alpha),
            ));
        }
    };
    yes_no("success", "success", RunResult::success);
    yes_no("right mode", "right mode (no held wrong mode)", |r| {
        !r.global.is_some_and(|g| g.wrong_mode)
    });
    let fb = pairs.iter().filter(|(b, _)| b.failure.is_some()).count();
    let fnew = pairs.iter().filter(|(_, n)| n.failure.is_some()).count();
    if fnew > fb {
        c.regressions.push(id.finding(
            "failed runs",
            format!("failed (diverged / NaN / crashed) runs {fb} -> {fnew} of {n} paired trials"),
        ));
    }
    for q in quantities(t) {
        compare_quantity(c, id, &pairs, &q);
    }
    true
}

/// One quantity over the paired trials: a regression when the mean difference's interval lies
/// above the tolerance, an improvement when below; with too few pairs, a worsening beyond the
/// tolerance is listed as undecided.
fn compare_quantity(
    c: &mut Comparison,
    id: &Pair,
    pairs: &[(&RunResult, &RunResult)],
    q: &Quantity,
) {
    let both: Vec<(f64, f64)> = pairs
        .iter()
        .filter_map(|(b, n)| Some(((q.get)(b)?, (q.get)(n)?)))
        .filter(|(b, n)| b.is_finite() && n.is_finite())
        .collect();
    let Some(base_mean) =
        (!both.is_empty()).then(|| both.iter().map(|p| p.0).sum::<f64>() / both.len() as f64)
    else {
        return;
    };
    let tol = (q.share * base_mean.abs()).max(q.floor);
    let diffs: Vec<f64> = both.iter().map(|(b, n)| n - b).collect();
    if both.len() < MIN_QUANTITY_PAIRS {
        let mean = diffs.iter().sum::<f64>() / diffs.len() as f64;
        if mean > tol {
            c.undecided.push(id.finding(
                q.what,
                format!(
                    "{} {mean:+.3} {} over only {} paired trial(s) (tolerance {tol:.3}): too \
                     few trials to decide",
                    q.what,
                    q.unit,
                    both.len()
                ),
            ));
        }
        return;
    }
    let Some(m) = mean_diff(&diffs) else { return };
    let text = format!(
        "{} {:+.3} {} [{:+.3}, {:+.3}] over {} paired trials (baseline mean {:.3}, \
         tolerance {tol:.3})",
        q.what, m.mean, q.unit, m.lo, m.hi, m.n, base_mean
    );
    if m.lo > tol {
        c.regressions.push(id.finding(q.what, text));
    } else if m.hi < -tol {
        c.improvements.push(id.finding(q.what, text));
    }
}

#[cfg(test)]
mod tests {
    use localizers::Pose2;

    use super::*;
    use crate::scoring::StepRecord;

    /// A 5 s tracking run of trial `trial`, `off` metres from the truth throughout.
    fn run(trial: u32, off: f64) -> RunResult {
        let steps: Vec<StepRecord> = (0..50)
            .map(|i| {
                let truth = Pose2::new(1.0 + 0.01 * f64::from(trial), 2.0, 0.0);
                StepRecord {
                    estimate: Some(Pose2::new(truth.x + off, truth.y, 0.0)),
                    mass: 1.0,
                    corrected: true,
                    ..StepRecord::without_estimate(i as f64 * 0.1, truth)
                }
            })
            .collect();
        RunResult::tracking_for_test(trial, &steps)
    }

    fn compare_sets(base: &[RunResult], new: &[RunResult]) -> Comparison {
        let mut c = Comparison::default();
        let (b, n): (Vec<&RunResult>, Vec<&RunResult>) =
            (base.iter().collect(), new.iter().collect());
        let id = Pair {
            scenario: "s",
            localizer: "l",
        };
        assert!(compare_runs(&mut c, &id, &b, &n, &Tolerances::default()));
        c
    }

    #[test]
    fn lost_trials_are_a_regression_by_mcnemar_and_a_few_are_not() {
        let base: Vec<RunResult> = (0..10).map(|t| run(t, 0.05)).collect();
        // 8 of 10 trials now fail (1 m off): p = 2 / 2^8 < 0.05.
        let worse: Vec<RunResult> = (0..10)
            .map(|t| run(t, if t < 8 { 1.0 } else { 0.05 }))
            .collect();
        let c = compare_sets(&base, &worse);
        assert!(
            c.regressions
                .iter()
                .any(|r| r.what == "success" && r.text.contains("lost in 8 and gained in 0 of 10")),
            "{c:?}"
        );
        // 2 of 10: p = 0.5, not flagged as a success regression.
        let two: Vec<RunResult> = (0..10)
            .map(|t| run(t, if t < 2 { 1.0 } else { 0.05 }))
            .collect();
        let c = compare_sets(&base, &two);
        assert!(!c.regressions.iter().any(|r| r.what == "success"), "{c:?}");
    }

    /// Four trials all lost cannot reach p < 0.05 (2 / 2^4 = 0.125): said to be undecided,
    /// not passed in silence.
    #[test]
    fn too_few_trials_to_decide_are_said_to_be() {
        let base: Vec<RunResult> = (0..4).map(|t| run(t, 0.05)).collect();
        let lost: Vec<RunResult> = (0..4).map(|t| run(t, 1.0)).collect();
        let c = compare_sets(&base, &lost);
        assert!(!c.regressions.iter().any(|r| r.what == "success"), "{c:?}");
        assert!(
            c.undecided.iter().any(|r| r.what == "success"
                && r.text.contains("lost in 4")
                && r.text.contains("too few")),
            "{c:?}"
        );
    }

    #[test]
    fn an_rmse_shift_inside_the_tolerance_is_not_flagged() {
        let base: Vec<RunResult> = (0..6).map(|t| run(t, 0.05)).collect();
        // +5 mm everywhere: the interval is [+5 mm, +5 mm], below the 1 cm floor.
        let slightly: Vec<RunResult> = (0..6).map(|t| run(t, 0.055)).collect();
        assert!(compare_sets(&base, &slightly).regressions.is_empty());
        // +5 cm everywhere: beyond max(20% of 5 cm, 1 cm).
        let worse: Vec<RunResult> = (0..6).map(|t| run(t, 0.10)).collect();
        let c = compare_sets(&base, &worse);
        assert!(
            c.regressions
                .iter()
                .any(|r| r.to_string().contains("rmse_position_m +0.050")),
            "{c:?}"
        );
    }
}
