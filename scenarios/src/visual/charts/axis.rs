//! Axes: [`TickAxis`] (a linear axis whose ticks the chart chooses), "nice"
//! tick positions, number formatting, robust axis limits and clipping data
//! to them.

use std::ops::Range;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::Ranged;

use super::cost::percentile;

/// A linear f64 axis over `lo..hi` with caller-chosen bold (labelled) and
/// light tick positions.
///
/// Plotters' own `with_key_points` wrapper cannot be used with a custom label
/// formatter on f64 axes in 0.3.7 (`WithKeyPoints<RangedCoordf64>` lacks the
/// `ValueFormatter` bound `configure_mesh` needs), hence this small type.
#[derive(Debug, Clone)]
pub struct TickAxis {
    lo: f64,
    hi: f64,
    bold: Vec<f64>,
    light: Vec<f64>,
}

impl TickAxis {
    /// Axis over `lo..hi` with labelled ticks at `bold` (those outside the
    /// range are dropped).
    pub fn new(lo: f64, hi: f64, bold: Vec<f64>) -> Self {
        let inside = |v: &f64| (lo.min(hi)..=hi.max(lo)).contains(v);
        Self {
            lo,
            hi,
            bold: bold.into_iter().filter(inside).collect(),
            light: Vec::new(),
        }
    }

    /// The same axis with unlabelled light grid lines at `light`.
    pub fn with_light(mut self, light: Vec<f64>) -> Self {
        let (lo, hi) = (self.lo.min(self.hi), self.hi.max(self.lo));
        self.light = light
            .into_iter()
            .filter(|v| (lo..=hi).contains(v))
            .collect();
        self
    }
}

impl Ranged for TickAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let span = self.hi - self.lo;
        let len = limit.1 - limit.0;
        if span == 0.0 || !span.is_finite() || len == 0 {
            return limit.0 + len / 2;
        }
        let frac = ((*v - self.lo) / span).clamp(-4.0, 5.0);
        if !frac.is_finite() {
            return limit.0;
        }
        limit.0 + (f64::from(len) * frac).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

/// About `target` evenly spaced "nice" ticks (steps of 1, 2 or 5 × 10^k)
/// inside `[lo, hi]`, and the step. Empty for an empty or non-finite range.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, f64) {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return (Vec::new(), 0.0);
    }
    let raw = (hi - lo) / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let ticks = (first..=last).map(|k| k as f64 * step).collect();
    (ticks, step)
}

