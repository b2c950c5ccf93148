//! The report page's HTML: header, what is missing, the scorecard (sortable, each cell
//! linking to its runs), the charts inlined as SVG (the embedded font once), and the runs
//! behind every cell with links to their files and replay pages. Static but for a small
//! script that sorts tables and fills the `window.locbench` test hook.

use std::fmt::Write;

use super::load::ResultsDir;
use crate::results::Aggregate;
use crate::scoring::Spread;

/// HTML-escapes text (element content and attribute values).
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&#39;")
}

/// An id safe in a URL fragment for a (scenario, localizer) runs table.
pub fn runs_anchor(scenario: &str, localizer: &str) -> String {
    let clean = |s: &str| -> String {
        s.chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect()
    };
    let h = crate::seed::stable_hash(&[scenario, localizer]);
    format!(
        "runs-{}-{}-{:08x}",
        clean(scenario),
        clean(localizer),
        h as u32
    )
}

fn secs(s: &Option<Spread>) -> (String, f64) {
    match s {
        Some(sp) => match sp.median {
            Some(m) => (format!("{m:.1} s"), m),
            None if sp.n > 0 => (format!("> horizon ({} censored)", sp.censored), f64::MAX),
            None => ("-".into(), f64::MAX),
        },
        None => ("-".into(), f64::MAX),
    }
}

fn opt(v: Option<f64>, digits: usize, unit: &str) -> (String, f64) {
    match v {
        Some(x) => (format!("{x:.digits$}{unit}"), x),
        None => ("-".into(), f64::MAX),
    }
}

/// One scorecard row.
fn row(out: &mut String, a: &Aggregate) {
    let link = runs_anchor(&a.scenario, &a.localizer);
    let time = if a.recovery_time_s.is_some() {
        secs(&a.recovery_time_s)
    } else {
        secs(&a.converge_time_s)
    };
    let cells = [
        (esc(&a.scenario), 0.0, true),
        (esc(&a.localizer), 0.0, true),
        (format!("{:?}", a.task).to_lowercase(), 0.0, true),
        (
            format!(
                "{}/{} ({:.0}% [{:.0}, {:.0}])",
                a.success.successes,
                a.success.trials,
                100.0 * a.success.rate,
                100.0 * a.success.lo95,
                100.0 * a.success.hi95
            ),
            a.success.rate,
            false,
        ),
        (a.failures.to_string(), f64::from(a.failures), false),
        {
            let (t, v) = opt(a.rmse_position_m.median, 3, " m");
            (t, v, false)
        },
        {
            let (t, v) = opt(a.rmse_position_corrected_m.median, 3, " m");
            (t, v, false)
        },
        {
            let (t, v) = opt(a.rmse_heading_deg.median, 2, "&deg;");
            (t, v, false)
        },
        (time.0, time.1, false),
        {
            let (t, v) = opt(a.ms_per_update_median, 3, " ms");
            (t, v, false)
        },
    ];
    out.push_str("<tr>");
    for (text, key, is_text) in cells {
        let sort = if is_text {
            format!(" data-sort=\"{text}\"")
        } else {
            format!(" data-sort=\"{key}\"")
        };
        let _ = write!(out, "<td{sort}><a href=\"#{link}\">{text}</a></td>");
    }
    out.push_str("</tr>\n");
}

/// The scorecard table.
pub fn scorecard(d: &ResultsDir) -> String {
    let mut out = String::from(
        "<div class=\"scroll\"><table class=\"sortable\" id=\"scorecard\"><thead><tr><th>scenario</th><th>localizer</th>\
<th>task</th><th>success (95% CI)</th><th>failures</th><th>position RMSE (median)</th>\
<th>position RMSE at corrections</th>\
<th>heading RMSE (median)</th><th>recovery / convergence (median)</th><th>update (median)</th>\
</tr></thead><tbody>\n",
    );
    for a in &d.summary.aggregates {
        row(&mut out, a);
    }
    out.push_str("</tbody></table></div>\n");
    out
}

/// The runs behind each scorecard row, with links to their files.
pub fn runs_tables(d: &ResultsDir) -> String {
    let mut out = String::new();
    for a in &d.summary.aggregates {
        let _ = writeln!(
            out,
            "<details id=\"{}\"><summary>{} / {}: {} runs</summary>\
<table class=\"sortable\"><thead><tr><th>trial</th><th>success</th><th>position RMSE</th>\
<th>recovery / convergence</th><th>failure</th><th>files</th></tr></thead><tbody>",
            runs_anchor(&a.scenario, &a.localizer),
            esc(&a.scenario),
            esc(&a.localizer),
            a.runs
        );
        for i in d.runs_of(&a.scenario, &a.localizer) {
            let r = &d.summary.runs[i];
            let dir = d.run_link(&r.key);
            let time = r
                .kidnap
                .and_then(|k| k.recovery_time_s)
                .or(r.global.and_then(|g| g.time_to_converge_s));
            let mut files = format!(
                "<a href=\"{0}/result.json\">result.json</a> <a href=\"{0}/timeseries.csv\">timeseries.csv</a>",
                esc(&dir)
            );
            if let Some(p) = &d.replays[i] {
                let _ = write!(files, " <a href=\"{}\">replay</a>", esc(&d.link(p)));
            }
            let (pos, pos_key) = opt(r.tracking.rmse_position_m, 3, " m");
            let (t, t_key) = opt(time, 1, " s");
            let _ = writeln!(
                out,
                "<tr class=\"{}\"><td data-sort=\"{}\">{}</td><td>{}</td><td data-sort=\"{pos_key}\">{pos}</td>\
<td data-sort=\"{t_key}\">{t}</td><td>{}</td><td>{files}</td></tr>",
                if r.success() { "ok" } else { "bad" },
                r.key.trial,
                r.key.trial,
                if r.success() { "yes" } else { "no" },
                esc(&r
                    .failure
                    .as_ref()
                    .map(ToString::to_string)
                    .unwrap_or_default())
            );
        }
        out.push_str("</tbody></table></details>\n");
    }
    out
}

/// The page's stylesheet and script.
pub const STYLE: &str = include_str!("report.css");
/// Sorting and the test hook.
pub const SCRIPT: &str = include_str!("report.js");
