//! The beams of one scan: their rays, rotated beam by beam from the first, and their bearings
//! in beam units, so the sweep ([`super::sweep`]) can ask which beams a bearing interval
//! covers. Bearings come from a fast arctangent: they only choose which beams to test (the
//! intervals are widened by its error and one whole beam), never a range.
//!
//! Cost: a scan's directions come with their f64 copies (structure of arrays, for the sweep's
//! edge loop) from one pass, the very rays parry casts.

use rapier2d::prelude::*;

use super::round::{ceil, floor, max, min, rem_euclid};
use super::spec::LidarSpec;
use crate::geometry::Pose2;

/// The rays of a scan from `sensor_pose` (see `Scene::scan`), beam by beam: f32 origin, unit
/// direction. Directions come from rotating the first one by the increment, beam after beam
/// (the angle-addition formula), instead of a libm sin/cos per beam: each rotation adds a
/// rounding of ~1e-16, so after 10^4 beams the direction is off by ~1e-12 rad, four orders
/// below the f32 rounding (6e-8) the ray direction gets anyway.
#[cfg(test)]
pub(crate) fn beam_rays(sensor_pose: Pose2, inverted: bool, spec: &LidarSpec) -> Vec<Ray> {
    let mut rays = Vec::new();
    fill_beams(
        sensor_pose,
        inverted,
        spec,
        &mut rays,
        &mut Vec::new(),
        &mut Vec::new(),
        |_| (),
    );
    rays
}

/// Fills `rays` with the rays of a scan (as [`beam_rays`] lists them) and `dx`, `dy` with
/// their directions widened to f64, calling `per_beam(i)` for every beam `i` in order.
/// The rotation is one serial chain of multiplies and adds per beam, so `Scene::scan` puts
/// the noise draws in `per_beam`: the two latency-bound chains then run side by side.
pub(super) fn fill_beams(
    sensor_pose: Pose2,
    inverted: bool,
    spec: &LidarSpec,
    rays: &mut Vec<Ray>,
    dx: &mut Vec<f64>,
    dy: &mut Vec<f64>,
    mut per_beam: impl FnMut(usize),
) {
    let origin = Vector::new(sensor_pose.x as f32, sensor_pose.y as f32);
    let sign = if inverted { -1.0 } else { 1.0 };
    let (mut s, mut c) = (sensor_pose.yaw + sign * spec.angle_min).sin_cos();
    let (step_s, step_c) = (sign * spec.angle_increment()).sin_cos();
    let n = spec.beams;
    rays.clear();
    rays.resize(n, Ray::new(origin, Vector::ZERO));
    dx.clear();
    dx.resize(n, 0.0);
    dy.clear();
    dy.resize(n, 0.0);
    for (i, (ray, (x, y))) in rays
        .iter_mut()
        .zip(dx.iter_mut().zip(dy.iter_mut()))
        .enumerate()
    {
        let (fx, fy) = (c as f32, s as f32);
        ray.dir = Vector::new(fx, fy);
        (*x, *y) = (fx as f64, fy as f64);
        per_beam(i);
        (c, s) = (c * step_c - s * step_s, s * step_c + c * step_s);
    }
}

/// One scan's beams, as the sweep needs them.
pub(crate) struct Beams<'a> {
    /// The rays parry casts, beam by beam (f32 origin and unit direction).
    pub rays: &'a [Ray],
    /// World heading of beam 0, radians.
    pub heading0: f64,
    /// Signed heading step from one beam to the next, radians (negative when inverted).
    pub step: f64,
    /// Maximum range, metres: only hits nearer than this count.
    pub range_max: f64,
    /// One turn in beam units.
    pub(super) period: f64,
    /// Widening of every bearing interval, beam units: the direction rounding (f32, ~6e-8
    /// rad) and the bearing approximation's error, plus one whole beam.
    pad: f64,
}

