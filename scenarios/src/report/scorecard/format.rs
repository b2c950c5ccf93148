//! Cells and tables of the terminal scorecard: rates with their intervals, medians, spreads
//! of times (a censored quantile prints as `never`), and aligned text tables.

use std::fmt::Write as _;

use crate::results::Aggregate;
use crate::scoring::{Rate, Spread};

/// `successes/trials [lo-hi]` of a rate with its Wilson 95% interval.
pub(super) fn rate(r: &Rate) -> String {
    format!("{}/{} [{:.2}-{:.2}]", r.successes, r.trials, r.lo95, r.hi95)
}

/// A number with `digits` decimals, `-` when absent.
pub(super) fn num(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.digits$}"))
}

/// The median of a spread; a censored median prints as `never`.
pub(super) fn median(s: &Spread, digits: usize) -> String {
    match s.median {
        Some(x) => format!("{x:.digits$}"),
        None if s.censored > 0 => "never".into(),
        None => "-".into(),
    }
}

/// `median / p90 / max` of a spread of times; a censored quantile prints as `never`.
pub(super) fn times(s: &Spread, digits: usize) -> String {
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

/// Median and p95 of the update time: many updates are cheap skips (the filters correct
/// only after `update_min_d` / `update_min_a` of motion), so the p95 shows the real cost.
pub(super) fn cost(a: &Aggregate) -> String {
    format!(
        "{} / {}",
        num(a.ms_per_update_median, 2),
        num(a.ms_per_update_p95, 2)
    )
}

/// `successes/trials` of an optional rate, `-` when absent.
pub(super) fn count(r: Option<&Rate>) -> String {
    r.map_or("-".into(), |d| format!("{}/{}", d.successes, d.trials))
}
