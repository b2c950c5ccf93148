//! The terminal scorecard: one table per task, a row per (scenario, localizer).

use std::fmt::Write as _;

use super::summary::{Aggregate, Summary};
use crate::scoring::{Rate, Spread};
use crate::spec::TaskKind;

fn rate(r: &Rate) -> String {
    format!("{}/{} [{:.2}-{:.2}]", r.successes, r.trials, r.lo95, r.hi95)
}

fn num(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.digits$}"))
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
    vec![a.scenario.clone(), a.localizer.clone(), a.runs.to_string()]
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

/// The scorecard of a summary: a tracking, a global and a kidnapped table (those present).
pub fn scorecard(s: &Summary) -> String {
    let mut out = String::new();
    let pick =
        |t: TaskKind| -> Vec<&Aggregate> { s.aggregates.iter().filter(|a| a.task == t).collect() };
    let tr = pick(TaskKind::Tracking);
    if !tr.is_empty() {
        let _ = writeln!(
            out,
            "TRACKING (success = localized >= 95% of steps; medians across seeds)"
        );
        let rows: Vec<Vec<String>> = tr
            .iter()
            .map(|a| {
                let mut r = common(a);
                r.extend([
                    rate(&a.success),
                    num(a.rmse_position_m.median, 3),
                    num(a.rmse_heading_deg.median, 2),
                    num(a.time_lost_s.median, 1),
                    a.failures.to_string(),
                    cost(a),
                ]);
                r
            })
            .collect();
        out.push_str(&table(
            &[
                "scenario",
                "localizer",
                "runs",
                "success [95% CI]",
                "rmse m",
                "rmse deg",
                "lost s",
                "fail",
                "ms med / p95",
            ],
            &rows,
        ));
        out.push('\n');
    }
    let gl = pick(TaskKind::Global);
    if !gl.is_empty() {
        let _ = writeln!(
            out,
            "GLOBAL (converged = localized and staying so 2 s; times med / p90 / max)"
        );
        let rows: Vec<Vec<String>> = gl
            .iter()
            .map(|a| {
                let mut r = common(a);
                r.extend([
                    rate(&a.success),
                    a.converge_time_s
                        .as_ref()
                        .map_or("-".into(), |s| times(s, 1)),
                    a.converge_steps
                        .as_ref()
                        .map_or("-".into(), |s| num(s.median, 0)),
                    a.wrong_mode
                        .as_ref()
                        .map_or("-".into(), |w| format!("{}/{}", w.successes, w.trials)),
                    a.bimodal_s
                        .as_ref()
                        .map_or("-".into(), |s| num(s.median, 1)),
                    a.failures.to_string(),
                    cost(a),
                ]);
                r
            })
            .collect();
        out.push_str(&table(
            &[
                "scenario",
                "localizer",
                "runs",
                "converged [95% CI]",
                "time s",
                "steps",
                "wrong mode",
                "bimodal s",
                "fail",
                "ms med / p95",
            ],
            &rows,
        ));
        out.push('\n');
    }
    let kd = pick(TaskKind::Kidnapped);
    if !kd.is_empty() {
        let _ = writeln!(
            out,
            "KIDNAPPED (recovered = localized again and staying so 2 s; never = censored)"
        );
        let rows: Vec<Vec<String>> = kd
            .iter()
            .map(|a| {
                let rec = a.recovery_time_s.as_ref();
                let mut r = common(a);
                r.extend([
                    rate(&a.success),
                    rec.map_or("-".into(), |s| times(s, 1)),
                    a.recovery_steps
                        .as_ref()
                        .map_or("-".into(), |s| times(s, 0)),
                    rec.map_or("-".into(), |s| {
                        format!(
                            "{:.0}%",
                            100.0 * f64::from(s.censored) / f64::from(s.n.max(1))
                        )
                    }),
                    a.detected
                        .as_ref()
                        .map_or("-".into(), |d| format!("{}/{}", d.successes, d.trials)),
                    a.detection_latency_s
                        .as_ref()
                        .map_or("-".into(), |s| num(s.median, 1)),
                    a.localized_before_kidnap
                        .as_ref()
                        .map_or("-".into(), |d| format!("{}/{}", d.successes, d.trials)),
                    cost(a),
                ]);
                r
            })
            .collect();
        out.push_str(&table(
            &[
                "scenario",
                "localizer",
                "runs",
                "recovered [95% CI]",
                "time s",
                "steps",
                "never",
                "detected",
                "detect s",
                "loc. before",
                "ms med / p95",
            ],
            &rows,
        ));
    }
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
    }
}
