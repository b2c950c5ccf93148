//! The terminal scorecard: one table per task, a row per (scenario, localizer).

use std::fmt::Write as _;

use crate::results::{Aggregate, Summary};
use crate::scoring::{Rate, Spread};
use crate::spec::TaskKind;

fn rate(r: &Rate) -> String {
    format!("{}/{} [{:.2}-{:.2}]", r.successes, r.trials, r.lo95, r.hi95)
}

fn num(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.digits$}"))
}

/// The median of a spread; a censored median prints as `never`.
fn median(s: &Spread, digits: usize) -> String {
    match s.median {
        Some(x) => format!("{x:.digits$}"),
        None if s.censored > 0 => "never".into(),
        None => "-".into(),
    }
}

/// `median / p90 / max` of a spread of times; a censored quantile prints as `never`.
fn times(s: &Spread, digits: usize) -> String {
    let q = |v: Option<f64>| match v {
        Some(x) => format!("{x:.digits$}"),
        None if s.censored > 0 => "never".into(),
        None => "-".into(),
    };
    format!("{} / {} / {}", q(s.median), q(s.p90), num(s.max, digits))
}

/// Renders rows as an aligned text table.
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut w: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate() {
            w[i] = w[i].max(c.chars().count());
        }
    }
    let mut out = String::new();
    let line = |cells: &[String], out: &mut String| {
        let parts: Vec<String> = cells
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{c:<width$}", width = w[i]))
            .collect();
        let _ = writeln!(out, "  {}", parts.join("  ").trim_end());
    };
    line(
        &header.iter().map(|h| h.to_string()).collect::<Vec<_>>(),
        &mut out,
    );
    line(
        &w.iter().map(|&n| "-".repeat(n)).collect::<Vec<_>>(),
        &mut out,
    );
    for r in rows {
        line(r, &mut out);
    }
    out
}

fn common(a: &Aggregate) -> Vec<String> {
    // Not the localizer's, or not another sample: left out of the denominators, but never
    // out of sight.
    let mut runs = a.runs.to_string();
    if a.simulation_failures > 0 {
        runs += &format!(" (+{} sim failed)", a.simulation_failures);
    }
    if a.repeated_trials > 0 {
        runs += &format!(" (+{} repeated)", a.repeated_trials);
    }
    vec![a.scenario.clone(), a.localizer.clone(), runs]
}

/// The trials whose world could not be simulated, one line each, or nothing.
pub fn simulation_failures(s: &Summary) -> String {
    let failed = s.simulation_failures();
    if failed.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "SIMULATION FAILURES ({} trials; the harness's, not the localizers': left out of every figure)\n",
        failed.len()
    );
    for (scenario, trial, why) in failed {
        let _ = writeln!(
            out,
            "  {scenario} trial {trial} (master seed {}): {why}",
            s.master_seed
        );
    }
    out.push('\n');
    out
}

/// Median and p95 of the update time: many updates are cheap skips (the filters correct
/// only after `update_min_d` / `update_min_a` of motion), so the p95 shows the real cost.
fn cost(a: &Aggregate) -> String {
    format!(
        "{} / {}",
        num(a.ms_per_update_median, 2),
        num(a.ms_per_update_p95, 2)
    )
}

/// Appends one task's table: `title`, then a row per aggregate of `task` (scenario,
/// localizer, runs, then `cells`) under `header` (the three leading columns included).
fn section(
    out: &mut String,
    s: &Summary,
    task: TaskKind,
    title: &str,
    header: &[&str],
    cells: impl Fn(&Aggregate) -> Vec<String>,
) {
    let rows: Vec<Vec<String>> = s
        .aggregates
        .iter()
        .filter(|a| a.task == task)
        .map(|a| {
            let mut r = common(a);
            r.extend(cells(a));
            r.push(cost(a));
            r
        })
        .collect();
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(out, "{title}");
    let mut h = vec!["scenario", "localizer", "runs"];
    h.extend_from_slice(header);
    h.push("ms med / p95");
    out.push_str(&table(&h, &rows));
    out.push('\n');
}

/// The criterion of a task's rows as the title says it: "localized = <= 0.3 m and <= 10 deg"
/// and the hold ("2 s") when every row of the task was scored with the same one, else a
/// pointer to the per-scenario figures.
fn criterion_text(s: &Summary, task: TaskKind) -> (String, Option<String>) {
    let mut seen: Vec<crate::scoring::LocalizedCriterion> = Vec::new();
    for c in s
        .aggregates
        .iter()
        .filter(|a| a.task == task)
        .filter_map(|a| a.criterion)
    {
        if !seen.contains(&c) {
            seen.push(c);
        }
    }
    match seen.as_slice() {
        [c] => (
            format!(
                "localized = within {} m and {} deg",
                c.max_position_error_m, c.max_heading_error_deg
            ),
            Some(format!("{} s", c.hold_s)),
        ),
        [] => ("localized as each scenario defines".into(), None),
        _ => (
            "criteria differ by scenario: see `criterion` in summary.json".into(),
            None,
        ),
    }
}

