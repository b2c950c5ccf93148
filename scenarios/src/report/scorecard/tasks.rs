//! The terminal scorecard: one table per task, a row per (scenario, localizer).

use std::fmt::Write as _;

use super::cost::cost_table;
use super::failures::simulation_failures;
use super::format::{cost, count, median, num, rate, table, times};
use crate::results::{Aggregate, Summary, TaskKind};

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

/// The scorecard of a summary: a tracking, a global and a kidnapped table (those present),
/// then the COST table.
pub fn scorecard(s: &Summary) -> String {
    let mut out = String::new();
    tracking_table(&mut out, s);
    global_table(&mut out, s);
    kidnapped_table(&mut out, s);
    out.push_str(&cost_table(s));
    out.push_str(&simulation_failures(s));
    out
}

/// The TRACKING table: success, RMSE (all scans and at corrections), time lost, failures.
fn tracking_table(out: &mut String, s: &Summary) {
    let share = 100.0 * crate::scoring::TRACKING_SUCCESS_SHARE;
    let (loc, _) = criterion_text(s, TaskKind::Tracking);
    section(
        out,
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
}

/// The GLOBAL table: convergence, its time and steps, wrong modes, time bimodal, failures.
fn global_table(out: &mut String, s: &Summary) {
    section(
        out,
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
}

/// The KIDNAPPED table: recovery, its time and steps, the censored share, detection and false alarms.
fn kidnapped_table(out: &mut String, s: &Summary) {
    section(
        out,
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
}
