//! Grouped success-rate bars: one group per scenario, one bar per localizer,
//! with the Wilson interval drawn as an error whisker.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{self, TickAxis};
use super::backend::ChartError;
use super::font::{self, AXIS_DESC_SIZE, SMALL_SIZE, TEXT_COLOR, TICK_SIZE};
use super::layout::{self, LegendEntry, MARGIN, Swatch};
use super::palette;

/// Top of the y axis: a little above 1 so whiskers and counts at 100 % fit.
const Y_MAX: f64 = 1.1;

/// A grouped bar chart of success rates in [0, 1].
#[derive(Debug, Clone, Default)]
pub struct SuccessBars {
    /// Chart title.
    pub title: String,
    /// Labels in the order that fixes their colours (e.g. every localizer of a report), so
    /// that a label has one colour in every chart; a label not in it (or an empty list)
    /// takes the colour of its position in this chart.
    pub palette: Vec<String>,
    /// One group per scenario, drawn left to right.
    pub groups: Vec<BarGroup>,
}

/// The bars of one scenario.
#[derive(Debug, Clone, Default)]
pub struct BarGroup {
    /// Scenario name, shown under the group.
    pub label: String,
    /// One bar per localizer.
    pub bars: Vec<Bar>,
}

/// One localizer's success rate in one scenario.
#[derive(Debug, Clone, Default)]
pub struct Bar {
    /// Localizer name; fixes the bar's colour and legend entry.
    pub label: String,
    /// Success rate in [0, 1]; a NaN rate skips the bar.
    pub rate: f64,
    /// Lower end of the (Wilson) interval.
    pub lo: f64,
    /// Upper end of the (Wilson) interval.
    pub hi: f64,
    /// Number of runs behind the rate, printed above the bar when it fits.
    pub n: u32,
}