/// `successes/trials` of an optional rate, `-` when absent.
fn count(r: Option<&Rate>) -> String {
    r.map_or("-".into(), |d| format!("{}/{}", d.successes, d.trials))
}

/// The scorecard of a summary: a tracking, a global and a kidnapped table (those present),
/// then the COST table.
pub fn scorecard(s: &Summary) -> String {
    let mut out = String::new();
    let share = 100.0 * crate::scoring::TRACKING_SUCCESS_SHARE;
    let (loc, _) = criterion_text(s, TaskKind::Tracking);
    section(
        &mut out,
        s,
        TaskKind::Tracking,
        &format!(
            "TRACKING ({loc}; success = localized >= {share:.0}% of scans; medians across seeds)"
        ),
        &[
            "success [95% CI]",
            "rmse m",
            "at corr. m",
            "rmse deg",
            "lost s",
            "fail",
        ],
        |a| {
            vec![
                rate(&a.success),
                num(a.rmse_position_m.median, 3),
                num(a.rmse_position_corrected_m.median, 3),
                num(a.rmse_heading_deg.median, 2),
                num(a.time_lost_s.median, 1),
                a.failures.to_string(),
            ]
        },
    );
    section(
        &mut out,
        s,
        TaskKind::Global,
        &{
            let (loc, hold) = criterion_text(s, TaskKind::Global);
            format!(
                "GLOBAL ({loc}; converged = localized and staying so {}; times med / p90 / max)",
                hold.unwrap_or_else(|| "the hold".into())
            )
        },
        &[
            "converged [95% CI]",
            "time s",
            "steps",
            "wrong mode",
            "bimodal s / steps",
            "fail",
        ],
        |a| {
            vec![
                rate(&a.success),
                a.converge_time_s
                    .as_ref()
                    .map_or("-".into(), |s| times(s, 1)),
                a.converge_steps
                    .as_ref()
                    .map_or("-".into(), |s| median(s, 0)),
                count(a.wrong_mode.as_ref()),
                match (&a.bimodal_s, &a.bimodal_steps) {
                    (Some(t), Some(n)) => format!("{} / {}", num(t.median, 1), num(n.median, 0)),
                    (Some(t), None) => num(t.median, 1),
                    _ => "-".into(),
                },
                a.failures.to_string(),
            ]
        },
    );
    section(
        &mut out,
        s,
        TaskKind::Kidnapped,
        &{
            let (loc, hold) = criterion_text(s, TaskKind::Kidnapped);
            format!(
                "KIDNAPPED ({loc}; recovered = localized again and staying so {}; never = censored)",
                hold.unwrap_or_else(|| "the hold".into())
            )
        },
        &[
            "recovered [95% CI]",
            "time s",
            "steps",
            "never",
            "detected",
            "detect s",
            "false /min",
            "loc. before",
        ],
        |a| {
            let rec = a.recovery_time_s.as_ref();
            vec![
                rate(&a.success),
                rec.map_or("-".into(), |s| times(s, 1)),
                a.recovery_steps
                    .as_ref()
                    .map_or("-".into(), |s| times(s, 0)),
                rec.map_or("-".into(), |s| {
                    let pct = 100.0 * f64::from(s.censored) / f64::from(s.n.max(1));
                    match a.recovery_censored_after_s {
                        Some(h) => format!("{pct:.0}% (>{h:.1} s)"),
                        None => format!("{pct:.0}%"),
                    }
                }),
                count(a.detected.as_ref()),
                a.detection_latency_s
                    .as_ref()
                    .map_or("-".into(), |s| median(s, 1)),
                num(a.false_alarms_per_min, 2),
                count(a.localized_before_kidnap.as_ref()),
            ]
        },
    );
    out.push_str(&cost_table(s));
    out.push_str(&simulation_failures(s));
    out
}

