//! `index.html` of a results directory (and `plots/*.svg`, `*.png` on request): one page that
//! needs no other file to be viewed, written from the directory's files alone, so
//! `locbench report DIR` and the end of `locbench suite` produce the same page.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::error::ReportError;
use super::figures::{cost, error_plot, names, success_bars, survival};
use super::load::ResultsDir;
use super::page::{SCRIPT, STYLE, esc, runs_tables, scorecard};
use crate::report::files::write_atomic;
use crate::visual::charts::{Chart, render_png, render_svg, svg_body, svg_font_face};

/// The report page's file name.
pub const REPORT_FILE: &str = "index.html";

/// How to write a report.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    /// Also write every chart as a PNG beside its SVG (for papers and slides).
    pub png: bool,
    /// Error-over-time plots inlined in the page, failed trials first; every trial's plot
    /// is written to `plots/` whatever this says.
    pub max_inline_error_plots: usize,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions {
            png: false,
            max_inline_error_plots: 24,
        }
    }
}

/// What a report wrote.
#[derive(Debug, Clone)]
pub struct ReportOutput {
    /// The page.
    pub index: PathBuf,
    /// Every chart file written (SVG and PNG).
    pub charts: Vec<PathBuf>,
    /// Files the results directory lacked (listed on the page as well).
    pub missing: Vec<String>,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ReportError + '_ {
    move |source| ReportError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// A file name for a scenario: its label when it is made of `[A-Za-z0-9_-]` only, else the
/// label with the others as `_` and a digest of it, so `office.v2` and `office_v2` do not
/// share a file.
fn file_stem(s: &str) -> String {
    let clean: String = s
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if clean == s {
        return clean;
    }
    let h = crate::seed::stable_hash(&[s]) as u32;
    format!("{clean}-{h:08x}")
}

struct Writer<'a> {
    plots: PathBuf,
    opts: &'a ReportOptions,
    written: Vec<PathBuf>,
}

impl Writer<'_> {
    /// Writes a chart as `plots/<stem>.svg` (and `.png`); returns the SVG without its font.
    fn chart(&mut self, stem: &str, chart: &Chart, w: u32, h: u32) -> Result<String, ReportError> {
        let failed = |why: String| ReportError::Chart {
            what: stem.to_string(),
            why,
        };
        let svg = render_svg(chart, w, h).map_err(|e| failed(e.to_string()))?;
        let path = self.plots.join(format!("{stem}.svg"));
        write_atomic(&path, svg.as_bytes()).map_err(io(&path))?;
        self.written.push(path);
        if self.opts.png {
            let path = self.plots.join(format!("{stem}.png"));
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).map_err(io(dir))?;
            }
            render_png(chart, w, h, &path).map_err(|e| failed(e.to_string()))?;
            self.written.push(path);
        }
        Ok(svg_body(&svg))
    }
}

fn figure(out: &mut String, svg: &str, link: &str) {
    let _ = write!(
        out,
        "<div class=\"chart\">{svg}<div class=\"note\"><a href=\"{}\">{}</a></div></div>",
        esc(link),
        esc(link)
    );
}

/// Writes `out/index.html` and `out/plots/` for the results directory `results`.
pub fn write_report(
    results: &Path,
    out: &Path,
    opts: &ReportOptions,
) -> Result<ReportOutput, ReportError> {
    let mut d = ResultsDir::load(results)?;
    std::fs::create_dir_all(out).map_err(io(out))?;
    d.link_from(out);
    let mut w = Writer {
        plots: out.join("plots"),
        opts,
        written: Vec::new(),
    };
    let (scenarios, localizers) = names(&d);
    let mut body = header(&d, scenarios.len(), localizers.len());
    body.push_str("<h2>Scorecard</h2><p class=\"note\">Click a header to sort; a cell opens the runs behind it.</p>");
    body.push_str(&scorecard(&d));
    success_section(&mut body, &mut w, &d)?;
    survival_section(&mut body, &mut w, &d, &scenarios)?;
    error_section(&mut body, &mut w, &d, opts)?;
    cost_section(&mut body, &mut w, &d, localizers.len())?;
    body.push_str("<h2>Runs</h2>");
    body.push_str(&runs_tables(&d));
    let page = page(&body, &d, &scenarios, &localizers);
    let index = out.join(REPORT_FILE);
    write_atomic(&index, page.as_bytes()).map_err(io(&index))?;
    Ok(ReportOutput {
        index,
        charts: w.written,
        missing: d.missing,
    })
}

/// The title line (runs, scenarios, localizers, seed, revision, partition, interruption) and
/// the lists of missing files and of trials that could not be simulated.
fn header(d: &ResultsDir, scenarios: usize, localizers: usize) -> String {
    let s = &d.summary;
    let mut body = String::new();
    let _ = write!(
        body,
        "<h1>locbench results</h1><p class=\"meta\">{} runs of {} scenario(s) x {} localizer(s), \
master seed {}, git {}, locbench {}{}{}</p>",
        s.runs.len(),
        scenarios,
        localizers,
        s.master_seed,
        esc(&s.git_revision),
        esc(&s.locbench_version),
        s.partition
            .as_ref()
            .map_or(String::new(), |p| format!(", partition {}", esc(p))),
        if s.interrupted {
            " &mdash; <b>interrupted: only finished runs are shown</b>"
        } else {
            ""
        }
    );
    if !d.missing.is_empty() {
        let _ = write!(
            body,
            "<div class=\"missing\" id=\"missing\"><b>{} expected files are missing</b>; what they \
would show is left out:<ul>",
            d.missing.len()
        );
        for m in d.missing.iter().take(200) {
            let _ = write!(body, "<li>{}</li>", esc(m));
        }
        if d.missing.len() > 200 {
            let _ = write!(body, "<li>... and {} more</li>", d.missing.len() - 200);
        }
        body.push_str("</ul></div>");
    }
    let sim_failed = s.simulation_failures();
    if !sim_failed.is_empty() {
        let _ = write!(
            body,
            "<div class=\"missing\" id=\"simulation-failures\"><b>{} trials could not be \
simulated</b>: the harness's failures, not the localizers', left out of every figure below.<ul>",
            sim_failed.len()
        );
        for (sc, t, why) in &sim_failed {
            let _ = write!(body, "<li>{} trial {t}: {}</li>", esc(sc), esc(why));
        }
        body.push_str("</ul></div>");
    }
    body
}

