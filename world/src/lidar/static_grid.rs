//! A uniform grid over the map's static solids (walls, furniture, imported map cell runs) for
//! the LiDAR: a ray walks the grid cells it crosses in order (Amanatides & Woo 1987, "A fast
//! voxel traversal algorithm") and tests only the solids listed in those cells, stopping as
//! soon as the nearest hit so far lies before the current cell's exit. Each candidate is tested
//! with parry's own `Cuboid::cast_ray` at the collider's pose, the very call rapier's BVH query
//! makes per leaf, so the ranges are bit-for-bit those of the broad-phase query it replaces;
//! only the search for candidates changed. The solids never move (the world never edits them),
//! so the grid is built once in `World::new`.

use rapier2d::parry::shape::Cuboid;
use rapier2d::prelude::*;

/// Padding of every solid's bounding box when binning, metres: far larger than the f32
/// rounding of a ray's hit point (~1e-6 m at 10 m), so a hit point always lies in a cell the
/// traversal visits and that lists the solid.
const PAD: f64 = 1e-3;
/// Target cell edge, metres (a few candidates per cell in a room-scale map).
const CELL: f64 = 0.5;
/// Upper bound on the cells per axis (memory stays small for large imported maps).
const MAX_CELLS_PER_AXIS: usize = 1024;

/// Static cuboids binned on a uniform grid.
pub(crate) struct StaticGrid {
    solids: Vec<(Cuboid, Pose)>,
    /// The corners of every cuboid in `solids`, world frame, counter-clockwise (for the
    /// LiDAR's edge sweep, [`super::sweep`]); f64 of the f32 pose and half extents, so an
    /// axis-aligned box's corners are exactly the box parry casts against.
    corners: Vec<[(f64, f64); 4]>,
    /// The bounding box `[x0, y0, x1, y1]` of each `corners` entry (the sweep's range cull).
    corner_bounds: Vec<[f64; 4]>,
    /// Solids that are not cuboids (none in maps the world builds): always tested.
    others: Vec<(SharedShape, Pose)>,
    min: (f64, f64),
    cell: f64,
    nx: usize,
    ny: usize,
    /// CSR layout: the solids of cell `c` are `items[start[c]..start[c + 1]]`.
    start: Vec<u32>,
    items: Vec<u32>,
}

/// Per-ray scratch: which solids were already tested by this ray (a solid spans many cells).
pub(crate) struct Mailbox {
    stamp: Vec<u32>,
    ray: u32,
}

impl Mailbox {
    /// Scratch for `grid`.
    pub(crate) fn new(grid: &StaticGrid) -> Self {
        Mailbox {
            stamp: vec![0; grid.solids.len()],
            ray: 0,
        }
    }
}

