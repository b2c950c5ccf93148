//! Reading and writing the map image: binary PGM (P5) and PNG, as 8-bit grey with row 0 at the
//! TOP (image order; the grid's row 0 is at the bottom).

use std::io::Write;
use std::path::Path;

use crate::error::WorldError;

/// An 8-bit greyscale image, row 0 at the top. `alpha` is present for PNGs with transparency.
#[derive(Debug, Clone, PartialEq)]
pub struct Gray {
    /// Pixels across.
    pub width: usize,
    /// Pixels down.
    pub height: usize,
    /// `width * height` grey values, row-major, top row first.
    pub pixels: Vec<u8>,
    /// Per-pixel alpha, when the image has it.
    pub alpha: Option<Vec<u8>>,
}

fn image_error(path: &Path, problem: impl Into<String>) -> WorldError {
    WorldError::Image {
        path: path.to_path_buf(),
        problem: problem.into(),
    }
}

/// Reads a PGM or PNG, by content (magic bytes), not by extension.
pub fn read_image(path: &Path) -> Result<Gray, WorldError> {
    let bytes = std::fs::read(path).map_err(|e| WorldError::io(path, "read", e))?;
    if bytes.starts_with(b"\x89PNG") {
        read_png(path, &bytes)
    } else if bytes.starts_with(b"P5") {
        read_pgm(path, &bytes)
    } else {
        Err(image_error(path, "neither a binary PGM (P5) nor a PNG"))
    }
}

/// Parses a binary PGM. The pixel block must hold exactly `width * height` samples (1 byte each
/// for maxval < 256, else 2 big-endian bytes, scaled to 0..255).
pub fn read_pgm(path: &Path, bytes: &[u8]) -> Result<Gray, WorldError> {
    let mut pos = 2;
    let mut fields = [0usize; 3];
    for (k, field) in fields.iter_mut().enumerate() {
        // Skip whitespace and comments.
        loop {
            match bytes.get(pos) {
                Some(b) if b.is_ascii_whitespace() => pos += 1,
                Some(b'#') => {
                    while bytes.get(pos).is_some_and(|&b| b != b'\n') {
                        pos += 1;
                    }
                }
                _ => break,
            }
        }
        let start = pos;
        while bytes.get(pos).is_some_and(|b| b.is_ascii_digit()) {
            pos += 1;
        }
        let text = std::str::from_utf8(&bytes[start..pos]).unwrap_or("");
        *field = text.parse().map_err(|_| {
            image_error(
                path,
                format!(
                    "PGM header: expected {} as a number",
                    ["width", "height", "maxval"][k]
                ),
            )
        })?;
    }
    let [width, height, maxval] = fields;
    if width == 0 || height == 0 || maxval == 0 || maxval > 65535 {
        return Err(image_error(
            path,
            format!(
                "PGM header: expected width, height >= 1 and maxval 1..65535, found {width} x {height}, maxval {maxval}"
            ),
        ));
    }
    if !bytes.get(pos).is_some_and(|b| b.is_ascii_whitespace()) {
        return Err(image_error(
            path,
            "PGM header: expected one whitespace byte before the pixels",
        ));
    }
    let data = &bytes[pos + 1..];
    let bps = if maxval < 256 { 1 } else { 2 };
    let expected = width * height * bps;
    if data.len() != expected {
        return Err(image_error(
            path,
            format!(
                "PGM size disagrees with its header: {width} x {height} at {bps} byte(s) per pixel needs {expected} bytes, the file has {}",
                data.len()
            ),
        ));
    }
    let pixels = if bps == 1 {
        data.iter()
            .map(|&v| ((v as usize * 255 + maxval / 2) / maxval).min(255) as u8)
            .collect()
    } else {
        data.chunks(2)
            .map(|c| {
                (((u16::from_be_bytes([c[0], c[1]]) as usize) * 255 + maxval / 2) / maxval).min(255)
                    as u8
            })
            .collect()
    };
    Ok(Gray {
        width,
        height,
        pixels,
        alpha: None,
    })
}

/// Decodes a PNG (any colour type; colour is averaged to grey as map_server does).
pub fn read_png(path: &Path, bytes: &[u8]) -> Result<Gray, WorldError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder
        .read_info()
        .map_err(|e| image_error(path, format!("PNG: {e}")))?;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| image_error(path, "PNG: image too large"))?;
    let mut buf = vec![0; size];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| image_error(path, format!("PNG: {e}")))?;
    let (w, h) = (info.width as usize, info.height as usize);
    let channels = info.color_type.samples();
    let has_alpha = matches!(
        info.color_type,
        png::ColorType::GrayscaleAlpha | png::ColorType::Rgba
    );
    let colour = if has_alpha { channels - 1 } else { channels };
    let mut pixels = Vec::with_capacity(w * h);
    let mut alpha = has_alpha.then(|| Vec::with_capacity(w * h));
    for row in buf[..info.buffer_size()].chunks(info.line_size).take(h) {
        for px in row.chunks(channels).take(w) {
            let sum: usize = px[..colour].iter().map(|&v| v as usize).sum();
            pixels.push(((sum + colour / 2) / colour) as u8);
            if let Some(a) = alpha.as_mut() {
                a.push(px[channels - 1]);
            }
        }
    }
    Ok(Gray {
        width: w,
        height: h,
        pixels,
        alpha,
    })
}

/// Writes a binary PGM (P5, maxval 255).
pub fn write_pgm(path: &Path, img: &Gray) -> Result<(), WorldError> {
    let mut out = Vec::with_capacity(img.pixels.len() + 32);
    write!(out, "P5\n{} {}\n255\n", img.width, img.height)
        .map_err(|e| WorldError::io(path, "write", e))?;
    out.extend_from_slice(&img.pixels);
    std::fs::write(path, out).map_err(|e| WorldError::io(path, "write", e))
}