/// Formats a tick value with as many decimals as `step` needs.
pub fn format_tick(v: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step < 1.0 {
        (-step.log10().floor()) as usize
    } else {
        0
    };
    let s = format!("{:.*}", decimals, v);
    // Avoid "-0".
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Formats a number compactly with about three significant digits and no
/// trailing zeros (0.01, 0.5, 1.5, 20, 3000).
pub fn format_compact(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    let decimals = if a >= 100.0 {
        0
    } else if a >= 10.0 {
        1
    } else if a >= 1.0 {
        2
    } else {
        (-a.log10()).floor() as usize + 2
    };
    let s = format!("{:.*}", decimals, v);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// `(min, max)` of the finite values, `None` if there are none.
pub fn finite_range<I: IntoIterator<Item = f64>>(values: I) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// `v` with its unit: "0.5 m", "10°" (no space before a degree sign).
pub fn format_quantity(v: f64, unit: &str) -> String {
    let sep = if unit == "°" || unit.is_empty() {
        ""
    } else {
        " "
    };
    format!("{}{sep}{unit}", format_compact(v))
}

/// Upper limit for an error axis: the larger of 3× `threshold` and the 95th
/// percentile of the finite magnitudes, so a rare spike does not flatten
/// the rest (larger values are drawn at the top edge). Always > 0.
pub fn y_limit<I: IntoIterator<Item = f64>>(values: I, threshold: f64) -> f64 {
    let mut v: Vec<f64> = values
        .into_iter()
        .filter(|x| x.is_finite())
        .map(f64::abs)
        .collect();
    v.sort_by(f64::total_cmp);
    let p95 = percentile(&v, 0.95).unwrap_or(0.0);
    let thr = if threshold.is_finite() && threshold > 0.0 {
        3.0 * threshold
    } else {
        0.0
    };
    let lim = p95.max(thr);
    if lim > 0.0 { lim } else { 1.0 }
}

/// Splits a series into runs of consecutive finite points, values clipped
/// to `[0, y_max]`. Points with a non-finite time or value end a run.
pub fn segments(t: &[f64], values: &[Option<f64>], y_max: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut run = Vec::new();
    for (&ti, v) in t.iter().zip(values) {
        match v {
            Some(v) if v.is_finite() && ti.is_finite() => run.push((ti, v.abs().min(y_max))),
            _ if !run.is_empty() => out.push(std::mem::take(&mut run)),
            _ => {}
        }
    }
    if !run.is_empty() {
        out.push(run);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_axis_maps_linearly() {
        let a = TickAxis::new(0.0, 10.0, vec![-1.0, 0.0, 5.0, 10.0, 11.0]);
        assert_eq!(a.bold, vec![0.0, 5.0, 10.0]);
        assert_eq!(a.map(&5.0, (100, 200)), 150);
        assert_eq!(a.map(&0.0, (200, 100)), 200);
        assert_eq!(a.map(&f64::NAN, (0, 10)), 0);
        assert_eq!(TickAxis::new(1.0, 1.0, vec![]).map(&1.0, (0, 10)), 5);
    }

    #[test]
    fn nice_ticks_cover_range() {
        let (t, step) = nice_ticks(0.0, 1.0, 5);
        assert_eq!(step, 0.2);
        assert_eq!(t.len(), 6);
        let (t, _) = nice_ticks(3.0, 97.0, 5);
        assert_eq!(t, vec![20.0, 40.0, 60.0, 80.0]);
        assert!(nice_ticks(1.0, 1.0, 5).0.is_empty());
        assert!(nice_ticks(f64::NAN, 1.0, 5).0.is_empty());
    }

    #[test]
    fn tick_formats() {
        assert_eq!(format_tick(0.4, 0.2), "0.4");
        assert_eq!(format_tick(-0.0, 0.2), "0.0");
        assert_eq!(format_tick(20.0, 20.0), "20");
        assert_eq!(format_compact(0.01), "0.01");
        assert_eq!(format_compact(1000.0), "1000");
        assert_eq!(format_compact(1.5), "1.5");
        assert_eq!(format_compact(0.5), "0.5");
        assert_eq!(format_compact(20.0), "20");
        assert_eq!(finite_range([f64::NAN, 2.0, -1.0]), Some((-1.0, 2.0)));
        assert_eq!(finite_range([f64::NAN]), None);
    }
    #[test]
    fn y_limit_ignores_rare_spikes() {
        let mut v: Vec<f64> = (0..100).map(|i| 0.1 + f64::from(i) * 0.001).collect();
        v.push(30.0);
        assert_eq!(y_limit(v.iter().copied(), 0.5), 1.5);
        assert!((y_limit([2.0, 2.0, f64::NAN], 0.1) - 2.0).abs() < 1e-12);
        assert_eq!(y_limit([], f64::NAN), 1.0);
    }

    #[test]
    fn segments_split_on_gaps() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let v = [Some(1.0), None, Some(f64::NAN), Some(-2.0), Some(50.0)];
        assert_eq!(
            segments(&t, &v, 10.0),
            vec![vec![(0.0, 1.0)], vec![(3.0, 2.0), (4.0, 10.0)]]
        );
    }

    #[test]
    fn quantities() {
        assert_eq!(format_quantity(0.5, "m"), "0.5 m");
        assert_eq!(format_quantity(10.0, "°"), "10°");
    }
}
