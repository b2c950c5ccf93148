//! Kaplan-Meier curves of the fraction of runs not yet recovered over time,
//! with censored runs (never recovered before the run ended) as `+` ticks.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axis::{self, TickAxis};
use super::backend::ChartError;
use super::font::{self, AXIS_DESC_SIZE, TEXT_COLOR, TICK_SIZE};
use super::layout::{self, LegendEntry, MARGIN, Swatch};
use super::palette;

/// Kaplan-Meier plot of one or more curves.
#[derive(Debug, Clone, Default)]
pub struct SurvivalPlot {
    /// Chart title.
    pub title: String,
    /// Labels in the order that fixes their colours (e.g. every localizer of a report), so
    /// that a label has one colour in every chart; a label not in it (or an empty list)
    /// takes the colour of its position in this chart.
    pub palette: Vec<String>,
    /// Description of the time axis, e.g. `"time to recover [s]"`.
    pub x_label: String,
    /// One curve per localizer.
    pub curves: Vec<SurvivalCurve>,
}

/// The samples behind one Kaplan-Meier curve.
#[derive(Debug, Clone, Default)]
pub struct SurvivalCurve {
    /// Legend label (the sample count is appended).
    pub label: String,
    /// `(time, event_observed)`; `false` means censored at that time (the
    /// run ended unrecovered). Non-finite times are skipped.
    pub samples: Vec<(f64, bool)>,
}

/// Kaplan-Meier estimate of S(t), the fraction without an event by time t.
///
/// Returns the step points `(t, S(t))`: first `(min(0, earliest time), 1.0)`,
/// then one point at each distinct event time with the value from then on.
/// At a time with both events and censorings the censored samples still
/// count as at risk (events before censorings). Non-finite times are
/// skipped; no finite sample gives an empty vector.
pub fn kaplan_meier(samples: &[(f64, bool)]) -> Vec<(f64, f64)> {
    let mut s: Vec<(f64, bool)> = samples
        .iter()
        .copied()
        .filter(|(t, _)| t.is_finite())
        .collect();
    if s.is_empty() {
        return Vec::new();
    }
    s.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)));
    let mut out = vec![(s[0].0.min(0.0), 1.0)];
    let mut at_risk = s.len();
    let mut surv = 1.0;
    let mut i = 0;
    while i < s.len() {
        let t = s[i].0;
        let (mut events, mut censored) = (0usize, 0usize);
        while i < s.len() && s[i].0 == t {
            if s[i].1 {
                events += 1;
            } else {
                censored += 1;
            }
            i += 1;
        }
        if events > 0 {
            surv *= 1.0 - events as f64 / at_risk as f64;
            out.push((t, surv));
        }
        at_risk -= events + censored;
    }
    out
}

/// Value of the step function `km` (from [`kaplan_meier`]) at `t`,
/// right-continuous: a drop at `t` is already included. 1 before the start.
pub fn survival_at(km: &[(f64, f64)], t: f64) -> f64 {
    km.iter()
        .take_while(|(kt, _)| *kt <= t)
        .last()
        .map_or(1.0, |(_, s)| *s)
}

/// The Kaplan-Meier estimate `km` as a step curve from 1 at `start`, level until `end`.
fn step_path(km: &[(f64, f64)], start: f64, end: f64) -> Vec<(f64, f64)> {
    let mut path = Vec::with_capacity(km.len() * 2 + 1);
    let mut prev = 1.0;
    path.push((start, prev));
    for &(t, s) in km.iter().skip(1) {
        path.push((t, prev));
        path.push((t, s));
        prev = s;
    }
    path.push((end, prev));
    path
}

