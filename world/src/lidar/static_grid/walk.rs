//! One ray through the [`StaticGrid`]: the cells it crosses, in order (Amanatides & Woo 1987,
//! "A fast voxel traversal algorithm"), testing only the solids listed in them and stopping as
//! soon as the nearest hit so far lies before the current cell's exit. Each candidate gets
//! parry's `Cuboid::cast_ray` at the collider's pose, the call rapier's BVH query makes per
//! leaf, so the ranges are bit-for-bit those of the broad-phase query.

use rapier2d::prelude::*;

use super::{Mailbox, PAD, StaticGrid};

impl StaticGrid {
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
        mailbox.next_query();
        match self.clip(ray, max_toi) {
            Some((t0, t1)) => self.traverse(ray, max_toi, (t0, t1), mailbox, best),
            None => best,
        }
    }

    /// The ray's parameter interval `(t0, t1)` inside the grid's box (slabs), up to `max_toi`
    /// plus the padding; `None` when it misses the box, where nothing static lies.
    fn clip(&self, ray: &Ray, max_toi: f32) -> Option<(f64, f64)> {
        let (ox, oy) = (ray.origin.x as f64, ray.origin.y as f64);
        let (dx, dy) = (ray.dir.x as f64, ray.dir.y as f64);
        let (gx0, gy0) = self.min;
        let (gx1, gy1) = (
            gx0 + self.nx as f64 * self.cell,
            gy0 + self.ny as f64 * self.cell,
        );
        let mut t0 = 0.0f64;
        let mut t1 = max_toi as f64 + PAD;
        for (o, d, lo, hi) in [(ox, dx, gx0, gx1), (oy, dy, gy0, gy1)] {
            if d == 0.0 {
                if o < lo || o > hi {
                    return None;
                }
            } else {
                let (a, b) = ((lo - o) / d, (hi - o) / d);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t0 > t1 {
            return None;
        }
        Some((t0, t1))
    }

    /// Walks the cells the ray crosses from parameter `t0` to `t1`, lowering `best` (the
    /// nearest hit so far) by every solid listed there.
    fn traverse(
        &self,
        ray: &Ray,
        max_toi: f32,
        (t0, t1): (f64, f64),
        mailbox: &mut Mailbox,
        mut best: Option<f32>,
    ) -> Option<f32> {
        let (ox, oy) = (ray.origin.x as f64, ray.origin.y as f64);
        let (dx, dy) = (ray.dir.x as f64, ray.dir.y as f64);
        let (gx0, gy0) = self.min;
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
            for &k in self.cell_items(j * self.nx + i) {
                if !mailbox.first_visit(k) {
                    continue;
                }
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
                if !advance(&mut i, dx, self.nx) {
                    return best;
                }
                tx += dtx;
            } else {
                if !advance(&mut j, dy, self.ny) {
                    return best;
                }
                ty += dty;
            }
        }
    }
}

/// Moves cell index `k` one cell along direction `d` (up when positive, else down); false when
/// that leaves the `n` cells of the axis.
#[inline]
fn advance(k: &mut usize, d: f64, n: usize) -> bool {
    if d > 0.0 {
        *k += 1;
        *k < n
    } else {
        if *k == 0 {
            return false;
        }
        *k -= 1;
        true
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;
    use rapier2d::prelude::*;

    use super::super::{Mailbox, apartment};
    use crate::physics::ColliderKind;

    fn is_static(_h: ColliderHandle, c: &Collider) -> bool {
        matches!(ColliderKind::of(c), ColliderKind::Static(_))
    }

    /// 20 000 seeded rays from inside and outside the Apartment, every heading, ranges 0.5-15 m:
    /// the grid's hit equals rapier's broad-phase query over the same colliders bit for bit.
    #[test]
    fn grid_cast_equals_rapier_query_bit_for_bit() {
        let (physics, grid) = apartment();
        let mut mailbox = Mailbox::new(&grid);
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
            let want = physics
                .rapier()
                .cast_ray(&ray, max, true, filter)
                .map(|(_, t)| t);
            let got = grid.cast(&ray, max, &mut mailbox);
            assert_eq!(
                got.map(f32::to_bits),
                want.map(f32::to_bits),
                "ray from ({x}, {y}) heading {a} max {max}"
            );
            hits += usize::from(got.is_some());
        }
        assert!(hits > 10_000, "most rays hit something: {hits}");
    }
}
