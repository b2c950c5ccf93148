//! The whole-scan edge sweep: instead of walking every beam through the static grid, every
//! static edge that faces the sensor is intersected with exactly the beams whose bearings it
//! spans, keeping the nearest hit per beam (a scan-line rasterization of the map's edges in
//! polar coordinates about the sensor). Then every moving shape (closed door, person, robot)
//! is tested, with parry's own `Shape::cast_ray`, against only the beams its bounding circle
//! spans. Per beam the result is the same first hit as the per-ray query: the first hit on a
//! convex solid seen from outside is where the ray crosses one of its edges that face the
//! sensor (back faces are exit points, farther away), so only facing edges matter.
//!
//! Agreement with rapier's query: the edge hits are computed in f64 from the very f32 ray
//! (origin and direction) that parry casts and from the box's exact corners, so they differ
//! from parry's f32 slab test only by parry's own rounding, ~1e-6 m at 10 m: the ranges agree
//! to 1e-5 m (pinned by `sweep_scan_matches_rapier_query` over seeded poses), no longer bit
//! for bit. The bearing intervals are only a filter, widened by one beam (plus the f32
//! rounding of the direction) on each side, and every candidate gets the exact test.
//!
//! Cost: a scan's directions come with their f64 copies (structure of arrays, for the edge
//! loop) from one pass, and the edge-against-beams loop is branch-free over contiguous beams
//! (a select instead of a branch on the division's result), so the compiler runs it two
//! beams per SSE2 instruction. The ranges stay bit for bit what the scalar loop gave: the
//! same divisions and comparisons per beam, and a minimum does not depend on its order.

use rapier2d::prelude::*;

use super::cast::Movables;
use super::round::{ceil, floor, max, min, rem_euclid};
use super::spec::LidarSpec;
use super::static_grid::StaticGrid;
use crate::geometry::Pose2;