impl StaticGrid {
    /// Bins the colliders `handles` of `colliders` (the map's static solids).
    pub(crate) fn build(colliders: &ColliderSet, handles: &[ColliderHandle]) -> Self {
        let mut solids = Vec::new();
        let mut corners = Vec::new();
        let mut others = Vec::new();
        let mut boxes = Vec::new();
        for h in handles {
            let Some(c) = colliders.get(*h) else { continue };
            match c.shape().as_cuboid() {
                Some(cub) => {
                    let a = c.compute_aabb();
                    boxes.push((
                        a.mins.x as f64 - PAD,
                        a.mins.y as f64 - PAD,
                        a.maxs.x as f64 + PAD,
                        a.maxs.y as f64 + PAD,
                    ));
                    let pose = *c.position();
                    let (h, r, t) = (cub.half_extents, pose.rotation, pose.translation);
                    let (cs, sn) = (r.cos() as f64, r.sin() as f64);
                    let (hx, hy) = (h.x as f64, h.y as f64);
                    corners.push([(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)].map(|(x, y)| {
                        (cs * x - sn * y + t.x as f64, sn * x + cs * y + t.y as f64)
                    }));
                    solids.push((*cub, pose));
                }
                None => others.push((c.shared_shape().clone(), *c.position())),
            }
        }
        let (mut x0, mut y0, mut x1, mut y1) = (0.0f64, 0.0f64, 1.0f64, 1.0f64);
        if let Some(first) = boxes.first() {
            (x0, y0, x1, y1) = *first;
            for b in &boxes {
                x0 = x0.min(b.0);
                y0 = y0.min(b.1);
                x1 = x1.max(b.2);
                y1 = y1.max(b.3);
            }
        }
        let span = (x1 - x0).max(y1 - y0);
        let cell = CELL.max(span / MAX_CELLS_PER_AXIS as f64);
        let nx = (((x1 - x0) / cell).ceil() as usize).max(1);
        let ny = (((y1 - y0) / cell).ceil() as usize).max(1);
        let range = |lo: f64, hi: f64, o: f64, n: usize| {
            let a = (((lo - o) / cell).floor().max(0.0) as usize).min(n - 1);
            let b = (((hi - o) / cell).floor().max(0.0) as usize).min(n - 1);
            a..=b
        };
        let mut count = vec![0u32; nx * ny + 1];
        for b in &boxes {
            for j in range(b.1, b.3, y0, ny) {
                for i in range(b.0, b.2, x0, nx) {
                    count[j * nx + i + 1] += 1;
                }
            }
        }
        for c in 1..count.len() {
            count[c] += count[c - 1];
        }
        let start = count.clone();
        let mut fill = count;
        let mut items = vec![0u32; *start.last().unwrap_or(&0) as usize];
        for (k, b) in boxes.iter().enumerate() {
            for j in range(b.1, b.3, y0, ny) {
                for i in range(b.0, b.2, x0, nx) {
                    let c = j * nx + i;
                    items[fill[c] as usize] = k as u32;
                    fill[c] += 1;
                }
            }
        }
        let corner_bounds = corners
            .iter()
            .map(|poly| {
                let (mut x0, mut y0, mut x1, mut y1) = (poly[0].0, poly[0].1, poly[0].0, poly[0].1);
                for &(x, y) in &poly[1..] {
                    (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
                }
                [x0, y0, x1, y1]
            })
            .collect();
        StaticGrid {
            solids,
            corners,
            corner_bounds,
            others,
            min: (x0, y0),
            cell,
            nx,
            ny,
            start,
            items,
        }
    }

    /// The counter-clockwise world-frame corners of every static cuboid.
    pub(crate) fn corners(&self) -> &[[(f64, f64); 4]] {
        &self.corners
    }

    /// The bounding box `[x0, y0, x1, y1]` of each entry of [`StaticGrid::corners`].
    pub(crate) fn corner_bounds(&self) -> &[[f64; 4]] {
        &self.corner_bounds
    }

    /// True when some static solid is not a cuboid (then only the grid walk handles it).
    pub(crate) fn has_others(&self) -> bool {
        !self.others.is_empty()
    }

    /// Number of solids binned.
    pub(crate) fn len(&self) -> usize {
        self.solids.len() + self.others.len()
    }

    /// Appends to `out` the nearest point of every static solid within `range` metres of `p`
    /// (for the people's wall forces): the same points parry's `project_point` gives, found
    /// through the cells around `p` instead of a broad-phase query.
    pub(crate) fn nearest_points(
        &self,
        p: Vector,
        range: f64,
        mailbox: &mut Mailbox,
        out: &mut Vec<(f64, f64)>,
    ) {
        mailbox.ray = mailbox.ray.wrapping_add(1);
        if mailbox.ray == 0 {
            mailbox.stamp.iter_mut().for_each(|s| *s = 0);
            mailbox.ray = 1;
        }
        let (x, y) = (p.x as f64, p.y as f64);
        let mut keep = |proj: rapier2d::parry::query::PointProjection| {
            let q = (proj.point.x as f64, proj.point.y as f64);
            if (q.0 - x) * (q.0 - x) + (q.1 - y) * (q.1 - y) <= range * range {
                out.push(q);
            }
        };
        for (shape, pose) in &self.others {
            keep(shape.project_point(pose, p, true));
        }
        let cells = |v: f64, o: f64, n: usize| {
            // `as usize` truncates towards zero and saturates negatives to 0: for the clamped
            // cell index that is floor-then-max(0), without a libm `floor` call.
            let lo = (v - range - o) / self.cell;
            let hi = (v + range - o) / self.cell;
            if hi < 0.0 || lo >= n as f64 {
                return 0..0; // the neighbourhood misses the grid: nothing static there
            }
            (lo as usize)..(hi as usize).min(n - 1) + 1
        };
        for j in cells(y, self.min.1, self.ny) {
            for i in cells(x, self.min.0, self.nx) {
                let c = j * self.nx + i;
                for &k in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                    let stamp = &mut mailbox.stamp[k as usize];
                    if *stamp == mailbox.ray {
                        continue;
                    }
                    *stamp = mailbox.ray;
                    let (cub, pose) = &self.solids[k as usize];
                    keep(cub.project_point(pose, p, true));
                }
            }
        }
    }

