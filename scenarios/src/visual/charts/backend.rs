//! Rendering charts to SVG strings, PNG files and RGB buffers, and the
//! error type.
//!
//! An SVG from [`render_svg`] is self-contained: it carries the font as an
//! `@font-face` in a `<defs>` right after the `<svg>` tag. An HTML report
//! that inlines many charts should instead put [`super::font::svg_font_face`]
//! in its `<head>` once and inline [`render_svg_body`] (or
//! [`super::svg::svg_body`] of a full SVG) for each chart.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::bars::{self, SuccessBars};
use super::cost::{self, CostPlot};
use super::error_plot::{self, ErrorPlot};
use super::font;
use super::survival::{self, SurvivalPlot};
use super::svg::embed_font_face;
use super::text::TextBackend;

/// Largest accepted width or height in pixels.
pub const MAX_SIDE: u32 = 8_192;

/// Why a chart could not be rendered.
#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    /// Plotters failed to draw or to write the image (message of its error).
    #[error("chart drawing failed: {0}")]
    Drawing(String),
    /// The bundled font could not be registered with plotters.
    #[error("chart font unavailable: {0}")]
    Font(String),
    /// The requested image size is zero or larger than [`MAX_SIDE`].
    #[error("invalid chart size {width}x{height}")]
    InvalidSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
    },
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for ChartError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        ChartError::Drawing(e.to_string())
    }
}

/// Any of the charts this module draws.
#[derive(Debug, Clone)]
pub enum Chart {
    /// Grouped success-rate bars with Wilson intervals.
    Bars(SuccessBars),
    /// Kaplan-Meier curves of time to recovery.
    Survival(SurvivalPlot),
    /// Position and heading error over time.
    Error(ErrorPlot),
    /// Box plots of update cost.
    Cost(CostPlot),
}

impl Chart {
    /// The chart's title.
    pub fn title(&self) -> &str {
        match self {
            Chart::Bars(c) => &c.title,
            Chart::Survival(c) => &c.title,
            Chart::Error(c) => &c.title,
            Chart::Cost(c) => &c.title,
        }
    }

    /// Draws the chart onto any plotters drawing area (which it does not
    /// clear: fill it first if needed). Wrap the backend in
    /// [`TextBackend`] for correct text layout, as the render functions do.
    pub fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), ChartError> {
        ensure_font()?;
        match self {
            Chart::Bars(c) => bars::draw(area, c),
            Chart::Survival(c) => survival::draw(area, c),
            Chart::Error(c) => error_plot::draw(area, c),
            Chart::Cost(c) => cost::draw(area, c),
        }
    }
}

/// Registers the bundled font, failing if plotters rejected it.
pub fn ensure_font() -> Result<(), ChartError> {
    font::register();
    if font::is_registered() {
        Ok(())
    } else {
        Err(ChartError::Font(format!(
            "plotters rejected the bundled font {}",
            font::FONT_FAMILY
        )))
    }
}

fn check_size(width: u32, height: u32) -> Result<(), ChartError> {
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        Err(ChartError::InvalidSize { width, height })
    } else {
        Ok(())
    }
}

/// Renders `chart` as a self-contained SVG document of `w`×`h` pixels with
/// the font embedded.
pub fn render_svg(chart: &Chart, w: u32, h: u32) -> Result<String, ChartError> {
    Ok(embed_font_face(&render_svg_body(chart, w, h)?))
}

/// Renders `chart` as an SVG document without the embedded font, for pages
/// that carry [`super::font::svg_font_face`] once themselves.
pub fn render_svg_body(chart: &Chart, w: u32, h: u32) -> Result<String, ChartError> {
    check_size(w, h)?;
    ensure_font()?;
    let mut out = String::new();
    {
        let root =
            TextBackend::vector(SVGBackend::with_string(&mut out, (w, h))).into_drawing_area();
        root.fill(&WHITE)?;
        chart.draw(&root)?;
        root.present()?;
    }
    Ok(out)
}

/// Renders `chart` as a `w`×`h` PNG file at `path`, text rasterised from
/// the bundled font by [`TextBackend`].
pub fn render_png(chart: &Chart, w: u32, h: u32, path: &Path) -> Result<(), ChartError> {
    check_size(w, h)?;
    ensure_font()?;
    let root = TextBackend::raster(BitMapBackend::new(path, (w, h))).into_drawing_area();
    root.fill(&WHITE)?;
    chart.draw(&root)?;
    root.present()?;
    Ok(())
}

