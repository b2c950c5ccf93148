//! The report's charts, built from a loaded results directory: success rates with their
//! Wilson intervals, survival curves of recovery and convergence (censored runs kept as
//! censored), error over time per trial with its events, and update-time distributions.

use super::load::ResultsDir;
use crate::results::Summary;
use crate::spec::TaskKind;
use crate::visual::charts::{
    Bar, BarGroup, CostPlot, CostRow, ErrorPlot, ErrorSeries, EventMarker, SuccessBars,
    SurvivalCurve, SurvivalPlot,
};

/// Scenario names in summary order (first appearance), and localizer labels likewise.
pub fn names(d: &ResultsDir) -> (Vec<String>, Vec<String>) {
    names_of(&d.summary)
}

/// [`names`] of a summary.
pub fn names_of(s: &Summary) -> (Vec<String>, Vec<String>) {
    let mut sc: Vec<String> = Vec::new();
    let mut loc: Vec<String> = Vec::new();
    for a in &s.aggregates {
        if !sc.contains(&a.scenario) {
            sc.push(a.scenario.clone());
        }
        if !loc.contains(&a.localizer) {
            loc.push(a.localizer.clone());
        }
    }
    (sc, loc)
}

/// Success rate per scenario x localizer.
pub fn success_bars(d: &ResultsDir) -> SuccessBars {
    success_bars_of(&d.summary, "Task success (95% Wilson interval)", names(d).1)
}

/// Success rate per scenario x localizer of a summary, colours fixed by `palette`.
pub fn success_bars_of(s: &Summary, title: &str, palette: Vec<String>) -> SuccessBars {
    let groups = names_of(s)
        .0
        .into_iter()
        .map(|sc| BarGroup {
            bars: s
                .aggregates
                .iter()
                .filter(|a| a.scenario == sc)
                .map(|a| Bar {
                    label: a.localizer.clone(),
                    rate: a.success.rate,
                    lo: a.success.lo95,
                    hi: a.success.hi95,
                    n: a.success.trials,
                })
                .collect(),
            label: sc,
        })
        .collect();
    SuccessBars {
        title: title.into(),
        palette,
        groups,
    }
}

/// The survival plot of one scenario: kidnapped, time from the kidnap to recovery (censored
/// at the recovery horizon); global, time to converge (censored at the run's end). `None`
/// for a tracking scenario.
pub fn survival(d: &ResultsDir, scenario: &str) -> Option<SurvivalPlot> {
    let (_, localizers) = names(d);
    let task = d
        .summary
        .aggregates
        .iter()
        .find(|a| a.scenario == scenario)?
        .task;
    let x_label = match task {
        TaskKind::Kidnapped => "seconds after the kidnap",
        TaskKind::Global => "seconds from the start",
        TaskKind::Tracking => return None,
    };
    let curves = localizers
        .iter()
        .filter_map(|l| {
            let samples: Vec<(f64, bool)> = d
                .runs_of(scenario, l)
                .filter_map(|i| {
                    let r = &d.summary.runs[i];
                    if r.simulation_failure.is_some() {
                        return None;
                    }
                    match task {
                        TaskKind::Kidnapped => {
                            let k = r.kidnap?;
                            Some(
                                match (r.failure.is_none() && k.recovered, k.recovery_time_s) {
                                    (true, Some(t)) => (t, true),
                                    _ => (k.recovery_horizon_s, false),
                                },
                            )
                        }
                        _ => {
                            let g = r.global?;
                            Some(match (r.success(), g.time_to_converge_s) {
                                (true, Some(t)) => (t, true),
                                _ => (r.duration_s, false),
                            })
                        }
                    }
                })
                .collect();
            (!samples.is_empty()).then(|| SurvivalCurve {
                label: l.clone(),
                samples,
            })
        })
        .collect();
    let what = if task == TaskKind::Kidnapped {
        "not yet recovered"
    } else {
        "not yet converged"
    };
    Some(SurvivalPlot {
        title: format!("{scenario}: share of runs {what}"),
        palette: localizers.clone(),
        x_label: x_label.into(),
        curves,
    })
}

fn marker_kind(text: &str) -> &'static str {
    if text.starts_with("kidnap") {
        "kidnap"
    } else if text.starts_with("door") {
        "door"
    } else {
        "person"
    }
}

/// Error over time of one trial, every localizer that ran on it; `None` when none of its
/// runs has a time series.
pub fn error_plot(d: &ResultsDir, scenario: &str, trial: u32) -> Option<ErrorPlot> {
    let runs: Vec<usize> = (0..d.summary.runs.len())
        .filter(|&i| {
            let k = &d.summary.runs[i].key;
            k.scenario == scenario
                && k.trial == trial
                && d.series[i].as_ref().is_some_and(|s| !s.t.is_empty())
        })
        .collect();
    let first = d.series[*runs.first()?].as_ref()?;
    let markers = first
        .t
        .iter()
        .zip(&first.events)
        .flat_map(|(&t, ev)| {
            ev.split(';')
                .filter(|e| !e.is_empty())
                .map(move |e| EventMarker {
                    t,
                    kind: marker_kind(e).into(),
                    text: e.to_string(),
                })
        })
        .collect();
    let series = runs
        .iter()
        .filter_map(|&i| {
            let s = d.series[i].as_ref()?;
            Some(ErrorSeries {
                label: d.summary.runs[i].key.localizer.clone(),
                position_m: s.position_m.clone(),
                heading_deg: s.heading_deg.clone(),
            })
        })
        .collect();
    let (max_p, max_h) = d.criterion(scenario, trial);
    Some(ErrorPlot {
        title: format!("{scenario} / trial {trial}: error over time"),
        palette: names(d).1,
        t: first.t.clone(),
        series,
        markers,
        max_position_error_m: max_p,
        max_heading_error_deg: max_h,
    })
}

/// Update time per localizer over every scenario: the corrections' times where the series
/// are there (a gated filter's skipped scans cost nothing and would hide its real cost),
/// else each run's median.
pub fn cost(d: &ResultsDir) -> CostPlot {
    let (_, localizers) = names(d);
    let rows = localizers
        .iter()
        .map(|l| {
            let mut ms = Vec::new();
            for (i, r) in d.summary.runs.iter().enumerate() {
                if &r.key.localizer != l || r.simulation_failure.is_some() {
                    continue;
                }
                match &d.series[i] {
                    Some(s) => ms.extend(
                        s.update_ms
                            .iter()
                            .zip(&s.corrected)
                            .filter(|(_, c)| **c)
                            .map(|(m, _)| *m),
                    ),
                    None => ms.extend(r.cost.ms_per_update_median),
                }
            }
            CostRow {
                label: l.clone(),
                ms,
            }
        })
        .collect();
    CostPlot {
        title: "Update time per correction (wall clock, ms)".into(),
        palette: localizers.clone(),
        rows,
    }
}
