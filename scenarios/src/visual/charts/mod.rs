//! Charts for locbench reports, drawn with plotters into SVG (self-contained,
//! font embedded) or PNG (text rasterised from the same bundled font), so
//! output looks the same on machines without any fonts installed.
//!
//! Every chart takes plain data. Build a [`Chart`] and call [`render_svg`] or
//! [`render_png`]; or draw it on any plotters area with [`Chart::draw`].

pub mod axis;
pub mod backend;
pub mod bars;
pub mod cost;
pub mod error_plot;
pub mod font;
pub mod layout;
pub mod palette;
pub mod survival;
pub mod svg;
pub mod text;

pub use backend::{Chart, ChartError, render_png, render_rgb, render_svg, render_svg_body};
pub use bars::{Bar, BarGroup, SuccessBars};
pub use cost::{BoxStats, CostPlot, CostRow, box_stats, percentile};
pub use error_plot::{ErrorPlot, ErrorSeries, EventMarker};
pub use font::{FONT_FAMILY, svg_font_face};
pub use palette::{color_for, color_for_label};
pub use survival::{SurvivalCurve, SurvivalPlot, kaplan_meier};
pub use svg::{embed_font_face, strip_font_face, svg_body};
pub use text::TextBackend;
