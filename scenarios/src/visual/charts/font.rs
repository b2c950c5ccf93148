//! The bundled chart font: a subset of DejaVu Sans, registered with plotters'
//! `ab_glyph` font table (plotters needs it for every text style; no system
//! font is ever looked up), rasterised for PNG by `super::text`, and embedded
//! as an `@font-face` so SVG output renders the same everywhere.
//!
//! Plotters resolves a font family when a `FontDesc` is *created*, so
//! [`register`] must run before any text style is built; the render functions
//! in `super::backend` do that, and so does [`style`].

use std::sync::Once;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

use base64::Engine as _;
use plotters::style::{FontDesc, FontFamily, FontStyle, RGBColor, TextStyle};

/// The family name charts use for all text (in plotters and in SVG `font-family`).
pub const FONT_FAMILY: &str = "LocbenchSans";

/// The bundled TTF: DejaVu Sans subset to ASCII plus a few symbols
/// (° ± × µ – — ≤ ≥ − …). Licence in `assets/DejaVuSans-LICENSE.txt`.
pub static FONT_TTF: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/DejaVuSans-subset.ttf"
));

/// Font size of chart titles, in plotters units: the em is `size / 1.24` px.
pub const TITLE_SIZE: f64 = 22.0;
/// Font size of legend entries.
pub const LEGEND_SIZE: f64 = 16.0;
/// Font size of axis descriptions (`"success rate"`, `"time [s]"`).
pub const AXIS_DESC_SIZE: f64 = 16.0;
/// Font size of tick labels.
pub const TICK_SIZE: f64 = 15.0;
/// Font size of small annotations (sample counts, marker labels).
pub const SMALL_SIZE: f64 = 13.0;

/// Colour of ordinary chart text.
pub const TEXT_COLOR: RGBColor = RGBColor(33, 33, 33);

static REGISTER: Once = Once::new();
static REGISTERED: AtomicBool = AtomicBool::new(false);

/// Registers [`FONT_TTF`] with plotters under [`FONT_FAMILY`] (normal style;
/// plotters falls back to it for bold/italic). Runs once per process; later
/// calls are free. Check [`is_registered`] to see whether it succeeded.
pub fn register() {
    REGISTER.call_once(|| {
        let ok = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_TTF).is_ok();
        REGISTERED.store(ok, Ordering::Release);
    });
}

/// Whether [`register`] has run and plotters accepted the bundled font.
pub fn is_registered() -> bool {
    REGISTERED.load(Ordering::Acquire)
}

/// `<style>` element with an `@font-face` rule that carries the bundled font
/// as a base64 data URL, for SVG documents or an HTML page that inlines SVGs.
pub fn svg_font_face() -> String {
    static FACE: OnceLock<String> = OnceLock::new();
    FACE.get_or_init(|| {
        let b64 = base64::engine::general_purpose::STANDARD.encode(FONT_TTF);
        format!(
            "<style>@font-face{{font-family:\"{FONT_FAMILY}\";\
             src:url(data:font/ttf;base64,{b64}) format(\"truetype\");}}</style>"
        )
    })
    .clone()
}

/// The chart font at `size` (plotters units), registering it first if needed.
pub fn font(size: f64) -> FontDesc<'static> {
    register();
    FontDesc::new(FontFamily::Name(FONT_FAMILY), size, FontStyle::Normal)
}

/// A text style in the chart font with the given size and colour.
pub fn style(size: f64, color: RGBColor) -> TextStyle<'static> {
    font(size).color(&color)
}

/// Width in whole pixels of `text` set in the chart font at `size`, as
/// `super::text::TextBackend` lays it out.
pub fn text_width(text: &str, size: f64) -> u32 {
    super::text::measure(text, size).ceil() as u32
}

/// `text` shortened with a trailing `…` so it is at most `max_px` wide at
/// `size`; returned unchanged when it fits, empty when not even `…` fits.
pub fn fit_text(text: &str, size: f64, max_px: u32) -> String {
    if text_width(text, size) <= max_px {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    // Binary search the longest prefix that fits with the ellipsis.
    let (mut lo, mut hi) = (0usize, chars.len());
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        let candidate: String = chars[..mid].iter().collect::<String>() + "…";
        if text_width(&candidate, size) <= max_px {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    let prefix: String = chars[..lo].iter().collect();
    let candidate = format!("{}…", prefix.trim_end());
    if text_width(&candidate, size) <= max_px {
        candidate
    } else {
        String::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_font_registers() {
        register();
        assert!(is_registered());
        assert!(text_width("success rate", 14.0) > 40);
    }

    #[test]
    fn font_face_is_a_data_url() {
        let face = svg_font_face();
        assert!(face.starts_with("<style>@font-face{font-family:\"LocbenchSans\""));
        assert!(face.contains("data:font/ttf;base64,AAEAAA"));
        assert!(face.ends_with("</style>"));
    }

    #[test]
    fn fit_text_truncates_with_ellipsis() {
        assert_eq!(fit_text("short", 12.0, 1000), "short");
        let long = "a very long scenario name that cannot fit";
        let fitted = fit_text(long, 12.0, 80);
        assert!(fitted.ends_with('…'), "{fitted}");
        assert!(text_width(&fitted, 12.0) <= 80);
        assert_eq!(fit_text(long, 12.0, 1), "");
    }
}