/// Draws `chart` on `area`: one step curve per entry, censorings as `+`.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &SurvivalPlot,
) -> Result<(), ChartError> {
    let entries: Vec<LegendEntry> = chart
        .curves
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let n = c.samples.iter().filter(|(t, _)| t.is_finite()).count();
            let color = palette::series_color(&chart.palette, &c.label, i);
            LegendEntry::new(format!("{} (n={n})", c.label), color, Swatch::Line)
        })
        .collect();
    let plot = layout::header(area, &chart.title, &entries)?;
    let times = chart
        .curves
        .iter()
        .flat_map(|c| c.samples.iter().map(|s| s.0));
    let Some((t_min, t_max)) = axis::finite_range(times) else {
        return layout::no_data(&plot, "no data");
    };
    let x0 = t_min.min(0.0);
    let x1 = if t_max > x0 {
        t_max + (t_max - x0) * 0.04
    } else {
        x0 + 1.0
    };
    let (x_keys, x_step) = axis::nice_ticks(x0, x1, 8);
    let y_keys: Vec<f64> = (0..=5).map(|k| f64::from(k) * 0.2).collect();
    let mut cc = ChartBuilder::on(&plot)
        .margin_left(MARGIN)
        .margin_right(MARGIN * 2)
        .margin_top(8)
        .margin_bottom(MARGIN / 2)
        .x_label_area_size(48)
        .y_label_area_size(62)
        .build_cartesian_2d(
            TickAxis::new(x0, x1, x_keys),
            TickAxis::new(0.0, 1.05, y_keys),
        )?;
    let x_fmt = |x: &f64| axis::format_tick(*x, x_step);
    let y_fmt = |y: &f64| axis::format_tick(*y, 0.2);
    cc.configure_mesh()
        .bold_line_style(palette::GRID)
        .axis_style(palette::AXIS)
        .label_style(font::style(TICK_SIZE, TEXT_COLOR))
        .axis_desc_style(font::style(AXIS_DESC_SIZE, TEXT_COLOR))
        .x_desc(chart.x_label.as_str())
        .y_desc("fraction not yet recovered")
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .draw()?;

    let pa = cc.plotting_area();
    for (i, curve) in chart.curves.iter().enumerate() {
        let color = palette::series_color(&chart.palette, &curve.label, i);
        let km = kaplan_meier(&curve.samples);
        let Some(&(start, _)) = km.first() else {
            continue;
        };
        let end = axis::finite_range(curve.samples.iter().map(|s| s.0)).map_or(start, |r| r.1);
        pa.draw(&PathElement::new(
            step_path(&km, start, end),
            color.stroke_width(2),
        ))?;
        let tick = color.stroke_width(2);
        for &(t, _) in curve.samples.iter().filter(|(t, e)| !*e && t.is_finite()) {
            let s = survival_at(&km, t);
            pa.draw(
                &(EmptyElement::at((t, s))
                    + PathElement::new(vec![(-5, 0), (5, 0)], tick)
                    + PathElement::new(vec![(0, -5), (0, 5)], tick)),
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::backend::{Chart, render_svg};
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn kaplan_meier_hand_example() {
        // n=7. t=1: 1 event of 7 at risk -> 6/7. t=2: censored (5 left).
        // t=3: 2 events and 1 censoring; the censored one is still at risk,
        // so 5 at risk -> 6/7 * 3/5 = 18/35. Then 2 at risk.
        // t=5: 1 event of 2 -> 9/35. t=6: censored, no step.
        let samples = [
            (3.0, false),
            (1.0, true),
            (2.0, false),
            (3.0, true),
            (6.0, false),
            (3.0, true),
            (5.0, true),
            (f64::NAN, true),
        ];
        let km = kaplan_meier(&samples);
        let expected = [
            (0.0, 1.0),
            (1.0, 6.0 / 7.0),
            (3.0, 18.0 / 35.0),
            (5.0, 9.0 / 35.0),
        ];
        assert_eq!(km.len(), expected.len(), "{km:?}");
        for (got, want) in km.iter().zip(expected) {
            assert!(close(got.0, want.0) && close(got.1, want.1), "{km:?}");
        }
        assert!(close(survival_at(&km, 2.0), 6.0 / 7.0));
        assert!(close(survival_at(&km, 3.0), 18.0 / 35.0));
        assert!(close(survival_at(&km, 6.0), 9.0 / 35.0));
        assert!(close(survival_at(&km, -1.0), 1.0));
    }

    #[test]
    fn kaplan_meier_degenerate() {
        assert!(kaplan_meier(&[]).is_empty());
        assert_eq!(kaplan_meier(&[(2.0, true)]), vec![(0.0, 1.0), (2.0, 0.0)]);
        assert_eq!(kaplan_meier(&[(2.0, false)]), vec![(0.0, 1.0)]);
    }

    #[test]
    fn svg_has_legend_with_counts() {
        let chart = Chart::Survival(SurvivalPlot {
            palette: Vec::new(),
            title: "Recovery after kidnap".into(),
            x_label: "time since kidnap [s]".into(),
            curves: vec![
                SurvivalCurve {
                    label: "amcl".into(),
                    samples: vec![(1.0, true), (4.0, false), (2.5, true)],
                },
                SurvivalCurve {
                    label: "emcl".into(),
                    samples: vec![],
                },
            ],
        });
        let svg = render_svg(&chart, 500, 350).expect("render");
        assert!(svg.contains("Recovery after kidnap"));
        assert!(svg.contains("amcl (n=3)"));
        assert!(svg.contains("emcl (n=0)"));
        assert_eq!(svg.matches("@font-face").count(), 1);
    }

    #[test]
    fn empty_and_single_sample_render() {
        for curves in [
            vec![],
            vec![SurvivalCurve::default()],
            vec![SurvivalCurve {
                label: "one".into(),
                samples: vec![(0.0, false)],
            }],
        ] {
            let chart = Chart::Survival(SurvivalPlot {
                palette: Vec::new(),
                curves,
                ..SurvivalPlot::default()
            });
            assert!(render_svg(&chart, 300, 200).is_ok());
        }
    }
}
