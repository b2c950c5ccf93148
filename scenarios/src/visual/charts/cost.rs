//! Horizontal box plots of per-update compute time, one row per localizer,
//! on a log axis when the data spans more than two decades.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{self, TickAxis};
use super::backend::ChartError;
use super::font::{self, AXIS_DESC_SIZE, SMALL_SIZE, TEXT_COLOR, TICK_SIZE};
use super::layout::{self, MARGIN};
use super::palette;

/// Box plots of update time.
#[derive(Debug, Clone, Default)]
pub struct CostPlot {
    /// Chart title.
    pub title: String,
    /// Labels in the order that fixes their colours (e.g. every localizer of a report), so
    /// that a label has one colour in every chart; a label not in it (or an empty list)
    /// takes the colour of its position in this chart.
    pub palette: Vec<String>,
    /// One row per localizer, drawn top to bottom.
    pub rows: Vec<CostRow>,
}

/// The update times of one localizer.
#[derive(Debug, Clone, Default)]
pub struct CostRow {
    /// Localizer name, shown on the y axis.
    pub label: String,
    /// Update times in milliseconds; non-finite values are skipped.
    pub ms: Vec<f64>,
}

/// The five numbers a box plot row shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxStats {
    /// Number of finite samples.
    pub n: usize,
    /// 5th percentile (left whisker).
    pub p5: f64,
    /// First quartile (box left edge).
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile (box right edge).
    pub q3: f64,
    /// 95th percentile (right whisker).
    pub p95: f64,
}

/// The `q`-quantile (0..=1) of an ascending slice by linear interpolation
/// between closest ranks; `None` for an empty slice.
pub fn percentile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let pos = q.clamp(0.0, 1.0) * last as f64;
    let lo = pos.floor() as usize;
    let hi = (lo + 1).min(last);
    let frac = pos - lo as f64;
    Some(sorted[lo] + (sorted[hi] - sorted[lo]) * frac)
}

/// Box statistics of the finite values, `None` if there are none.
pub fn box_stats(values: &[f64]) -> Option<BoxStats> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    Some(BoxStats {
        n: v.len(),
        p5: percentile(&v, 0.05)?,
        q1: percentile(&v, 0.25)?,
        median: percentile(&v, 0.5)?,
        q3: percentile(&v, 0.75)?,
        p95: percentile(&v, 0.95)?,
    })
}

/// Draws `chart` on `area`.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &CostPlot,
) -> Result<(), ChartError> {
    let plot = layout::header(area, &chart.title, &[])?;
    let stats: Vec<Option<BoxStats>> = chart.rows.iter().map(|r| box_stats(&r.ms)).collect();
    let lo = stats
        .iter()
        .flatten()
        .map(|s| s.p5)
        .fold(f64::INFINITY, f64::min);
    let hi = stats
        .iter()
        .flatten()
        .map(|s| s.p95)
        .fold(f64::NEG_INFINITY, f64::max);
    if !(lo.is_finite() && hi.is_finite()) {
        return layout::no_data(&plot, "no data");
    }
    let (log, x0, x1) = x_range(lo, hi);
    let (bold, light, step) = x_ticks(log, x0, x1);
    let n = chart.rows.len();
    let (label_area, row_labels) = row_labels(chart, plot.dim_in_pixel().0);
    let y_keys: Vec<f64> = (0..n).map(|i| i as f64 + 0.5).collect();
    let mut cc = ChartBuilder::on(&plot)
        .margin_left(MARGIN)
        .margin_right(MARGIN * 2)
        .margin_top(8)
        .margin_bottom(MARGIN / 2)
        .x_label_area_size(48)
        .y_label_area_size(label_area)
        .build_cartesian_2d(
            TickAxis::new(x0, x1, bold).with_light(light),
            TickAxis::new(0.0, n as f64, y_keys),
        )?;
    let x_fmt = |x: &f64| {
        if log {
            axis::format_compact(10f64.powf(*x))
        } else {
            axis::format_tick(*x, step)
        }
    };
    let y_fmt = |y: &f64| {
        let from_top = n as f64 - 1.0 - y.floor();
        if from_top >= 0.0 {
            row_labels
                .get(from_top as usize)
                .cloned()
                .unwrap_or_default()
        } else {
            String::new()
        }
    };
    let x_desc = if log {
        "update time [ms] (log scale)"
    } else {
        "update time [ms]"
    };
    cc.configure_mesh()
        .disable_y_mesh()
        .bold_line_style(palette::GRID)
        .light_line_style(RGBColor(242, 242, 242))
        .axis_style(palette::AXIS)
        .label_style(font::style(TICK_SIZE, TEXT_COLOR))
        .axis_desc_style(font::style(AXIS_DESC_SIZE, TEXT_COLOR))
        .x_desc(x_desc)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .draw()?;

    draw_boxes(cc.plotting_area(), chart, &stats, log, x0)?;
    Ok(())
}

/// A value in axis units: its decade on a log axis, itself on a linear one.
fn to_axis(log: bool, v: f64) -> f64 {
    if log { v.log10() } else { v }
}

/// Whether the axis is logarithmic (more than two decades) and its range in axis units,
/// padded 5 % (from 0 on a linear axis whose data starts near it).
fn x_range(lo: f64, hi: f64) -> (bool, f64, f64) {
    let log = lo > 0.0 && hi / lo > 100.0;
    let (tlo, thi) = (to_axis(log, lo), to_axis(log, hi));
    let span = thi - tlo;
    let pad = if span > 0.0 {
        span * 0.05
    } else if log {
        0.3
    } else {
        (lo.abs() * 0.1).max(1e-3)
    };
    let x0 = if !log && lo >= 0.0 && lo <= 0.5 * hi {
        0.0
    } else {
        tlo - pad
    };
    let x1 = thi + pad;
    (log, x0, x1)
}