impl<'a> Beams<'a> {
    /// The beams `rays` (from [`fill_beams`]) of a scan from `sensor_pose`.
    pub fn new(rays: &'a [Ray], sensor_pose: Pose2, inverted: bool, spec: &LidarSpec) -> Self {
        let sign = if inverted { -1.0 } else { 1.0 };
        let step = sign * spec.angle_increment();
        Beams {
            rays,
            heading0: sensor_pose.yaw + sign * spec.angle_min,
            step,
            range_max: spec.range_max,
            period: std::f64::consts::TAU / step.abs(),
            pad: 1.0 + (1e-6 + FAST_ATAN2_ERROR) / step.abs(),
        }
    }

    /// Calls `f(a, b)` for every run `a..=b` of beams whose bearing may lie within `[lo, hi]`
    /// (world headings in beam units, `lo <= hi`, `hi - lo` below one turn), every turn's
    /// copy included.
    pub(super) fn each_in(&self, lo: f64, hi: f64, mut f: impl FnMut(usize, usize)) {
        let n = self.rays.len();
        let period = self.period;
        let base = rem_euclid(lo, period) - lo;
        let (lo, hi) = (lo + base - self.pad, hi + base + self.pad);
        let mut m = -1.0;
        while lo + m * period <= n as f64 {
            let a = max(ceil(lo + m * period), 0.0);
            let b = min(floor(hi + m * period), n as f64 - 1.0);
            if a <= b {
                f(a as usize, b as usize);
            }
            m += 1.0;
        }
    }

    /// The bearing of world point `(x, y)` from `o`, in beam units (beam `i` is at `i`).
    pub(super) fn beam_of(&self, o: (f64, f64), x: f64, y: f64) -> f64 {
        (fast_atan2(y - o.1, x - o.0) - self.heading0) / self.step
    }
}

/// Bound on `|fast_atan2(y, x) - y.atan2(x)|`, radians (the approximation's maximum error is
/// ~1e-3 rad; pinned by a test over a million directions).
const FAST_ATAN2_ERROR: f64 = 2e-3;

/// `atan2(y, x)` to within [`FAST_ATAN2_ERROR`]: one division and a cubic (the rational
/// approximation `atan z ~ pi/4 z - z (z - 1)(0.2447 + 0.0663 z)` on [0, 1], Rajan et al.
/// 2006, "Efficient approximations for the arctangent function") instead of libm's ~30 ns.
/// The bearings only choose which beams to test (widened by the error), never a range.
fn fast_atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    let (ax, ay) = (x.abs(), y.abs());
    if ax == 0.0 && ay == 0.0 {
        return 0.0;
    }
    let atan01 = |z: f64| FRAC_PI_4 * z - z * (z - 1.0) * (0.2447 + 0.0663 * z);
    let a = if ax >= ay {
        atan01(ay / ax)
    } else {
        FRAC_PI_2 - atan01(ax / ay)
    };
    let a = if x < 0.0 { PI - a } else { a };
    if y < 0.0 { -a } else { a }
}

#[cfg(test)]
mod tests {
    use super::{FAST_ATAN2_ERROR, fast_atan2};

    /// A million directions round the circle (and the axes exactly): within the stated bound,
    /// and the bound is not loose by more than 2x (the worst error is above 1e-3 rad).
    #[test]
    fn fast_atan2_is_within_its_bound() {
        let mut worst = 0.0f64;
        let n = 1_000_000;
        for k in 0..=n {
            let a = -std::f64::consts::PI + std::f64::consts::TAU * k as f64 / n as f64;
            let (y, x) = (3.7 * a.sin(), 3.7 * a.cos());
            worst = worst.max((fast_atan2(y, x) - y.atan2(x)).abs());
        }
        for (y, x) in [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0)] {
            worst = worst.max((fast_atan2(y, x) - f64::atan2(y, x)).abs());
        }
        assert!(worst < FAST_ATAN2_ERROR && worst > 1e-3, "{worst}");
    }
}
