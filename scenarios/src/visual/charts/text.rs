//! Measuring and rasterising text in the bundled font, and [`TextBackend`],
//! a plotters backend wrapper that uses them.
//!
//! Plotters 0.3.7's own `ab_glyph` text path drops each glyph's left side
//! bearing and its sub-pixel pen position, which makes PNG letter spacing
//! visibly uneven ("amcl" renders like "am cl"); it also sizes text by the
//! font's ascent-to-descent height while its SVG backend writes
//! `font-size = size / 1.24` (an em), so PNG text came out ~7 % larger than
//! the same chart in a browser. Wrapping the backend fixes both: text of the
//! bundled family is measured with an em of `size / 1.24` px everywhere and,
//! on raster backends, drawn glyph by glyph at the correct positions, with
//! the same vertical anchoring as the SVG backend's `dy` attributes.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, GlyphId, PxScale, ScaleFont, point};
use plotters::prelude::DrawingBackend;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontFamily,
};

use super::font::{FONT_FAMILY, FONT_TTF};

/// Em size in pixels per plotters font size unit (what the SVG backend uses).
pub const EM_PER_SIZE: f64 = 1.0 / 1.24;
/// DejaVu Sans x-height in em (OS/2 sxHeight 1120 / 2048): browsers' `ex`.
const X_HEIGHT_EM: f64 = 1120.0 / 2048.0;

fn face() -> Option<&'static FontRef<'static>> {
    static FACE: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FACE.get_or_init(|| FontRef::try_from_slice(FONT_TTF).ok())
        .as_ref()
}

fn px_scale(font: &FontRef<'_>, size: f64) -> PxScale {
    let upem = font.units_per_em().unwrap_or(2048.0);
    PxScale::from((size * EM_PER_SIZE) as f32 * font.height_unscaled() / upem)
}

/// Advance width in pixels of `text` at plotters font `size`, with kerning.
/// A rough estimate if the bundled font could not be parsed.
pub fn measure(text: &str, size: f64) -> f64 {
    let Some(font) = face() else {
        return text.chars().count() as f64 * size * EM_PER_SIZE * 0.6;
    };
    let sf = font.as_scaled(px_scale(font, size));
    let mut width = 0.0f32;
    let mut prev: Option<GlyphId> = None;
    for c in text.chars() {
        let id = sf.glyph_id(c);
        if let Some(p) = prev {
            width += sf.kern(p, id);
        }
        width += sf.h_advance(id);
        prev = Some(id);
    }
    f64::from(width)
}

/// Rasterises `text` with the pen starting at `(x0, baseline)` (pixels, y
/// down), calling `put(x, y, coverage)` for every covered pixel.
pub fn rasterize(
    text: &str,
    size: f64,
    x0: f32,
    baseline: f32,
    mut put: impl FnMut(i32, i32, f32),
) {
    let Some(font) = face() else {
        return;
    };
    let scale = px_scale(font, size);
    let sf = font.as_scaled(scale);
    let mut pen = x0;
    let mut prev: Option<GlyphId> = None;
    for c in text.chars() {
        let id = sf.glyph_id(c);
        if let Some(p) = prev {
            pen += sf.kern(p, id);
        }
        let glyph = id.with_scale_and_position(scale, point(pen, baseline));
        if let Some(outline) = font.outline_glyph(glyph) {
            let b = outline.px_bounds();
            let (bx, by) = (b.min.x as i32, b.min.y as i32);
            outline.draw(|x, y, cov| put(bx + x as i32, by + y as i32, cov.min(1.0)));
        }
        pen += sf.h_advance(id);
        prev = Some(id);
    }
}

fn is_ours(family: FontFamily<'_>) -> bool {
    family.as_str() == FONT_FAMILY
}

/// A backend wrapper that measures (and, for raster backends, draws) text of
/// the bundled family itself; everything else passes through unchanged.
pub struct TextBackend<B> {
    inner: B,
    raster: bool,
}

impl<B: DrawingBackend> TextBackend<B> {
    /// Wraps a raster backend (bitmap): text is drawn by this module.
    pub fn raster(inner: B) -> Self {
        Self {
            inner,
            raster: true,
        }
    }

    /// Wraps a vector backend (SVG): text is still written by `inner`, only
    /// its measurement (for layout) comes from this module.
    pub fn vector(inner: B) -> Self {
        Self {
            inner,
            raster: false,
        }
    }
}

type Res<E> = Result<(), DrawingErrorKind<E>>;

impl<B: DrawingBackend> DrawingBackend for TextBackend<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Res<B::ErrorType> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Res<B::ErrorType> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, p: BackendCoord, color: BackendColor) -> Res<B::ErrorType> {
        self.inner.draw_pixel(p, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Res<B::ErrorType> {
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Res<B::ErrorType> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Res<B::ErrorType> {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Res<B::ErrorType> {
        self.inner.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Res<B::ErrorType> {
        self.inner.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Res<B::ErrorType> {
        self.inner.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<B::ErrorType>> {
        if !is_ours(style.family()) {
            return self.inner.estimate_text_size(text, style);
        }
        let size = style.size();
        Ok((
            measure(text, size).ceil() as u32,
            (size * EM_PER_SIZE).round() as u32,
        ))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Res<B::ErrorType> {
        if !self.raster || !is_ours(style.family()) {
            return self.inner.draw_text(text, style, pos);
        }
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let size = style.size();
        let em = size * EM_PER_SIZE;
        let anchor = style.anchor();
        let x0 = match anchor.h_pos {
            HPos::Left => 0.0,
            HPos::Center => -measure(text, size) / 2.0,
            HPos::Right => -measure(text, size),
        };
        // The SVG backend's dy: 0.76em (top), 0.5ex (centre), -0.5ex (bottom).
        let baseline = match anchor.v_pos {
            VPos::Top => 0.76 * em,
            VPos::Center => 0.5 * X_HEIGHT_EM * em,
            VPos::Bottom => -0.5 * X_HEIGHT_EM * em,
        };
        let trans = style.transform();
        let (w, h) = self.inner.get_size();
        let inner = &mut self.inner;
        let mut result = Ok(());
        rasterize(text, size, x0 as f32, baseline as f32, |x, y, cov| {
            let (dx, dy) = trans.transform(x, y);
            let (px, py) = (pos.0 + dx, pos.1 + dy);
            if result.is_ok() && px >= 0 && py >= 0 && (px as u32) < w && (py as u32) < h {
                let c = BackendColor {
                    alpha: color.alpha * f64::from(cov),
                    rgb: color.rgb,
                };
                result = inner.draw_pixel((px, py), c);
            }
        });
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn font_parses_and_measures() {
        assert!(face().is_some());
        let w = measure("amcl", 13.0);
        assert!(w > 15.0 && w < 40.0, "{w}");
        assert!(measure("amcl amcl", 13.0) > 2.0 * w);
        assert_eq!(measure("", 13.0), 0.0);
    }

    #[test]
    fn glyphs_keep_side_bearings() {
        // "ll": the second l's ink starts one advance after the first's.
        let mut xs = Vec::new();
        rasterize("l", 40.0, 0.0, 30.0, |x, _, c| {
            if c > 0.5 {
                xs.push(x)
            }
        });
        let min_x = xs.iter().copied().min().unwrap_or(0);
        assert!(min_x >= 2, "left side bearing kept: {min_x}");
    }
}
