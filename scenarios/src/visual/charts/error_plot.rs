//! Localization error over time: position error and heading error in two
//! stacked panels sharing the time axis, with the "localized" band below
//! each threshold shaded and scenario events as labelled vertical lines.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{self, TickAxis};
use super::backend::ChartError;
use super::font::{self, AXIS_DESC_SIZE, SMALL_SIZE, TEXT_COLOR, TICK_SIZE};
use super::layout::{self, LegendEntry, MARGIN, StripLabel, Swatch};
use super::palette;

const MARKER_ROWS: usize = 2;
const X_LABEL_AREA: i32 = 46;
const Y_LABEL_AREA: i32 = 66;

/// Error-over-time chart of one run (or several localizers on one run).
#[derive(Debug, Clone, Default)]
pub struct ErrorPlot {
    /// Chart title.
    pub title: String,
    /// Labels in the order that fixes their colours (e.g. every localizer of a report), so
    /// that a label has one colour in every chart; a label not in it (or an empty list)
    /// takes the colour of its position in this chart.
    pub palette: Vec<String>,
    /// Sample times in seconds, shared by all series.
    pub t: Vec<f64>,
    /// One series per localizer, indexed like `t`.
    pub series: Vec<ErrorSeries>,
    /// Scenario events to mark.
    pub markers: Vec<EventMarker>,
    /// Position error threshold of the "localized" band, metres.
    pub max_position_error_m: f64,
    /// Heading error threshold of the "localized" band, degrees.
    pub max_heading_error_deg: f64,
}

/// One localizer's errors; `None` (or NaN) leaves a gap. Plotted as
/// magnitudes (absolute values).
#[derive(Debug, Clone, Default)]
pub struct ErrorSeries {
    /// Legend label.
    pub label: String,
    /// Position error in metres at each `t`.
    pub position_m: Vec<Option<f64>>,
    /// Heading error in degrees at each `t`.
    pub heading_deg: Vec<Option<f64>>,
}

/// A scenario event drawn as a vertical line across both panels.
#[derive(Debug, Clone, Default)]
pub struct EventMarker {
    /// Time of the event in seconds.
    pub t: f64,
    /// Kind, which picks the colour: `kidnap`, `door` or `person`.
    pub kind: String,
    /// Short label written above the line (the kind if empty).
    pub text: String,
}

/// Draws `chart` on `area`.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ErrorPlot,
) -> Result<(), ChartError> {
    let mut entries: Vec<LegendEntry> = chart
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| {
            LegendEntry::new(
                s.label.clone(),
                palette::series_color(&chart.palette, &s.label, i),
                Swatch::Line,
            )
        })
        .collect();
    if !chart.series.is_empty() {
        entries.push(LegendEntry::new(
            "localized",
            palette::BAND_EDGE,
            Swatch::Band,
        ));
    }
    let kinds = palette::labels_in_order(chart.markers.iter().map(|m| m.kind.as_str()));
    for k in &kinds {
        entries.push(LegendEntry::new(
            k.clone(),
            palette::marker_color(k),
            Swatch::Dashed,
        ));
    }
    let plot = layout::header(area, &chart.title, &entries)?;
    let Some((t0, t1)) = axis::finite_range(
        chart
            .t
            .iter()
            .copied()
            .chain(chart.markers.iter().map(|m| m.t)),
    ) else {
        return layout::no_data(&plot, "no data");
    };
    let (t0, t1) = if t1 > t0 {
        (t0, t1)
    } else {
        (t0 - 0.5, t1 + 0.5)
    };

    let strip_h = if chart.markers.is_empty() {
        0
    } else {
        layout::strip_height(MARKER_ROWS)
    };
    let (strip, panels) = plot.split_vertically(strip_h);
    let (_, ph) = panels.dim_in_pixel();
    let top_h = ((ph as i32 - X_LABEL_AREA) / 2).max(1);
    let (top, bottom) = panels.split_vertically(top_h);
    let marker_x = draw_panel(&top, chart, false, (t0, t1))?;
    draw_panel(&bottom, chart, true, (t0, t1))?;

    let labels: Vec<StripLabel> = marker_x
        .into_iter()
        .zip(&chart.markers)
        .filter(|(_, m)| m.t.is_finite())
        .map(|(x, m)| StripLabel {
            x,
            text: if m.text.trim().is_empty() {
                m.kind.clone()
            } else {
                m.text.clone()
            },
            color: palette::marker_color(&m.kind),
        })
        .collect();
    layout::label_strip(&strip, &labels, MARKER_ROWS)
}