    /// The nearest hit of `ray` (unit direction) on a static solid with time of impact <
    /// `max_toi`, exactly as rapier's `QueryPipeline::cast_ray` over the same colliders reports
    /// it (the minimum over the parts of `Cuboid::cast_ray(pose, ray, limit, true)`).
    pub(crate) fn cast(&self, ray: &Ray, max_toi: f32, mailbox: &mut Mailbox) -> Option<f32> {
        self.nearest(ray, max_toi, mailbox).filter(|&t| t < max_toi)
    }

    fn nearest(&self, ray: &Ray, max_toi: f32, mailbox: &mut Mailbox) -> Option<f32> {
        let mut best: Option<f32> = None;
        for (shape, pose) in &self.others {
            let limit = best.unwrap_or(max_toi);
            if let Some(t) = shape.cast_ray(pose, ray, limit, true)
                && best.is_none_or(|b| t < b)
            {
                best = Some(t);
            }
        }
        mailbox.ray = mailbox.ray.wrapping_add(1);
        if mailbox.ray == 0 {
            mailbox.stamp.iter_mut().for_each(|s| *s = 0);
            mailbox.ray = 1;
        }
        let (ox, oy) = (ray.origin.x as f64, ray.origin.y as f64);
        let (dx, dy) = (ray.dir.x as f64, ray.dir.y as f64);
        let (gx0, gy0) = self.min;
        let (gx1, gy1) = (
            gx0 + self.nx as f64 * self.cell,
            gy0 + self.ny as f64 * self.cell,
        );
        // Clip the ray to the grid's box (slabs); nothing static lies outside it.
        let mut t0 = 0.0f64;
        let mut t1 = max_toi as f64 + PAD;
        for (o, d, lo, hi) in [(ox, dx, gx0, gx1), (oy, dy, gy0, gy1)] {
            if d == 0.0 {
                if o < lo || o > hi {
                    return best;
                }
            } else {
                let (a, b) = ((lo - o) / d, (hi - o) / d);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t0 > t1 {
            return best;
        }
        let (px, py) = (ox + t0 * dx, oy + t0 * dy);
        // `as usize` = floor for v >= 0 and 0 below (saturating): no libm `floor` per ray.
        let clamp = |v: f64, n: usize| (v as usize).min(n - 1);
        let mut i = clamp((px - gx0) / self.cell, self.nx);
        let mut j = clamp((py - gy0) / self.cell, self.ny);
        // Ray parameter of the next vertical / horizontal cell boundary, and the step between.
        let axis = |o: f64, d: f64, g0: f64, k: usize| -> (f64, f64) {
            if d > 0.0 {
                ((g0 + (k + 1) as f64 * self.cell - o) / d, self.cell / d)
            } else if d < 0.0 {
                ((g0 + k as f64 * self.cell - o) / d, -self.cell / d)
            } else {
                (f64::INFINITY, f64::INFINITY)
            }
        };
        let (mut tx, dtx) = axis(ox, dx, gx0, i);
        let (mut ty, dty) = axis(oy, dy, gy0, j);
        loop {
            let c = j * self.nx + i;
            for &k in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                let stamp = &mut mailbox.stamp[k as usize];
                if *stamp == mailbox.ray {
                    continue;
                }
                *stamp = mailbox.ray;
                let (cub, pose) = &self.solids[k as usize];
                let limit = best.unwrap_or(max_toi);
                if let Some(t) = cub.cast_ray(pose, ray, limit, true)
                    && best.is_none_or(|b| t < b)
                {
                    best = Some(t);
                }
            }
            let t_exit = tx.min(ty);
            // Every solid hit before this cell's exit is listed in a cell already visited.
            if best.is_some_and(|b| (b as f64) <= t_exit) || t_exit > t1 {
                return best;
            }
            if tx < ty {
                if dx > 0.0 {
                    i += 1;
                    if i >= self.nx {
                        return best;
                    }
                } else {
                    if i == 0 {
                        return best;
                    }
                    i -= 1;
                }
                tx += dtx;
            } else {
                if dy > 0.0 {
                    j += 1;
                    if j >= self.ny {
                        return best;
                    }
                } else {
                    if j == 0 {
                        return best;
                    }
                    j -= 1;
                }
                ty += dty;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;
    use rapier2d::parry::shape::Ball;
    use rapier2d::prelude::*;

    use super::Mailbox;
    use crate::physics::{ColliderKind, World};

    fn is_static(_h: ColliderHandle, c: &Collider) -> bool {
        matches!(ColliderKind::of(c), ColliderKind::Static(_))
    }

    /// 20 000 seeded rays from inside and outside the Apartment, every heading, ranges 0.5-15 m:
    /// the grid's hit equals rapier's broad-phase query over the same colliders bit for bit.
    #[test]
    fn grid_cast_equals_rapier_query_bit_for_bit() {
        let w = World::apartment();
        let mut mailbox = Mailbox::new(&w.static_grid);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let mut hits = 0;
        for _ in 0..20_000 {
            let (x, y) = (rng.random_range(-1.0..13.0), rng.random_range(-1.0..10.0));
            let a: f64 = rng.random_range(-3.2..3.2);
            let max = rng.random_range(0.5..15.0f32);
            let ray = Ray::new(
                Vector::new(x as f32, y as f32),
                Vector::new(a.cos() as f32, a.sin() as f32),
            );
            let filter = QueryFilter::default().predicate(&is_static);
            let want = w.physics.cast_ray(&ray, max, true, filter).map(|(_, t)| t);
            let got = w.static_grid.cast(&ray, max, &mut mailbox);
            assert_eq!(
                got.map(f32::to_bits),
                want.map(f32::to_bits),
                "ray from ({x}, {y}) heading {a} max {max}"
            );
            hits += usize::from(got.is_some());
        }
        assert!(hits > 10_000, "most rays hit something: {hits}");
    }

    /// The wall points the people react to are the broad phase's, as a set.
    #[test]
    fn nearest_points_equal_broad_phase_projection() {
        let w = World::apartment();
        let mut mailbox = Mailbox::new(&w.static_grid);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(8);
        for _ in 0..2_000 {
            let p = Vector::new(rng.random_range(-0.5..12.5), rng.random_range(-0.5..9.5));
            let mut got = Vec::new();
            w.static_grid.nearest_points(p, 1.0, &mut mailbox, &mut got);
            let filter = QueryFilter::default().predicate(&is_static);
            let mut want: Vec<(f64, f64)> = w
                .physics
                .intersect_shape(Pose::from_translation(p), &Ball::new(1.0), filter)
                .map(|(_, c)| {
                    let q = c.shape().project_point(c.position(), p, true).point;
                    (q.x as f64, q.y as f64)
                })
                .filter(|q| (q.0 - p.x as f64).powi(2) + (q.1 - p.y as f64).powi(2) <= 1.0)
                .collect();
            got.sort_by(|a, b| a.partial_cmp(b).unwrap());
            want.sort_by(|a, b| a.partial_cmp(b).unwrap());
            assert_eq!(got, want, "at {p:?}");
        }
    }
}
