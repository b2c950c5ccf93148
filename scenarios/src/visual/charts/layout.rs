//! Shared chart layout: the title and legend header, a strip of labels
//! above a plot, and the "no data" notice.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::backend::ChartError;
use super::font::{self, LEGEND_SIZE, SMALL_SIZE, TEXT_COLOR, TITLE_SIZE};
use super::palette;

/// Outer margin in pixels around every chart.
pub const MARGIN: i32 = 12;
const LEGEND_ROW: i32 = 22;
const SWATCH_W: i32 = 20;

/// How a legend entry's sample is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Swatch {
    /// A filled square (bars, boxes).
    Box,
    /// A solid line (curves, series).
    Line,
    /// A dashed line (event markers).
    Dashed,
    /// A translucent band with its edge line (the "localized" band).
    Band,
}

/// One entry of a chart legend.
#[derive(Debug, Clone)]
pub struct LegendEntry {
    /// Text shown next to the swatch.
    pub label: String,
    /// Swatch colour.
    pub color: RGBColor,
    /// Swatch shape.
    pub swatch: Swatch,
}

impl LegendEntry {
    /// Entry with the given label, colour and swatch.
    pub fn new(label: impl Into<String>, color: RGBColor, swatch: Swatch) -> Self {
        Self {
            label: label.into(),
            color,
            swatch,
        }
    }
}

/// Draws `title` centred at the top and `entries` as centred, wrapping rows
/// below it; returns the area left for the plot.
pub fn header<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    entries: &[LegendEntry],
) -> Result<DrawingArea<DB, Shift>, ChartError> {
    let (w, _) = area.dim_in_pixel();
    let inner = (w as i32 - 2 * MARGIN).max(1) as u32;
    let mut y = MARGIN / 2;
    if !title.trim().is_empty() {
        let text = font::fit_text(title.trim(), TITLE_SIZE, inner);
        let style = font::style(TITLE_SIZE, TEXT_COLOR).pos(Pos::new(HPos::Center, VPos::Top));
        area.draw(&Text::new(text, (w as i32 / 2, y + 4), style))?;
        y += TITLE_SIZE as i32 + 10;
    }
    for row in legend_rows(entries, inner) {
        let row_w: i32 = row.iter().map(|(_, ew)| *ew).sum();
        let mut x = (w as i32 - row_w) / 2;
        let yc = y + LEGEND_ROW / 2;
        for (entry, ew) in row {
            draw_swatch(area, entry, x, yc)?;
            let label_max = (ew - SWATCH_W - 24).max(0) as u32;
            let label = font::fit_text(&entry.label, LEGEND_SIZE, label_max);
            let style =
                font::style(LEGEND_SIZE, TEXT_COLOR).pos(Pos::new(HPos::Left, VPos::Center));
            area.draw(&Text::new(label, (x + SWATCH_W + 6, yc), style))?;
            x += ew;
        }
        y += LEGEND_ROW;
    }
    Ok(area.split_vertically(y + 4).1)
}

/// Groups legend entries into rows no wider than `max_w`, with the pixel
/// width each entry takes (swatch, gap, label, spacing).
fn legend_rows(entries: &[LegendEntry], max_w: u32) -> Vec<Vec<(&LegendEntry, i32)>> {
    let max_w = max_w as i32;
    let mut rows: Vec<Vec<(&LegendEntry, i32)>> = Vec::new();
    let mut row_w = 0;
    for e in entries {
        let ew = (SWATCH_W + 6 + font::text_width(&e.label, LEGEND_SIZE) as i32 + 18).min(max_w);
        match rows.last_mut() {
            Some(row) if row_w + ew <= max_w => {
                row.push((e, ew));
                row_w += ew;
            }
            _ => {
                rows.push(vec![(e, ew)]);
                row_w = ew;
            }
        }
    }
    rows
}

fn draw_swatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entry: &LegendEntry,
    x: i32,
    yc: i32,
) -> Result<(), ChartError> {
    let c = entry.color;
    match entry.swatch {
        Swatch::Box => {
            area.draw(&Rectangle::new(
                [(x + 4, yc - 6), (x + 16, yc + 6)],
                c.filled(),
            ))?;
        }
        Swatch::Line => {
            area.draw(&PathElement::new(
                vec![(x, yc), (x + SWATCH_W, yc)],
                c.stroke_width(3),
            ))?;
        }
        Swatch::Dashed => {
            area.draw(&DashedPathElement::new(
                vec![(x, yc), (x + SWATCH_W, yc)],
                5,
                3,
                c.stroke_width(2),
            ))?;
        }
        Swatch::Band => {
            area.draw(&Rectangle::new(
                [(x, yc - 6), (x + SWATCH_W, yc + 6)],
                palette::band_fill().filled(),
            ))?;
            area.draw(&PathElement::new(
                vec![(x, yc - 6), (x + SWATCH_W, yc - 6)],
                c,
            ))?;
        }
    }
    Ok(())
}

/// Writes `message` centred in `area` in muted grey (charts with no data).
pub fn no_data<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    message: &str,
) -> Result<(), ChartError> {
    let (w, h) = area.dim_in_pixel();
    let style = font::style(LEGEND_SIZE, palette::MUTED).pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        message.to_string(),
        (w as i32 / 2, h as i32 / 2),
        style,
    ))?;
    Ok(())
}

/// A label for [`label_strip`]: backend x pixel, text and colour.
#[derive(Debug, Clone)]
pub struct StripLabel {
    /// Backend (absolute) x pixel the label points at.
    pub x: i32,
    /// Label text (shortened to fit if needed).
    pub text: String,
    /// Text and leader line colour.
    pub color: RGBColor,
}

/// Height in pixels of a [`label_strip`] with `rows` rows.
pub fn strip_height(rows: usize) -> i32 {
    rows as i32 * STRIP_ROW + 4
}

const STRIP_ROW: i32 = 15;

/// Writes `labels` into `strip` (an area as wide as the plot below it),
/// each in the first of `rows` rows where it does not overlap an earlier
/// label, with a leader line down to the strip's bottom edge. Labels that
/// find no free row are left out.
pub fn label_strip<DB: DrawingBackend>(
    strip: &DrawingArea<DB, Shift>,
    labels: &[StripLabel],
    rows: usize,
) -> Result<(), ChartError> {
    let base_x = strip.get_base_pixel().0;
    let (strip_w, strip_h) = strip.dim_in_pixel();
    let mut row_end = vec![i32::MIN; rows];
    let mut order: Vec<&StripLabel> = labels.iter().collect();
    order.sort_by_key(|l| l.x);
    for label in order {
        let x = label.x - base_x;
        let room = (strip_w as i32 - x - 4).clamp(0, 160) as u32;
        let text = font::fit_text(&label.text, SMALL_SIZE, room);
        let width = font::text_width(&text, SMALL_SIZE) as i32;
        let Some(row) = row_end.iter().position(|&end| x >= end + 6) else {
            continue;
        };
        row_end[row] = x + 4 + width;
        let y = row as i32 * STRIP_ROW + STRIP_ROW / 2 + 1;
        let style = font::style(SMALL_SIZE, label.color).pos(Pos::new(HPos::Left, VPos::Center));
        strip.draw(&Text::new(text, (x + 4, y), style))?;
        strip.draw(&PathElement::new(
            vec![(x, y - 5), (x, strip_h as i32)],
            label.color.stroke_width(1),
        ))?;
    }
    Ok(())
}
