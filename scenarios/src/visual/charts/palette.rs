//! Colours: the Okabe-Ito colour-blind-friendly palette for data series, a
//! fixed colour per event-marker kind, and the neutral greys of the frame.

use plotters::style::{RGBAColor, RGBColor};

/// Okabe-Ito colours, ordered so the first few contrast best on white
/// (yellow, the weakest on white, comes last).
const OKABE_ITO: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(230, 159, 0),   // orange
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
    RGBColor(240, 228, 66),  // yellow
];

/// Colour for labels not found by [`color_for_label`].
pub const UNKNOWN: RGBColor = RGBColor(128, 128, 128);
/// Grid line colour.
pub const GRID: RGBColor = RGBColor(225, 225, 225);
/// Axis line colour.
pub const AXIS: RGBColor = RGBColor(90, 90, 90);
/// Colour of whiskers, medians and other overlays drawn on top of data.
pub const INK: RGBColor = RGBColor(40, 40, 40);
/// Text shown when a chart has nothing to plot.
pub const MUTED: RGBColor = RGBColor(140, 140, 140);

/// Edge line and label colour of the "localized" band.
pub const BAND_EDGE: RGBColor = RGBColor(70, 130, 110);

/// Fill of the "localized" band below an error threshold.
pub fn band_fill() -> RGBAColor {
    RGBAColor(0, 158, 115, 0.12)
}

/// The `index`-th series colour. Cycles after the 8 Okabe-Ito colours.
pub fn color_for(index: usize) -> RGBColor {
    OKABE_ITO[index % OKABE_ITO.len()]
}

/// Colour of `label` given every label in the order that fixes colours
/// (e.g. all localizers of a report), so the same label has the same colour
/// in every chart. Labels not in the list get [`UNKNOWN`] grey.
pub fn color_for_label<S: AsRef<str>>(labels_in_order: &[S], label: &str) -> RGBColor {
    labels_in_order
        .iter()
        .position(|l| l.as_ref() == label)
        .map_or(UNKNOWN, color_for)
}

/// Colour of `label`: its place in `order` when it is there, else the `index`-th colour.
pub fn series_color(order: &[String], label: &str, index: usize) -> RGBColor {
    order
        .iter()
        .position(|l| l == label)
        .map_or_else(|| color_for(index), color_for)
}

/// Colour of an event marker by kind (`kidnap`, `door`, `person`); other
/// kinds are grey. Chosen to stay apart from the first series colours.
pub fn marker_color(kind: &str) -> RGBColor {
    match kind.to_ascii_lowercase().as_str() {
        "kidnap" => RGBColor(200, 30, 30),
        "door" => RGBColor(120, 70, 20),
        "person" => RGBColor(130, 60, 170),
        _ => UNKNOWN,
    }
}

/// Distinct labels in order of first appearance, the usual colour order when
/// a chart is drawn on its own.
pub fn labels_in_order<'a, I: IntoIterator<Item = &'a str>>(labels: I) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for l in labels {
        if !out.iter().any(|o| o == l) {
            out.push(l.to_string());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_cycle_and_are_distinct() {
        for i in 0..8 {
            for j in 0..i {
                assert_ne!(color_for(i), color_for(j));
            }
        }
        assert_eq!(color_for(0), color_for(8));
    }

    #[test]
    fn label_colours_follow_order() {
        let order = ["amcl", "emcl", "mrpt"];
        assert_eq!(color_for_label(&order, "emcl"), color_for(1));
        assert_eq!(color_for_label(&order, "nope"), UNKNOWN);
        assert_eq!(
            labels_in_order(["b", "a", "b", "c"]),
            vec!["b".to_string(), "a".into(), "c".into()]
        );
    }

    #[test]
    fn marker_kinds() {
        assert_ne!(marker_color("kidnap"), marker_color("door"));
        assert_eq!(marker_color("KIDNAP"), marker_color("kidnap"));
        assert_eq!(marker_color("other"), UNKNOWN);
    }
}