/// The long axis description where it fits in `height` pixels, else the short one fitted.
fn axis_description(long: &str, short: &str, height: u32) -> String {
    if font::text_width(long, AXIS_DESC_SIZE) <= height {
        long.to_string()
    } else {
        font::fit_text(short, AXIS_DESC_SIZE, height)
    }
}

/// Draws the position (or, with `heading`, the heading) panel; returns the
/// backend x pixel of each marker. Only the heading panel shows the time axis.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ErrorPlot,
    heading: bool,
    (t0, t1): (f64, f64),
) -> Result<Vec<i32>, ChartError> {
    let (long, short, unit, thr) = if heading {
        (
            "heading error [°]",
            "heading [°]",
            "°",
            chart.max_heading_error_deg,
        )
    } else {
        (
            "position error [m]",
            "position [m]",
            "m",
            chart.max_position_error_m,
        )
    };
    // The rotated axis description must fit the panel's height.
    let plot_h = area
        .dim_in_pixel()
        .1
        .saturating_sub(if heading { 50 } else { 12 });
    let y_desc = axis_description(long, short, plot_h);
    let show_x = heading;
    let values = panel_values(chart, heading);
    let all = values.iter().flat_map(|v| v.iter().flatten().copied());
    let y_max = axis::y_limit(all, thr);
    let (x_keys, x_step) = axis::nice_ticks(t0, t1, 10);
    let (y_keys, y_step) = axis::nice_ticks(0.0, y_max, 4);
    let mut cc = ChartBuilder::on(area)
        .margin_left(MARGIN)
        .margin_right(MARGIN * 2)
        .margin_top(if show_x { 10 } else { 6 })
        .margin_bottom(if show_x { MARGIN / 2 } else { 6 })
        .x_label_area_size(if show_x { X_LABEL_AREA - MARGIN / 2 } else { 0 })
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(
            TickAxis::new(t0, t1, x_keys),
            TickAxis::new(0.0, y_max, y_keys),
        )?;
    let x_fmt = |x: &f64| {
        if show_x {
            axis::format_tick(*x, x_step)
        } else {
            String::new()
        }
    };
    let y_fmt = |y: &f64| axis::format_tick(*y, y_step);
    let mut mesh = cc.configure_mesh();
    mesh.bold_line_style(palette::GRID)
        .axis_style(palette::AXIS)
        .label_style(font::style(TICK_SIZE, TEXT_COLOR))
        .axis_desc_style(font::style(AXIS_DESC_SIZE, TEXT_COLOR))
        .y_desc(y_desc.as_str())
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt);
    if show_x {
        mesh.x_desc("time [s]");
    } else {
        mesh.set_tick_mark_size(LabelAreaPosition::Bottom, 0);
    }
    mesh.draw()?;

    let pa = cc.plotting_area();
    draw_band_and_clip_note(pa, &values, thr, unit, y_max, (t0, t1))?;
    let marker_x = chart
        .markers
        .iter()
        .map(|m| cc.backend_coord(&(m.t, 0.0)).0)
        .collect();
    draw_markers(pa, chart, y_max)?;
    draw_series(pa, chart, &values, y_max)?;
    Ok(marker_x)
}

