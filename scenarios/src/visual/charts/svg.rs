//! SVG post-processing: embedding the bundled font as an `@font-face` right
//! after the `<svg>` tag, or stripping it again so an HTML page can carry
//! it once for many inlined charts.

use super::font;

const FONT_DEFS_OPEN: &str = "<defs id=\"locbench-font\">";
const FONT_DEFS_CLOSE: &str = "</defs>";

/// Inserts a `<defs>` with the bundled `@font-face` right after the opening
/// `<svg ...>` tag. Returns the input unchanged if it already has it or has
/// no `<svg` tag.
pub fn embed_font_face(svg: &str) -> String {
    if svg.contains(FONT_DEFS_OPEN) {
        return svg.to_string();
    }
    let Some(start) = svg.find("<svg") else {
        return svg.to_string();
    };
    let Some(end) = svg[start..].find('>').map(|i| start + i + 1) else {
        return svg.to_string();
    };
    let face = font::svg_font_face();
    let mut out = String::with_capacity(svg.len() + face.len() + 64);
    out.push_str(&svg[..end]);
    out.push('\n');
    out.push_str(FONT_DEFS_OPEN);
    out.push_str(&face);
    out.push_str(FONT_DEFS_CLOSE);
    out.push_str(&svg[end..]);
    out
}

/// Removes the `<defs>` that [`embed_font_face`] inserted (if any).
pub fn strip_font_face(svg: &str) -> String {
    let Some(start) = svg.find(FONT_DEFS_OPEN) else {
        return svg.to_string();
    };
    let Some(end) = svg[start..]
        .find(FONT_DEFS_CLOSE)
        .map(|i| start + i + FONT_DEFS_CLOSE.len())
    else {
        return svg.to_string();
    };
    // Also drop the newline embed_font_face put before the defs.
    let start = if svg[..start].ends_with('\n') {
        start - 1
    } else {
        start
    };
    format!("{}{}", &svg[..start], &svg[end..])
}

/// Strips any XML declaration and the embedded font from an SVG, leaving
/// markup ready to inline in HTML.
pub fn svg_body(svg: &str) -> String {
    let svg = strip_font_face(svg);
    match (svg.starts_with("<?xml"), svg.find("?>")) {
        (true, Some(i)) => svg[i + 2..].trim_start().to_string(),
        _ => svg,
    }
}

/// Text contents of the `<text>` elements of an SVG made by plotters.
#[cfg(test)]
pub(crate) fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embed_and_strip_round_trip() {
        let svg = "<svg width=\"10\" height=\"10\" xmlns=\"http://www.w3.org/2000/svg\">\n<rect/>\n</svg>";
        let with = embed_font_face(svg);
        assert_eq!(with.matches("@font-face").count(), 1);
        let defs_at = with.find(FONT_DEFS_OPEN).unwrap_or(usize::MAX);
        let tag_end = with.find('>').unwrap_or(0);
        assert!(defs_at > tag_end && defs_at < tag_end + 3);
        assert_eq!(embed_font_face(&with), with, "idempotent");
        assert_eq!(strip_font_face(&with), svg);
        assert_eq!(svg_body(&with), svg);
        assert_eq!(embed_font_face("no svg here"), "no svg here");
    }
}
