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
//! Cost: the edge-against-beams loop is branch-free over contiguous beams (a select instead of
//! a branch on the division's result), so the compiler runs it two beams per SSE2
//! instruction. The ranges stay bit for bit what the scalar loop gave: the same divisions and
//! comparisons per beam, and a minimum does not depend on its order.

use super::beams::Beams;
use super::round::{max, rem_euclid};
use super::scene::Movables;
use super::static_grid::StaticGrid;

/// The nearest static hit per beam, `range_max` where there is none; `None` when the sweep
/// cannot serve this scan (see [`static_hits_into`]).
#[cfg(test)]
pub(crate) fn static_hits(grid: &StaticGrid, beams: &Beams) -> Option<Vec<f64>> {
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
/// the beams' directions `d = (dx, dy)` in f64 (from `beams::fill_beams`); false when the
/// sweep cannot serve this scan (the sensor inside or on a static solid, or a non-cuboid
/// static shape) and the per-beam grid walk must. Two passes: the first lists every facing edge's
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
pub(crate) fn movable_hits(movables: &Movables, beams: &Beams, best: &mut [f64]) {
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
                // As `cast::first_hit`: the circle (radius with its margin) off the beam's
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
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    use super::{Beams, static_hits};
    use crate::geometry::Pose2;
    use crate::lidar::LidarSpec;
    use crate::lidar::beams::beam_rays;
    use crate::lidar::scene::Scene;
    use crate::lidar::static_grid::apartment;

    /// From inside a wall (the Apartment's south wall spans y in [-0.05, 0.05]) the sweep
    /// declines and the per-beam walk answers: parry's solid cast reports 0 for every beam, as
    /// rapier's query does.
    #[test]
    fn scan_from_inside_a_wall_reads_zero_everywhere() {
        let (physics, grid) = apartment();
        let pose = Pose2::new(5.0, 0.0, 0.3);
        let spec = LidarSpec::default();
        let rays = beam_rays(pose, false, &spec);
        assert!(static_hits(&grid, &Beams::new(&rays, pose, false, &spec)).is_none());
        let scan = Scene::new(&physics, &grid)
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