/// Renders `chart` into a `w`×`h` RGB8 pixel buffer (row-major, 3 bytes a
/// pixel), e.g. to encode it in memory.
pub fn render_rgb(chart: &Chart, w: u32, h: u32) -> Result<Vec<u8>, ChartError> {
    check_size(w, h)?;
    ensure_font()?;
    let mut buf = vec![0u8; w as usize * h as usize * 3];
    {
        let root =
            TextBackend::raster(BitMapBackend::with_buffer(&mut buf, (w, h))).into_drawing_area();
        root.fill(&WHITE)?;
        chart.draw(&root)?;
        root.present()?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::super::bars::{Bar, BarGroup};
    use super::super::error_plot::{ErrorSeries, EventMarker};
    use super::super::survival::SurvivalCurve;
    use super::super::svg::svg_texts;
    use super::*;

    fn sample_charts() -> Vec<Chart> {
        vec![
            Chart::Bars(SuccessBars {
                palette: Vec::new(),
                title: "bars".into(),
                groups: vec![BarGroup {
                    label: "corridor".into(),
                    bars: vec![Bar {
                        label: "amcl".into(),
                        rate: 0.8,
                        lo: 0.6,
                        hi: 0.9,
                        n: 20,
                    }],
                }],
            }),
            Chart::Survival(SurvivalPlot {
                palette: Vec::new(),
                title: "km".into(),
                x_label: "t [s]".into(),
                curves: vec![SurvivalCurve {
                    label: "amcl".into(),
                    samples: vec![(1.0, true), (2.0, false)],
                }],
            }),
            Chart::Error(ErrorPlot {
                palette: Vec::new(),
                title: "err".into(),
                t: vec![0.0, 1.0, 2.0],
                series: vec![ErrorSeries {
                    label: "amcl".into(),
                    position_m: vec![Some(0.1), None, Some(40.0)],
                    heading_deg: vec![Some(1.0), Some(f64::NAN), Some(2.0)],
                }],
                markers: vec![EventMarker {
                    t: 1.0,
                    kind: "kidnap".into(),
                    text: "kidnap".into(),
                }],
                max_position_error_m: 0.5,
                max_heading_error_deg: 10.0,
            }),
            Chart::Cost(CostPlot {
                palette: Vec::new(),
                title: "cost".into(),
                rows: vec![cost::CostRow {
                    label: "amcl".into(),
                    ms: vec![1.0, 2.0, 500.0],
                }],
            }),
        ]
    }

    #[test]
    fn svg_is_self_contained_and_uses_only_the_bundled_font() {
        for chart in sample_charts() {
            let svg = render_svg(&chart, 480, 320).expect("render");
            assert_eq!(svg.matches("@font-face").count(), 1);
            assert!(svg_texts(&svg).iter().any(|t| t == chart.title()));
            let families: Vec<&str> = svg.split("font-family=\"").skip(1).collect();
            assert!(!families.is_empty());
            assert!(families.iter().all(|f| f.starts_with("LocbenchSans\"")));
            let body = render_svg_body(&chart, 480, 320).expect("render");
            assert!(!body.contains("@font-face"));
            assert_eq!(embed_font_face(&body), svg);
        }
    }

    #[test]
    fn png_renders_non_blank_image() {
        let dir = std::env::temp_dir().join(format!("locbench-charts-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        for (i, chart) in sample_charts().iter().enumerate() {
            let path = dir.join(format!("chart{i}.png"));
            render_png(chart, 320, 240, &path).expect("render");
            let file = std::io::BufReader::new(std::fs::File::open(&path).expect("open"));
            let mut reader = png::Decoder::new(file).read_info().expect("png header");
            let mut buf = vec![0; reader.output_buffer_size().expect("size")];
            let info = reader.next_frame(&mut buf).expect("png frame");
            assert_eq!((info.width, info.height), (320, 240));
            let pixels = &buf[..info.buffer_size()];
            let non_white = pixels
                .chunks(3)
                .filter(|p| p.iter().any(|&c| c < 200))
                .count();
            // Text, axes and data: well over 1 % of the image is drawn.
            assert!(non_white > 320 * 240 / 100, "chart {i}: {non_white}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn tiny_images_do_not_panic() {
        for chart in sample_charts() {
            for (w, h) in [(1, 1), (24, 16), (120, 60)] {
                let _ = render_rgb(&chart, w, h);
                let _ = render_svg(&chart, w, h);
            }
        }
    }

    #[test]
    fn rgb_buffer_matches_size() {
        let chart = Chart::Cost(CostPlot::default());
        let buf = render_rgb(&chart, 50, 40).expect("render");
        assert_eq!(buf.len(), 50 * 40 * 3);
    }

    #[test]
    fn invalid_sizes_are_errors() {
        let chart = Chart::Cost(CostPlot {
            palette: Vec::new(),
            title: "x".into(),
            rows: vec![],
        });
        assert!(matches!(
            render_svg(&chart, 0, 10),
            Err(ChartError::InvalidSize { .. })
        ));
        assert!(render_rgb(&chart, 10, MAX_SIDE + 1).is_err());
    }
}