/// The localized criterion's band up to `thr` with its label, and a note when values above
/// `y_max` are drawn at the top edge.
fn draw_band_and_clip_note<DB: DrawingBackend>(
    pa: &DrawingArea<DB, Cartesian2d<TickAxis, TickAxis>>,
    values: &[&[Option<f64>]],
    thr: f64,
    unit: &str,
    y_max: f64,
    (t0, t1): (f64, f64),
) -> Result<(), ChartError> {
    if thr.is_finite() && thr > 0.0 {
        let band_top = thr.min(y_max);
        let edge = palette::BAND_EDGE;
        pa.draw(&Rectangle::new(
            [(t0, 0.0), (t1, band_top)],
            palette::band_fill().filled(),
        ))?;
        pa.draw(&PathElement::new(
            vec![(t0, band_top), (t1, band_top)],
            edge.mix(0.7),
        ))?;
        let label = format!("≤ {}", axis::format_quantity(thr, unit));
        let style = font::style(SMALL_SIZE, edge).pos(Pos::new(HPos::Right, VPos::Bottom));
        pa.draw(&Text::new(label, (t1, band_top), style))?;
    }
    let clipped = values
        .iter()
        .flat_map(|v| v.iter().flatten())
        .any(|v| v.is_finite() && v.abs() > y_max);
    if clipped {
        let note = format!(
            "values above {} drawn at the top edge",
            axis::format_quantity(y_max, unit)
        );
        let style = font::style(SMALL_SIZE, palette::MUTED).pos(Pos::new(HPos::Left, VPos::Top));
        pa.draw(&(EmptyElement::at((t0, y_max)) + Text::new(note, (6, 4), style)))?;
    }
    Ok(())
}

/// A dashed vertical line at each marker (kidnaps, doors, people) with a finite time.
fn draw_markers<DB: DrawingBackend>(
    pa: &DrawingArea<DB, Cartesian2d<TickAxis, TickAxis>>,
    chart: &ErrorPlot,
    y_max: f64,
) -> Result<(), ChartError> {
    for m in chart.markers.iter().filter(|m| m.t.is_finite()) {
        let style = palette::marker_color(&m.kind).stroke_width(1);
        pa.draw(&DashedPathElement::new(
            vec![(m.t, 0.0), (m.t, y_max)],
            6,
            4,
            style,
        ))?;
    }
    Ok(())
}

/// Each series' heading or position errors.
fn panel_values(chart: &ErrorPlot, heading: bool) -> Vec<&[Option<f64>]> {
    chart
        .series
        .iter()
        .map(|s| {
            if heading {
                &s.heading_deg
            } else {
                &s.position_m
            }
        })
        .map(Vec::as_slice)
        .collect()
}

/// Each series as lines through its runs of values (a lone value as a dot).
fn draw_series<DB: DrawingBackend>(
    pa: &DrawingArea<DB, Cartesian2d<TickAxis, TickAxis>>,
    chart: &ErrorPlot,
    values: &[&[Option<f64>]],
    y_max: f64,
) -> Result<(), ChartError> {
    for (i, series) in values.iter().enumerate() {
        let label = chart.series.get(i).map_or("", |s| s.label.as_str());
        let color = palette::series_color(&chart.palette, label, i);
        for run in axis::segments(&chart.t, series, y_max) {
            if let [single] = run.as_slice() {
                pa.draw(&Circle::new(*single, 2, color.filled()))?;
            } else {
                pa.draw(&PathElement::new(run, color.stroke_width(2)))?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::backend::{Chart, render_svg};
    use super::*;

    #[test]
    fn degenerate_error_plots_render() {
        let all_none = ErrorSeries {
            label: "none".into(),
            position_m: vec![None; 3],
            heading_deg: vec![None; 3],
        };
        let charts = [
            ErrorPlot::default(),
            ErrorPlot {
                palette: Vec::new(),
                t: vec![0.0, 1.0, 2.0],
                series: vec![all_none],
                max_position_error_m: f64::NAN,
                ..ErrorPlot::default()
            },
            ErrorPlot {
                palette: Vec::new(),
                t: vec![5.0],
                series: vec![ErrorSeries {
                    label: "one".into(),
                    position_m: vec![Some(0.2)],
                    heading_deg: vec![],
                }],
                markers: vec![EventMarker {
                    t: 5.0,
                    kind: "door".into(),
                    text: String::new(),
                }],
                max_position_error_m: 0.5,
                max_heading_error_deg: 10.0,
                ..ErrorPlot::default()
            },
        ];
        for c in charts {
            let svg = render_svg(&Chart::Error(c), 400, 300).expect("render");
            assert_eq!(svg.matches("@font-face").count(), 1);
        }
    }
}
