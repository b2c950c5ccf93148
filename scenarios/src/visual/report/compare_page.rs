//! The comparison page of `locbench compare BASELINE NEW --html FILE`: both summaries side by
//! side per (scenario, localizer), the regressions beyond tolerance marked in their rows and
//! listed, and the success-rate charts of both next to each other on one colour key.

use std::fmt::Write as _;
use std::path::Path;

use super::error::ReportError;
use super::figures::success_bars_of;
use super::page::{STYLE, esc};
use crate::report::Finding;
use crate::report::compare::Comparison;
use crate::report::files::write_atomic;
use crate::results::{Aggregate, Summary};
use crate::visual::charts::{Chart, render_svg_body, svg_font_face};

fn cell(a: Option<&Aggregate>, f: impl Fn(&Aggregate) -> String) -> String {
    a.map_or_else(|| "<i>missing</i>".to_string(), f)
}

fn success(a: &Aggregate) -> String {
    format!(
        "{}/{} [{:.2}-{:.2}]",
        a.success.successes, a.success.trials, a.success.lo95, a.success.hi95
    )
}

fn median(v: Option<f64>, unit: &str) -> String {
    v.map_or("never".into(), |x| format!("{x:.3}{unit}"))
}

fn time(a: &Aggregate) -> String {
    match (&a.recovery_time_s, &a.converge_time_s) {
        (Some(s), _) | (None, Some(s)) => median(s.median, " s"),
        _ => "-".into(),
    }
}

/// Writes the comparison page to `file`.
pub fn write_compare_page(
    baseline: &Summary,
    candidate: &Summary,
    comparison: &Comparison,
    file: &Path,
) -> Result<(), ReportError> {
    let mut palette: Vec<String> = Vec::new();
    for a in baseline.aggregates.iter().chain(&candidate.aggregates) {
        if !palette.contains(&a.localizer) {
            palette.push(a.localizer.clone());
        }
    }
    let chart = |s: &Summary, title: &str| {
        let c = Chart::Bars(success_bars_of(s, title, palette.clone()));
        let h = (160 + 26 * s.aggregates.len().min(60) as u32).max(360);
        render_svg_body(&c, 620, h).map_err(|e| ReportError::Chart {
            what: title.into(),
            why: e.to_string(),
        })
    };
    let mut body = verdict_section(baseline, candidate, comparison);
    side_by_side(&mut body, baseline, candidate, comparison);
    body.push_str("</tbody></table><h2>Success rates</h2><div class=\"charts\">");
    let _ = write!(
        body,
        "<div class=\"chart\">{}</div><div class=\"chart\">{}</div></div>",
        chart(baseline, "Baseline")?,
        chart(candidate, "Candidate")?
    );
    let state = serde_json::json!({
        "regressions": comparison.regressions.len(),
        "improvements": comparison.improvements.len(),
        "compared": comparison.compared,
    });
    let page = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
<title>locbench comparison</title><style>{STYLE}</style>{font}</head><body>{body}\
<pre id=\"locbench-state\" hidden>{state}</pre></body></html>\n",
        font = svg_font_face(),
        state = esc(&state.to_string()),
    );
    write_atomic(file, page.as_bytes()).map_err(|source| ReportError::Io {
        path: file.to_path_buf(),
        source,
    })
}

/// The title line (both sides' revisions, seeds and runs) and the verdict with every
/// regression and improvement.
fn verdict_section(baseline: &Summary, candidate: &Summary, comparison: &Comparison) -> String {
    let mut body = String::new();
    let _ = write!(
        body,
        "<h1>locbench comparison</h1><p class=\"meta\">baseline: git {}, seed {}, {} runs \
&nbsp;&rarr;&nbsp; candidate: git {}, seed {}, {} runs. {} pairs compared.</p>",
        esc(&baseline.git_revision),
        baseline.master_seed,
        baseline.runs.len(),
        esc(&candidate.git_revision),
        candidate.master_seed,
        candidate.runs.len(),
        comparison.compared
    );
    let verdict = if comparison.regressions.is_empty() {
        "no regression beyond tolerance".to_string()
    } else {
        format!(
            "{} regression(s) beyond tolerance",
            comparison.regressions.len()
        )
    };
    let _ = write!(body, "<h2 id=\"verdict\">{verdict}</h2><ul>");
    for r in &comparison.regressions {
        let _ = write!(
            body,
            "<li class=\"regression-item\"><b>worse</b>: {}</li>",
            esc(&r.to_string())
        );
    }
    for r in &comparison.improvements {
        let _ = write!(body, "<li>better: {}</li>", esc(&r.to_string()));
    }
    body
}

/// The table of every (scenario, localizer) of either side, its row marked as a regression
/// or an improvement.
fn side_by_side(
    body: &mut String,
    baseline: &Summary,
    candidate: &Summary,
    comparison: &Comparison,
) {
    body.push_str(
        "</ul><h2>Side by side</h2><table id=\"comparison\"><thead><tr><th>scenario</th>\
<th>localizer</th><th>success (baseline)</th><th>success (candidate)</th><th>failures</th>\
<th>position RMSE (baseline)</th><th>position RMSE (candidate)</th><th>recovery / convergence \
(baseline)</th><th>recovery / convergence (candidate)</th></tr></thead><tbody>",
    );
    let mut keys: Vec<(&str, &str)> = Vec::new();
    for a in baseline.aggregates.iter().chain(&candidate.aggregates) {
        if !keys.contains(&(a.scenario.as_str(), a.localizer.as_str())) {
            keys.push((&a.scenario, &a.localizer));
        }
    }
    for (sc, loc) in keys {
        let b = baseline.aggregate(sc, loc);
        let n = candidate.aggregate(sc, loc);
        let of_row = |f: &Finding| f.scenario == sc && f.localizer == loc;
        let class = if comparison.regressions.iter().any(of_row) {
            "regression"
        } else if comparison.improvements.iter().any(of_row) {
            "improvement"
        } else {
            ""
        };
        let _ = write!(
            body,
            "<tr class=\"{class}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} &rarr; {}</td>\
<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(sc),
            esc(loc),
            cell(b, success),
            cell(n, success),
            cell(b, |a| a.failures.to_string()),
            cell(n, |a| a.failures.to_string()),
            cell(b, |a| median(a.rmse_position_m.median, " m")),
            cell(n, |a| median(a.rmse_position_m.median, " m")),
            cell(b, time),
            cell(n, time),
        );
    }
}
