//! A tiny RGB raster in world coordinates (y up), written out with the `png` crate.

use std::io::BufWriter;
use std::path::Path;

use crate::error::WorldError;
use crate::geometry::Rect;

/// An RGB image covering a world rectangle at a fixed scale. Pixel row 0 is the TOP (max y).
#[derive(Debug, Clone, PartialEq)]
pub struct Canvas {
    /// Pixels across.
    pub width: usize,
    /// Pixels down.
    pub height: usize,
    /// `width * height * 3` bytes, row-major, top row first.
    pub rgb: Vec<u8>,
    view: Rect,
    ppm: f64,
}

impl Canvas {
    /// A canvas showing `view` at `ppm` pixels per metre, filled with `bg`.
    pub fn new(view: Rect, ppm: f64, bg: [u8; 3]) -> Canvas {
        let width = (view.width() * ppm - 1e-6).ceil().max(1.0) as usize;
        let height = (view.height() * ppm - 1e-6).ceil().max(1.0) as usize;
        let rgb = bg
            .iter()
            .copied()
            .cycle()
            .take(width * height * 3)
            .collect();
        Canvas {
            width,
            height,
            rgb,
            view,
            ppm,
        }
    }

    /// World coordinates of a pixel's centre.
    pub fn to_world(&self, px: usize, py: usize) -> (f64, f64) {
        (
            self.view.x0 + (px as f64 + 0.5) / self.ppm,
            self.view.y1 - (py as f64 + 0.5) / self.ppm,
        )
    }

    /// Pixel containing a world point (may be off-canvas).
    pub fn to_pixel(&self, x: f64, y: f64) -> (i64, i64) {
        (
            ((x - self.view.x0) * self.ppm).floor() as i64,
            ((self.view.y1 - y) * self.ppm).floor() as i64,
        )
    }

    /// The colour of a pixel.
    pub fn get(&self, px: usize, py: usize) -> [u8; 3] {
        let i = (py * self.width + px) * 3;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    fn put(&mut self, px: i64, py: i64, c: [u8; 3]) {
        if px >= 0 && py >= 0 && (px as usize) < self.width && (py as usize) < self.height {
            let i = (py as usize * self.width + px as usize) * 3;
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Fills every pixel whose centre satisfies `inside`, within the world box `bbox`.
    pub fn fill_where(&mut self, bbox: &Rect, c: [u8; 3], inside: impl Fn(f64, f64) -> bool) {
        let (x0, y1) = self.to_pixel(bbox.x0, bbox.y0);
        let (x1, y0) = self.to_pixel(bbox.x1, bbox.y1);
        for py in y0.max(0)..=y1.min(self.height as i64 - 1) {
            for px in x0.max(0)..=x1.min(self.width as i64 - 1) {
                let (x, y) = self.to_world(px as usize, py as usize);
                if inside(x, y) {
                    self.put(px, py, c);
                }
            }
        }
    }

    /// Fills a disc.
    pub fn disc(&mut self, cx: f64, cy: f64, r: f64, c: [u8; 3]) {
        let bb = Rect::new(cx - r, cy - r, cx + r, cy + r);
        self.fill_where(&bb, c, |x, y| (x - cx).hypot(y - cy) <= r);
    }

    /// Draws a line `width_px` pixels wide.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), width_px: f64, c: [u8; 3]) {
        let half = 0.5 * width_px.max(1.0) / self.ppm;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = (dx * dx + dy * dy).max(1e-18);
        let bb = Rect::new(
            a.0.min(b.0) - half,
            a.1.min(b.1) - half,
            a.0.max(b.0) + half,
            a.1.max(b.1) + half,
        );
        self.fill_where(&bb, c, |x, y| {
            let t = (((x - a.0) * dx + (y - a.1) * dy) / len2).clamp(0.0, 1.0);
            (x - a.0 - t * dx).hypot(y - a.1 - t * dy) <= half
        });
    }

    /// Writes the canvas as an 8-bit RGB PNG.
    pub fn write_png(&self, path: &Path) -> Result<(), WorldError> {
        let file = std::fs::File::create(path).map_err(|e| WorldError::io(path, "create", e))?;
        let mut enc =
            png::Encoder::new(BufWriter::new(file), self.width as u32, self.height as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let fail = |e: png::EncodingError| WorldError::Image {
            path: path.to_path_buf(),
            problem: format!("PNG encoding: {e}"),
        };
        let mut w = enc.write_header().map_err(fail)?;
        w.write_image_data(&self.rgb).map_err(fail)?;
        w.finish().map_err(fail)
    }
}