/// The rays of a scan from `sensor_pose` (see `World::scan`), beam by beam: f32 origin, unit
/// direction. Directions come from rotating the first one by the increment, beam after beam
/// (the angle-addition formula), instead of a libm sin/cos per beam: each rotation adds a
/// rounding of ~1e-16, so after 10^4 beams the direction is off by ~1e-12 rad, four orders
/// below the f32 rounding (6e-8) the ray direction gets anyway.
#[cfg(test)]
pub(super) fn beam_rays(sensor_pose: Pose2, inverted: bool, spec: &LidarSpec) -> Vec<Ray> {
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
/// The rotation is one serial chain of multiplies and adds per beam, so `World::scan` puts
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
pub(super) struct Beams<'a> {
    /// The rays parry casts, beam by beam (f32 origin and unit direction).
    pub rays: &'a [Ray],
    /// World heading of beam 0, radians.
    pub heading0: f64,
    /// Signed heading step from one beam to the next, radians (negative when inverted).
    pub step: f64,
    /// Maximum range, metres: only hits nearer than this count.
    pub range_max: f64,
    /// One turn in beam units.
    period: f64,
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
    fn each_in(&self, lo: f64, hi: f64, mut f: impl FnMut(usize, usize)) {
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
    fn beam_of(&self, o: (f64, f64), x: f64, y: f64) -> f64 {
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

/// The nearest static hit per beam, `range_max` where there is none; `None` when the sweep
/// cannot serve this scan (see [`static_hits_into`]).
#[cfg(test)]
pub(super) fn static_hits(grid: &StaticGrid, beams: &Beams) -> Option<Vec<f64>> {
    let dx: Vec<f64> = beams.rays.iter().map(|r| r.dir.x as f64).collect();
    let dy: Vec<f64> = beams.rays.iter().map(|r| r.dir.y as f64).collect();
    let mut best = Vec::new();
    static_hits_into(grid, beams, (&dx, &dy), &mut best, &mut Vec::new()).then_some(best)
}

/// One facing edge against one run of beams `a..=b` (see [`edge_hits`] for `e`, `w`, `c`).
#[derive(Debug, Clone, Copy)]
pub(super) struct EdgeRun {
    a: usize,
    b: usize,
    e: (f64, f64),
    w: (f64, f64),
    c: f64,
}

/// Fills `best` with the nearest static hit per beam, `range_max` where there is none, given
/// the beams' directions `d = (dx, dy)` in f64 (from [`fill_beams`]); false when the sweep
/// cannot serve this scan (the sensor inside or on a static solid, or a non-cuboid static
/// shape) and the per-beam grid walk must. Two passes: the first lists every facing edge's
/// beam runs in `runs` (bearings, divisions, interval arithmetic: a long dependency chain
/// per edge, but independent from edge to edge, so they overlap), the second runs the
/// edge-against-beams loop over the list (its inputs all ready, nothing to wait for after
/// each loop's exit).
pub(super) fn static_hits_into(
    grid: &StaticGrid,
    beams: &Beams,
    d: (&[f64], &[f64]),
    best: &mut Vec<f64>,
    runs: &mut Vec<EdgeRun>,
) -> bool {
    if grid.has_others() {
        return false;
    }
    best.clear();
    best.resize(beams.rays.len(), beams.range_max);
    runs.clear();
    let Some(first) = beams.rays.first() else {
        return true;
    };
    let o = (first.origin.x as f64, first.origin.y as f64);
    for (poly, &[x0, y0, x1, y1]) in grid.corners().iter().zip(grid.corner_bounds()) {
        // Distance from the sensor to the solid's bounding box: beyond range_max, no beam
        // reaches it.
        let gx = max(max(x0 - o.0, o.0 - x1), 0.0);
        let gy = max(max(y0 - o.1, o.1 - y1), 0.0);
        if gx * gx + gy * gy >= beams.range_max * beams.range_max {
            continue;
        }
        // Bearings of the corners, each computed once though two facing edges share one.
        let mut bearing = [None; 4];
        let mut bearing_of =
            |k: usize| *bearing[k].get_or_insert_with(|| beams.beam_of(o, poly[k].0, poly[k].1));
        let mut facing_any = false;
        for k in 0..4 {
            let (p, q) = (poly[k], poly[(k + 1) % 4]);
            let (ex, ey) = (q.0 - p.0, q.1 - p.1);
            // Outward normal of a counter-clockwise polygon's edge is (ey, -ex).
            let (wx, wy) = (p.0 - o.0, p.1 - o.1);
            if -(wx * ey - wy * ex) <= 0.0 {
                continue; // back face, or the sensor on its line
            }
            facing_any = true;
            let bp = bearing_of(k);
            let bq = bearing_of((k + 1) % 4);
            let period = beams.period;
            // A facing edge spans less than half a turn: take the short way from p to q.
            let span = rem_euclid(bq - bp + 0.5 * period, period) - 0.5 * period;
            let (lo, hi) = if span < 0.0 {
                (bp + span, bp)
            } else {
                (bp, bp + span)
            };
            let c = wx * ey - wy * ex;
            beams.each_in(lo, hi, |a, b| {
                runs.push(EdgeRun {
                    a,
                    b,
                    e: (ex, ey),
                    w: (wx, wy),
                    c,
                });
            });
        }
        if !facing_any {
            return false; // inside or on the boundary of this solid
        }
    }
    // A minimum does not depend on the order it is taken in: any run order gives these bits.
    for &EdgeRun { a, b, e, w, c } in runs.iter() {
        edge_hits((&d.0[a..=b], &d.1[a..=b]), &mut best[a..=b], e, w, c);
    }
    true
}

/// Lowers `best` (per beam, metres) to the hit of each beam (directions `d`) on the facing
/// edge from `p` along `e`, where `w = p - sensor` and `c = w x e` (< 0 on a facing edge).
/// With `t = c / denom` and `s = s_num / denom`, a hit ahead (t >= 0) needs denom < 0, and
/// then s in [0, 1] is s_num in [denom, 0]. Branch-free: the division runs for every beam
/// and a select keeps it only where it is a hit nearer than `best`, exactly the beams the
/// test-then-divide loop lowered, to the same value.
#[inline]
fn edge_hits(d: (&[f64], &[f64]), best: &mut [f64], e: (f64, f64), w: (f64, f64), c: f64) {
    let ((ex, ey), (wx, wy)) = (e, w);
    for ((b, &dx), &dy) in best.iter_mut().zip(d.0).zip(d.1) {
        let denom = dx * ey - dy * ex;
        let s_num = wx * dy - wy * dx;
        let t = c / denom;
        let hit = (denom < 0.0) & (s_num <= 0.0) & (s_num >= denom) & (t < *b);
        *b = if hit { t } else { *b };
    }
}

/// Lowers `best` (per beam, metres) to the nearest hit on any moving shape, each tested only
/// on the beams its bounding circle spans.
pub(super) fn movable_hits(movables: &Movables, beams: &Beams, best: &mut [f64]) {
    let Some(first) = beams.rays.first() else {
        return;
    };
    let o = (first.origin.x as f64, first.origin.y as f64);
    for m in &movables.shapes {
        let (cx, cy, r) = m.circle;
        // Squares and sqrt rather than libm `hypot`: `d` only culls and bounds the bearing
        // interval, both with margins far above its rounding.
        let (px, py) = (cx - o.0, cy - o.1);
        let d = (px * px + py * py).sqrt();
        if d - r >= beams.range_max {
            continue;
        }
        let last = best.len() - 1; // not empty: there is a first ray
        let mut test = |a: usize, b: usize| {
            for (i, ray) in beams.rays.iter().enumerate().take(b + 1).skip(a) {
                // As `World::first_hit`: the circle (radius with its margin) off the beam's
                // line, behind it, or beyond the nearest hit so far cannot give a nearer hit,
                // so parry's cast is skipped (an f64 dot and cross product against ~10 ns).
                let (dx, dy) = (ray.dir.x as f64, ray.dir.y as f64);
                let along = px * dx + py * dy;
                let across = px * dy - py * dx;
                if across.abs() > r || along < -r || along - r > best[i] {
                    continue;
                }
                let limit = best[i] as f32;
                if let Some(t) = m.shape.cast_ray(&m.pose, ray, limit, true)
                    && (t as f64) < best[i]
                {
                    best[i] = t as f64;
                }
            }
        };
        if d <= r {
            test(0, last);
            continue;
        }
        let mid = beams.beam_of(o, cx, cy);
        let half = (r / d).asin() / beams.step.abs();
        beams.each_in(mid - half, mid + half, &mut test);
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;
    use rapier2d::prelude::*;

    use super::{Beams, FAST_ATAN2_ERROR, beam_rays, fast_atan2, movable_hits, static_hits};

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
    use crate::geometry::Pose2;
    use crate::lidar::{LidarNoise, LidarSpec};
    use crate::people::CrowdSpec;
    use crate::physics::World;

    /// Tolerance of the sweep against rapier's query, metres: parry's f32 slab test rounds the
    /// hit by ~1e-6 m at map scale; the sweep's f64 edge hit on the same ray does not.
    const TOL: f64 = 1e-5;

    /// 300 seeded scans (360 or 1000 beams, random fields of view, a third inverted, range
    /// 3-15 m) from poses inside and outside the Apartment, with 10 people walking and room B's
    /// door closed half the time: every beam of the sweep equals rapier's broad-phase query
    /// over all enabled colliders (same f32 ray) to within `TOL`, hit for hit (108 000+ rays).
    #[test]
    fn sweep_scan_matches_rapier_query() {
        let mut w = World::apartment();
        w.add_crowd(&CrowdSpec {
            count: 10,
            radius: 0.22,
            speed: 1.0,
            pause: [0.5, 3.0],
            keep_clear: vec![],
        })
        .unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(21);
        let (mut hits, mut rays_total, mut people_hits, mut worst) = (0, 0, 0, 0.0f64);
        for k in 0..300 {
            if k % 10 == 0 {
                w.set_door("room_b", k % 20 == 0).unwrap();
                for _ in 0..25 {
                    w.step();
                }
            }
            let pose = Pose2::new(
                rng.random_range(-1.0..13.0),
                rng.random_range(-1.0..10.0),
                rng.random_range(-3.2..3.2),
            );
            let fov: f64 = rng.random_range(0.5..1.0) * std::f64::consts::TAU;
            let spec = LidarSpec {
                beams: if k % 4 == 0 { 1000 } else { 360 },
                angle_min: -0.5 * fov,
                angle_max: 0.5 * fov,
                range_max: rng.random_range(3.0..15.0),
                noise: LidarNoise::off(),
                ..LidarSpec::default()
            };
            let inverted = k % 3 == 0;
            let rays = beam_rays(pose, inverted, &spec);
            let beams = Beams::new(&rays, pose, inverted, &spec);
            let Some(mut best) = static_hits(&w.static_grid, &beams) else {
                continue; // inside a solid: the per-beam walk serves it (tested elsewhere)
            };
            movable_hits(&w.movables(None), &beams, &mut best);
            let filter = QueryFilter::default();
            for (i, ray) in rays.iter().enumerate() {
                let want = w
                    .physics
                    .cast_ray(ray, spec.range_max as f32, true, filter)
                    .map(|(h, t)| (w.physics.colliders[h].parent().is_some(), t as f64))
                    .filter(|&(_, t)| t < spec.range_max);
                let got = Some(best[i]).filter(|&t| t < spec.range_max);
                match (got, want) {
                    (None, None) => {}
                    (Some(g), Some((person, t))) => {
                        assert!((g - t).abs() <= TOL, "scan {k} beam {i}: {g} vs {t}");
                        worst = worst.max((g - t).abs());
                        hits += 1;
                        people_hits += usize::from(person);
                    }
                    _ => panic!("scan {k} beam {i} from {pose:?}: {got:?} vs {want:?}"),
                }
                rays_total += 1;
            }
        }
        println!("{rays_total} rays, {hits} hits ({people_hits} on people), worst {worst:e} m");
        assert!(rays_total > 100_000, "{rays_total}");
        assert!(
            hits > rays_total / 2 && people_hits > 500,
            "{hits} {people_hits}"
        );
    }

    /// From inside a wall (the Apartment's south wall spans y in [-0.05, 0.05]) the sweep
    /// declines and the per-beam walk answers: parry's solid cast reports 0 for every beam, as
    /// rapier's query does.
    #[test]
    fn scan_from_inside_a_wall_reads_zero_everywhere() {
        let w = World::apartment();
        let pose = Pose2::new(5.0, 0.0, 0.3);
        let spec = LidarSpec::default();
        let rays = beam_rays(pose, false, &spec);
        assert!(static_hits(&w.static_grid, &Beams::new(&rays, pose, false, &spec)).is_none());
        let scan = w
            .scan(
                pose,
                false,
                &spec,
                None,
                &mut Xoshiro256PlusPlus::seed_from_u64(1),
            )
            .unwrap();
        assert_eq!(scan.ranges.len(), spec.beams);
        assert!(
            scan.ranges.iter().all(|&r| r == 0.0),
            "{:?}",
            &scan.ranges[..8]
        );
    }
}