/// Draws `chart` on `area`. Colours follow the order in which localizer
/// labels first appear across the groups.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &SuccessBars,
) -> Result<(), ChartError> {
    let labels = palette::labels_in_order(
        chart
            .groups
            .iter()
            .flat_map(|g| g.bars.iter().map(|b| b.label.as_str())),
    );
    let entries: Vec<LegendEntry> = labels
        .iter()
        .enumerate()
        .map(|(i, l)| {
            LegendEntry::new(
                l.clone(),
                palette::series_color(&chart.palette, l, i),
                Swatch::Box,
            )
        })
        .collect();
    let plot = layout::header(area, &chart.title, &entries)?;
    if chart.groups.is_empty() {
        return layout::no_data(&plot, "no data");
    }

    let n = chart.groups.len();
    let x_keys: Vec<f64> = (0..n).map(|g| g as f64 + 0.5).collect();
    let y_keys: Vec<f64> = (0..=5).map(|k| f64::from(k) * 0.2).collect();
    let mut cc = ChartBuilder::on(&plot)
        .margin_left(MARGIN)
        .margin_right(MARGIN * 2)
        .margin_top(8)
        .margin_bottom(MARGIN / 2)
        .x_label_area_size(30)
        .y_label_area_size(62)
        .build_cartesian_2d(
            TickAxis::new(0.0, n as f64, x_keys),
            TickAxis::new(0.0, Y_MAX, y_keys),
        )?;

    let (plot_w, _) = cc.plotting_area().dim_in_pixel();
    let group_px = f64::from(plot_w) / n as f64;
    let group_labels: Vec<String> = chart
        .groups
        .iter()
        .map(|g| font::fit_text(&g.label, TICK_SIZE, (group_px as u32).saturating_sub(8)))
        .collect();
    let x_fmt = |x: &f64| {
        let g = x.floor();
        if g >= 0.0 {
            group_labels.get(g as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    };
    let y_fmt = |y: &f64| axis::format_tick(*y, 0.2);
    cc.configure_mesh()
        .disable_x_mesh()
        .bold_line_style(palette::GRID)
        .axis_style(palette::AXIS)
        .label_style(font::style(TICK_SIZE, TEXT_COLOR))
        .axis_desc_style(font::style(AXIS_DESC_SIZE, TEXT_COLOR))
        .y_desc("success rate")
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .draw()?;

    let pa = cc.plotting_area();
    for (g, group) in chart.groups.iter().enumerate() {
        draw_group(pa, chart, &labels, g, group, group_px)?;
    }
    Ok(())
}

/// The bars of group `g` (one per localizer, in label order) with their Wilson intervals and
/// run counts where they fit, or "no data".
fn draw_group<DB: DrawingBackend>(
    pa: &DrawingArea<DB, Cartesian2d<TickAxis, TickAxis>>,
    chart: &SuccessBars,
    labels: &[String],
    g: usize,
    group: &BarGroup,
    group_px: f64,
) -> Result<(), ChartError> {
    let mut bars: Vec<(usize, &Bar)> = group
        .bars
        .iter()
        .filter(|b| b.rate.is_finite())
        .map(|b| {
            let i = labels.iter().position(|l| *l == b.label).unwrap_or(0);
            (i, b)
        })
        .collect();
    bars.sort_by_key(|(i, _)| *i);
    if bars.is_empty() {
        let style =
            font::style(SMALL_SIZE, palette::MUTED).pos(Pos::new(HPos::Center, VPos::Bottom));
        pa.draw(&Text::new("no data", (g as f64 + 0.5, 0.03), style))?;
        return Ok(());
    }
    let slot = 0.8 / bars.len() as f64;
    let bar_px = (slot * 0.88 * group_px) as u32;
    for (j, (ci, bar)) in bars.iter().enumerate() {
        let color = palette::series_color(&chart.palette, &bar.label, *ci);
        let x0 = g as f64 + 0.1 + j as f64 * slot + slot * 0.06;
        let x1 = x0 + slot * 0.88;
        let xc = (x0 + x1) / 2.0;
        let rate = bar.rate.clamp(0.0, 1.0);
        pa.draw(&Rectangle::new([(x0, 0.0), (x1, rate)], color.filled()))?;
        let mut top = rate;
        if bar.lo.is_finite() && bar.hi.is_finite() {
            let lo = bar.lo.clamp(0.0, 1.0).min(bar.hi.clamp(0.0, 1.0));
            let hi = bar.hi.clamp(0.0, 1.0).max(lo);
            let cap = slot * 0.18;
            let ink = palette::INK.stroke_width(2);
            pa.draw(&PathElement::new(vec![(xc, lo), (xc, hi)], ink))?;
            pa.draw(&PathElement::new(vec![(xc - cap, lo), (xc + cap, lo)], ink))?;
            pa.draw(&PathElement::new(vec![(xc - cap, hi), (xc + cap, hi)], ink))?;
            top = top.max(hi);
        }
        let count = format!("n={}", bar.n);
        if font::text_width(&count, SMALL_SIZE) <= bar_px + 4 {
            let style =
                font::style(SMALL_SIZE, palette::MUTED).pos(Pos::new(HPos::Center, VPos::Bottom));
            pa.draw(&Text::new(count, (xc, top + 0.015), style))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::backend::{Chart, render_svg};
    use super::super::svg::svg_texts;
    use super::*;

    fn bar(label: &str, rate: f64, n: u32) -> Bar {
        Bar {
            label: label.into(),
            rate,
            lo: rate - 0.1,
            hi: rate + 0.1,
            n,
        }
    }

    #[test]
    fn svg_has_title_legend_and_one_font_face() {
        let chart = Chart::Bars(SuccessBars {
            palette: Vec::new(),
            title: "Success by scenario".into(),
            groups: vec![
                BarGroup {
                    label: "corridor".into(),
                    bars: vec![bar("amcl", 0.9, 20), bar("emcl", 0.7, 20)],
                },
                BarGroup {
                    label: "kidnap".into(),
                    bars: vec![bar("emcl", 0.4, 20), bar("mrpt", f64::NAN, 0)],
                },
            ],
        });
        let svg = render_svg(&chart, 640, 400).expect("render");
        assert!(svg.contains("Success by scenario"));
        let texts = svg_texts(&svg);
        for label in ["amcl", "emcl", "mrpt", "corridor", "kidnap", "success rate"] {
            assert!(
                texts.iter().any(|t| t == label),
                "missing {label}: {texts:?}"
            );
        }
        assert_eq!(svg.matches("@font-face").count(), 1);
        assert!(
            !svg.contains("sans-serif"),
            "every text uses the bundled font"
        );
    }

    #[test]
    fn degenerate_bars_render() {
        for groups in [
            vec![],
            vec![BarGroup::default()],
            vec![BarGroup {
                label: String::new(),
                bars: vec![bar("a", f64::NAN, 0), bar("b", 2.0, 1)],
            }],
        ] {
            let chart = Chart::Bars(SuccessBars {
                palette: Vec::new(),
                title: String::new(),
                groups,
            });
            assert!(render_svg(&chart, 300, 200).is_ok());
        }
    }
}