/// The COST table: one row per localizer label over every run of the summary. A label may
/// carry different parameters in different scenarios (the twin rooms give every filter 2000
/// particles); the per-(scenario, localizer) figures are in `summary.json`.
pub fn cost_table(s: &Summary) -> String {
    let mut labels: Vec<&str> = Vec::new();
    for a in &s.aggregates {
        if !labels.contains(&a.localizer.as_str()) {
            labels.push(&a.localizer);
        }
    }
    if labels.is_empty() {
        return String::new();
    }
    let rows: Vec<Vec<String>> = labels
        .iter()
        .map(|&l| {
            let runs: Vec<_> = s.runs.iter().filter(|r| r.key.localizer == l).collect();
            let n = runs.len().max(1) as f64;
            let medians: Vec<f64> = runs
                .iter()
                .filter_map(|r| r.cost.ms_per_update_median)
                .collect();
            let p95 = runs
                .iter()
                .filter_map(|r| r.cost.ms_per_update_p95)
                .reduce(f64::max);
            let corrected = runs.iter().map(|r| r.cost.corrected_share).sum::<f64>() / n;
            let mean = runs.iter().map(|r| r.cost.particles_mean).sum::<f64>() / n;
            let max = runs.iter().map(|r| r.cost.particles_max).max().unwrap_or(0);
            let mem = runs.iter().filter_map(|r| r.cost.memory_bytes).max();
            vec![
                l.to_string(),
                runs.len().to_string(),
                format!("{:.0}%", 100.0 * corrected),
                format!(
                    "{} / {}",
                    num(crate::scoring::quantile(&medians, 0.5), 2),
                    num(p95, 2)
                ),
                format!("{mean:.0} / {max}"),
                mem.map_or("-".into(), |b| {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_aligns_columns() {
        let t = table(&["a", "bbb"], &[vec!["xxxx".into(), "y".into()]]);
        assert_eq!(t, "  a     bbb\n  ----  ---\n  xxxx  y\n");
    }

    #[test]
    fn censored_median_prints_never() {
        let s = Spread::of(&[None, None, Some(1.0)]);
        assert_eq!(times(&s, 1), "never / never / 1.0");
        assert_eq!(median(&s, 0), "never");
        assert_eq!(median(&Spread::of(&[]), 0), "-");
        assert_eq!(median(&Spread::of(&[Some(2.0), None, Some(3.0)]), 1), "3.0");
    }

    /// Guards the denominators: a trial whose world could not be simulated used to be scored
    /// as a failure of every localizer (2 of the 50 kidnaps, published as 48/50 for filters
    /// that recovered 48 of 48); now it is counted apart and named.
    /// Guards the intervals against copies: six twin-room trials that differed only in
    /// their seeds' unused streams gave a deterministic localizer six identical runs, scored
    /// 6/6 [0.61-1.00] as if they were six samples. A run that repeats an earlier trial step
    /// for step is now counted once and shown as repeated.
    #[test]
    fn a_repeated_trial_is_counted_once() {
        use crate::results::RunResult;
        use crate::scoring::StepRecord;
        use localizers::Pose2;
        let steps: Vec<StepRecord> = (0..50)
            .map(|i| StepRecord {
                estimate: Some(Pose2::new(1.0, 2.0, 0.0)),
                mass: 1.0,
                ..StepRecord::without_estimate(i as f64 * 0.1, Pose2::new(1.0, 2.0, 0.0))
            })
            .collect();
        let mut other = steps.clone();
        other[7].estimate = Some(Pose2::new(1.0 + 1e-12, 2.0, 0.0));
        let run = RunResult::tracking_for_test;
        let runs = vec![
            run(0, &steps),
            run(1, &steps),
            run(2, &steps),
            run(3, &other),
        ];
        let s = Summary::from_runs(runs, 7, "g".into(), None);
        let a = s.aggregate("s", "l").unwrap();
        assert_eq!((a.runs, a.repeated_trials), (2, 2));
        assert_eq!((a.success.successes, a.success.trials), (2, 2));
        assert!(scorecard(&s).contains("2 (+2 repeated)"));
    }

    #[test]
    fn a_failed_simulation_is_in_no_localizer_s_denominator() {
        use crate::results::{RunKey, RunResult};
        use crate::scoring::{LocalizedCriterion, StepRecord};
        use localizers::Pose2;
        let c = LocalizedCriterion::default();
        let key = |trial| RunKey {
            scenario: "k".into(),
            trial,
            localizer: "amcl".into(),
        };
        // Two trials tracked perfectly for 5 s (at different places: distinct experiments),
        // one that could not be simulated.
        let steps = |t: u32| -> Vec<StepRecord> {
            let p = Pose2::new(1.0 + f64::from(t), 2.0, 0.0);
            (0..50)
                .map(|i| StepRecord {
                    estimate: Some(p),
                    mass: 1.0,
                    ..StepRecord::without_estimate(i as f64 * 0.1, p)
                })
                .collect()
        };
        let ok = |t| {
            RunResult::score(
                key(t),
                TaskKind::Tracking,
                "amcl",
                "d".into(),
                &steps(t),
                None,
                None,
                None,
                &c,
            )
        };
        let failed = RunResult::simulation_failed(
            key(2),
            TaskKind::Tracking,
            "amcl",
            "d".into(),
            "no reachable goal for the random tour".into(),
            &c,
        );
        assert!(!failed.success());
        let s = Summary::from_runs(vec![ok(0), ok(1), failed], 7, "g".into(), None);
        let a = s.aggregate("k", "amcl").unwrap();
        assert_eq!((a.runs, a.simulation_failures, a.failures), (2, 1, 0));
        assert_eq!((a.success.successes, a.success.trials), (2, 2));
        let card = scorecard(&s);
        assert!(card.contains("2 (+1 sim failed)"), "{card}");
        // The title says the criterion the runs were scored with.
        assert!(
            card.contains(
                "TRACKING (localized = within 0.3 m and 10 deg; success = localized >= 95% of scans"
            ),
            "{card}"
        );
        let mut strict = LocalizedCriterion {
            max_position_error_m: 0.1,
            hold_s: 3.0,
            ..c
        };
        let r = |k, c: &LocalizedCriterion| {
            RunResult::score(
                key(k),
                TaskKind::Kidnapped,
                "amcl",
                "d".into(),
                &steps(k),
                None,
                None,
                Some(1.0),
                c,
            )
        };
        let ks = Summary::from_runs(vec![r(0, &strict), r(1, &strict)], 7, "g".into(), None);
        let kc = scorecard(&ks);
        let title = "KIDNAPPED (localized = within 0.1 m and 10 deg; recovered = localized again \
                     and staying so 3 s";
        assert!(kc.contains(title), "{kc}");
        assert_eq!(ks.aggregates[0].criterion, Some(strict));
        strict.hold_s = 1.0;
        let mut other = r(1, &c);
        other.key.scenario = "k2".into();
        let mixed = Summary::from_runs(vec![r(0, &strict), other], 7, "g".into(), None);
        assert!(scorecard(&mixed).contains("criteria differ by scenario"));
        assert!(
            card.contains("k trial 2 (master seed 7): no reachable goal for the random tour"),
            "{card}"
        );
    }

    #[test]
    fn cost_table_takes_peaks_and_shares_over_a_label_s_runs() {
        use crate::results::{RunKey, RunResult};
        use crate::scoring::{LocalizedCriterion, StepRecord};
        use localizers::Pose2;
        // Two runs of `amcl`: 10 scans each, 5 resp. 10 corrected at 1 ms resp. 3 ms, 100
        // resp. 400 particles, 1 MiB resp. 3 MiB; one run of `grid` with no memory figure.
        let run = |scenario: &str, loc: &str, corrected: usize, ms: f64, n: usize, mem| {
            let steps: Vec<StepRecord> = (0..10)
                .map(|i| StepRecord {
                    t: i as f64 * 0.1,
                    true_pose: Pose2::new(0.0, 0.0, 0.0),
                    estimate: Some(Pose2::new(0.0, 0.0, 0.0)),
                    mass: 1.0,
                    p_inject: None,
                    lost_signal: false,
                    update_ms: ms,
                    corrected: i < corrected,
                    particle_count: n,
                    region_mass: None,
                    telemetry: Default::default(),
                })
                .collect();
            let key = RunKey {
                scenario: scenario.into(),
                trial: 0,
                localizer: loc.into(),
            };
            RunResult::score(
                key,
                TaskKind::Tracking,
                "amcl",
                "d".into(),
                &steps,
                None,
                mem,
                None,
                &LocalizedCriterion::default(),
            )
        };
        let s = Summary::from_runs(
            vec![
                run("a", "amcl", 5, 1.0, 100, Some(1 << 20)),
                run("b", "amcl", 10, 3.0, 400, Some(3 << 20)),
                run("a", "grid", 10, 2.0, 50, None),
            ],
            1,
            "g".into(),
            None,
        );
        let t = cost_table(&s);
        let amcl = t
            .lines()
            .find(|l| l.trim_start().starts_with("amcl"))
            .unwrap();
        let cells: Vec<&str> = amcl
            .split("  ")
            .map(str::trim)
            .filter(|c| !c.is_empty())
            .collect();
        assert_eq!(
            cells,
            ["amcl", "2", "75%", "2.00 / 3.00", "250 / 400", "3.00"],
            "{t}"
        );
        let grid = t
            .lines()
            .find(|l| l.trim_start().starts_with("grid"))
            .unwrap();
        assert!(grid.trim_end().ends_with('-'), "{t}");
        // The aggregate carries the same peaks for summary.json readers.
        let agg = s.aggregate("b", "amcl").unwrap();
        assert_eq!((agg.particles_max, agg.corrected_share), (400, 1.0));
    }
}