/// The success-rate bars of every (scenario, localizer).
fn success_section(
    body: &mut String,
    w: &mut Writer<'_>,
    d: &ResultsDir,
) -> Result<(), ReportError> {
    let s = &d.summary;
    body.push_str("<h2>Success rates</h2><div class=\"charts\">");
    let h = 160 + 26 * s.aggregates.len().min(60) as u32;
    let svg = w.chart("success", &Chart::Bars(success_bars(d)), 980, h.max(360))?;
    figure(body, &svg, "plots/success.svg");
    body.push_str("</div>");
    Ok(())
}

/// One Kaplan-Meier plot per scenario with recovery or convergence times.
fn survival_section(
    body: &mut String,
    w: &mut Writer<'_>,
    d: &ResultsDir,
    scenarios: &[String],
) -> Result<(), ReportError> {
    let mut surv = String::new();
    for sc in scenarios {
        if let Some(p) = survival(d, sc) {
            let stem = format!("survival_{}", file_stem(sc));
            let svg = w.chart(&stem, &Chart::Survival(p), 640, 400)?;
            figure(&mut surv, &svg, &format!("plots/{stem}.svg"));
        }
    }
    if !surv.is_empty() {
        body.push_str("<h2>Recovery and convergence</h2><p class=\"note\">Kaplan-Meier: the share of runs not yet recovered (kidnapped) or converged (global) over time; + marks a run censored there (it never recovered within its horizon).</p><div class=\"charts\">");
        body.push_str(&surv);
        body.push_str("</div>");
    }

    Ok(())
}

/// Error over time: every trial's plot to `plots/`, trials with a failed run inline first.
fn error_section(
    body: &mut String,
    w: &mut Writer<'_>,
    d: &ResultsDir,
    opts: &ReportOptions,
) -> Result<(), ReportError> {
    let s = &d.summary;
    let mut trials: Vec<(String, u32, bool)> = Vec::new();
    for r in &s.runs {
        match trials
            .iter_mut()
            .find(|(sc, t, _)| *sc == r.key.scenario && *t == r.key.trial)
        {
            Some(e) => e.2 |= !r.success(),
            None => trials.push((r.key.scenario.clone(), r.key.trial, !r.success())),
        }
    }
    trials.sort_by_key(|(_, _, failed)| !*failed);
    let mut inline = String::new();
    let mut listed = String::new();
    let mut shown = 0;
    for (sc, t, failed) in &trials {
        let Some(p) = error_plot(d, sc, *t) else {
            continue;
        };
        let stem = format!("error/{}_{t}", file_stem(sc));
        let svg = w.chart(&stem, &Chart::Error(p), 900, 440)?;
        let link = format!("plots/{stem}.svg");
        if shown < opts.max_inline_error_plots {
            figure(&mut inline, &svg, &link);
            shown += 1;
        } else {
            let _ = write!(
                listed,
                "<a href=\"{}\">{} / {t}{}</a> ",
                esc(&link),
                esc(sc),
                if *failed { " (failed)" } else { "" }
            );
        }
    }
    if !inline.is_empty() {
        body.push_str("<h2>Error over time</h2><p class=\"note\">Trials with a failed run first. The shaded band is the localized criterion; vertical lines are kidnaps, doors and people.</p><div class=\"charts\">");
        body.push_str(&inline);
        body.push_str("</div>");
        if !listed.is_empty() {
            let _ = write!(body, "<p class=\"note\">More trials: {listed}</p>");
        }
    }

    Ok(())
}

/// The update-time and memory chart of every localizer.
fn cost_section(
    body: &mut String,
    w: &mut Writer<'_>,
    d: &ResultsDir,
    localizers: usize,
) -> Result<(), ReportError> {
    body.push_str("<h2>Cost</h2><div class=\"charts\">");
    let h = 120 + 40 * localizers as u32;
    let svg = w.chart("cost", &Chart::Cost(cost(d)), 900, h.max(260))?;
    figure(body, &svg, "plots/cost.svg");
    body.push_str("</div>");
    Ok(())
}

/// The whole page around `body`, with the data the page's script and its tests read.
fn page(body: &str, d: &ResultsDir, scenarios: &[String], localizers: &[String]) -> String {
    let s = &d.summary;
    let data = serde_json::json!({
        "scenarios": scenarios,
        "localizers": localizers,
        "runs": s.runs.len(),
        "missing": d.missing,
    });
    let data = serde_json::to_string(&data)
        .unwrap_or_else(|_| "{}".into())
        .replace('<', "\\u003c");
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
<title>locbench results</title><style>{STYLE}</style>{font}</head><body>{body}\
<pre id=\"locbench-state\" hidden></pre>\
<script id=\"locbench-data\" type=\"application/json\">{data}</script>\
<script>{SCRIPT}</script></body></html>\n",
        font = svg_font_face(),
    )
}