/// The bold and light ticks (decades and their multiples on a log axis) and the linear step.
fn x_ticks(log: bool, x0: f64, x1: f64) -> (Vec<f64>, Vec<f64>, f64) {
    if log {
        let (e0, e1) = (x0.floor() as i32, x1.ceil() as i32);
        let bold: Vec<f64> = (e0..=e1)
            .map(f64::from)
            .filter(|e| (x0..=x1).contains(e))
            .collect();
        let light: Vec<f64> = (e0..=e1)
            .flat_map(|e| (2..10).map(move |m| f64::from(e) + f64::from(m).log10()))
            .filter(|e| (x0..=x1).contains(e))
            .collect();
        (bold, light, 0.0)
    } else {
        let (ticks, step) = axis::nice_ticks(x0, x1, 7);
        (ticks, Vec::new(), step)
    }
}

/// The width of the label column (at most 35 % of `width` pixels) and each row's label
/// fitted into it.
fn row_labels(chart: &CostPlot, width: u32) -> (u32, Vec<String>) {
    let label_max = (width as f64 * 0.35) as u32;
    let widest = chart
        .rows
        .iter()
        .map(|r| font::text_width(&r.label, TICK_SIZE))
        .max()
        .unwrap_or(0);
    let label_area = (widest + 16).clamp(40, label_max.max(40));
    let row_labels: Vec<String> = chart
        .rows
        .iter()
        .map(|r| font::fit_text(&r.label, TICK_SIZE, label_area.saturating_sub(14)))
        .collect();
    (label_area, row_labels)
}

/// One box per row (whiskers p5-p95, box q1-q3, the median as a bar), or "no data".
fn draw_boxes<DB: DrawingBackend>(
    pa: &DrawingArea<DB, Cartesian2d<TickAxis, TickAxis>>,
    chart: &CostPlot,
    stats: &[Option<BoxStats>],
    log: bool,
    x0: f64,
) -> Result<(), ChartError> {
    let n = chart.rows.len();
    let tx = |v: f64| to_axis(log, v);
    // Row i is drawn at the top: y centre n - 1 - i + 0.5.
    let y_of = |i: usize| (n - 1 - i) as f64 + 0.5;
    for (i, st) in stats.iter().enumerate() {
        let yc = y_of(i);
        let Some(s) = st else {
            let style =
                font::style(SMALL_SIZE, palette::MUTED).pos(Pos::new(HPos::Left, VPos::Center));
            pa.draw(&Text::new("no data", (x0, yc), style))?;
            continue;
        };
        let label = chart.rows.get(i).map_or("", |r| r.label.as_str());
        let color = palette::series_color(&chart.palette, label, i);
        let [p5, q1, med, q3, p95] = [s.p5, s.q1, s.median, s.q3, s.p95].map(tx);
        let whisk = color.stroke_width(2);
        pa.draw(&PathElement::new(vec![(p5, yc), (q1, yc)], whisk))?;
        pa.draw(&PathElement::new(vec![(q3, yc), (p95, yc)], whisk))?;
        for x in [p5, p95] {
            pa.draw(&PathElement::new(
                vec![(x, yc - 0.15), (x, yc + 0.15)],
                whisk,
            ))?;
        }
        pa.draw(&Rectangle::new(
            [(q1, yc - 0.3), (q3, yc + 0.3)],
            color.mix(0.35).filled(),
        ))?;
        pa.draw(&Rectangle::new(
            [(q1, yc - 0.3), (q3, yc + 0.3)],
            color.stroke_width(2),
        ))?;
        pa.draw(&PathElement::new(
            vec![(med, yc - 0.3), (med, yc + 0.3)],
            palette::INK.stroke_width(3),
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::backend::{Chart, render_svg};
    use super::*;

    #[test]
    fn percentiles_interpolate() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&v, 0.5), Some(3.0));
        assert_eq!(percentile(&v, 0.25), Some(2.0));
        assert_eq!(percentile(&v, 0.1), Some(1.4));
        assert_eq!(percentile(&[], 0.5), None);
        let s = box_stats(&[f64::NAN, 7.0]).expect("one finite value");
        assert_eq!((s.n, s.p5, s.median, s.p95), (1, 7.0, 7.0, 7.0));
        assert!(box_stats(&[f64::NAN]).is_none());
    }

    #[test]
    fn log_axis_when_spanning_decades() {
        let chart = |ms: Vec<f64>| {
            Chart::Cost(CostPlot {
                palette: Vec::new(),
                title: "Update cost".into(),
                rows: vec![
                    CostRow {
                        label: "fast".into(),
                        ms,
                    },
                    CostRow {
                        label: "slow".into(),
                        ms: vec![200.0, 300.0, 400.0],
                    },
                ],
            })
        };
        let log = render_svg(&chart(vec![0.5, 0.6, 0.7]), 500, 300).expect("render");
        assert!(log.contains("(log scale)"));
        assert!(log.contains("fast") && log.contains("slow"));
        let lin = render_svg(&chart(vec![50.0, 60.0]), 500, 300).expect("render");
        assert!(!lin.contains("(log scale)"));
    }

    #[test]
    fn degenerate_rows_render() {
        for rows in [
            vec![],
            vec![CostRow::default()],
            vec![CostRow {
                label: "one".into(),
                ms: vec![3.0],
            }],
            vec![CostRow {
                label: "zero".into(),
                ms: vec![0.0, f64::NAN],
            }],
        ] {
            let chart = Chart::Cost(CostPlot {
                palette: Vec::new(),
                title: "t".into(),
                rows,
            });
            assert!(render_svg(&chart, 300, 200).is_ok());
        }
    }
}
