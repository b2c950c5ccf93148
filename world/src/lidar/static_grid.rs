//! A uniform grid over the map's static solids (walls, furniture, imported map cell runs) for
//! the LiDAR: a ray walks the grid cells it crosses in order ([`walk`]) and tests only the
//! solids listed in those cells; the people's wall forces ask it for the nearest points of
//! the solids around them. Each candidate is tested with parry's own `Cuboid` queries at the
//! collider's pose, the very calls rapier's broad-phase queries make per leaf, so the answers
//! are bit-for-bit theirs; only the search for candidates changed. The solids never move (the
//! world never edits them), so the grid is built once, with the world.

use rapier2d::parry::shape::Cuboid;
use rapier2d::prelude::*;

mod walk;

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

/// Per-query scratch: which solids this query (one ray, one neighbourhood) already tested (a
/// solid spans many cells).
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

    /// Starts a new query: every solid counts as untested again.
    fn next_query(&mut self) {
        self.ray = self.ray.wrapping_add(1);
        if self.ray == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.ray = 1;
        }
    }

    /// True the first time solid `k` is met in this query (and marks it met).
    #[inline]
    fn first_visit(&mut self, k: u32) -> bool {
        let stamp = &mut self.stamp[k as usize];
        if *stamp == self.ray {
            return false;
        }
        *stamp = self.ray;
        true
    }
}

/// The static solids sorted for binning: the cuboids with their padded bounding boxes
/// `(x0, y0, x1, y1)` and corners, and the other shapes.
struct Sorted {
    solids: Vec<(Cuboid, Pose)>,
    corners: Vec<[(f64, f64); 4]>,
    others: Vec<(SharedShape, Pose)>,
    boxes: Vec<(f64, f64, f64, f64)>,
}

/// The colliders `handles` of `colliders`, sorted into cuboids and others.
fn sort(colliders: &ColliderSet, handles: &[ColliderHandle]) -> Sorted {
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
                corners
                    .push([(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)].map(|(x, y)| {
                        (cs * x - sn * y + t.x as f64, sn * x + cs * y + t.y as f64)
                    }));
                solids.push((*cub, pose));
            }
            None => others.push((c.shared_shape().clone(), *c.position())),
        }
    }
    Sorted {
        solids,
        corners,
        others,
        boxes,
    }
}

/// The box `(x0, y0, x1, y1)` around every one of `boxes` (the unit square when there are
/// none).
fn bounds(boxes: &[(f64, f64, f64, f64)]) -> (f64, f64, f64, f64) {
    let (mut x0, mut y0, mut x1, mut y1) = (0.0f64, 0.0f64, 1.0f64, 1.0f64);
    if let Some(first) = boxes.first() {
        (x0, y0, x1, y1) = *first;
        for b in boxes {
            x0 = x0.min(b.0);
            y0 = y0.min(b.1);
            x1 = x1.max(b.2);
            y1 = y1.max(b.3);
        }
    }
    (x0, y0, x1, y1)
}

/// A grid's cell layout: origin, cell edge and cells per axis.
#[derive(Clone, Copy)]
struct Layout {
    min: (f64, f64),
    cell: f64,
    nx: usize,
    ny: usize,
}

impl Layout {
    /// Cells of at least [`CELL`] over `(x0, y0, x1, y1)`, at most [`MAX_CELLS_PER_AXIS`]
    /// along the longer side.
    fn over((x0, y0, x1, y1): (f64, f64, f64, f64)) -> Layout {
        let span = (x1 - x0).max(y1 - y0);
        let cell = CELL.max(span / MAX_CELLS_PER_AXIS as f64);
        let nx = (((x1 - x0) / cell).ceil() as usize).max(1);
        let ny = (((y1 - y0) / cell).ceil() as usize).max(1);
        Layout {
            min: (x0, y0),
            cell,
            nx,
            ny,
        }
    }

    /// Calls `f(c)` for every cell `c` (row-major index) the box `b` overlaps.
    fn each_cell(self, b: &(f64, f64, f64, f64), mut f: impl FnMut(usize)) {
        let range = |lo: f64, hi: f64, o: f64, n: usize| {
            let a = (((lo - o) / self.cell).floor().max(0.0) as usize).min(n - 1);
            let b = (((hi - o) / self.cell).floor().max(0.0) as usize).min(n - 1);
            a..=b
        };
        for j in range(b.1, b.3, self.min.1, self.ny) {
            for i in range(b.0, b.2, self.min.0, self.nx) {
                f(j * self.nx + i);
            }
        }
    }

    /// The CSR lists `(start, items)` of which of `boxes` overlap which cell.
    fn bin(self, boxes: &[(f64, f64, f64, f64)]) -> (Vec<u32>, Vec<u32>) {
        let mut count = vec![0u32; self.nx * self.ny + 1];
        for b in boxes {
            self.each_cell(b, |c| count[c + 1] += 1);
        }
        for c in 1..count.len() {
            count[c] += count[c - 1];
        }
        let start = count.clone();
        let mut fill = count;
        let mut items = vec![0u32; *start.last().unwrap_or(&0) as usize];
        for (k, b) in boxes.iter().enumerate() {
            self.each_cell(b, |c| {
                items[fill[c] as usize] = k as u32;
                fill[c] += 1;
            });
        }
        (start, items)
    }
}

/// The bounding box `[x0, y0, x1, y1]` of a polygon.
fn polygon_bounds(poly: &[(f64, f64); 4]) -> [f64; 4] {
    let (mut x0, mut y0, mut x1, mut y1) = (poly[0].0, poly[0].1, poly[0].0, poly[0].1);
    for &(x, y) in &poly[1..] {
        (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
    }
    [x0, y0, x1, y1]
}

impl StaticGrid {
    /// Bins the colliders `handles` of `colliders` (the map's static solids).
    pub(crate) fn build(colliders: &ColliderSet, handles: &[ColliderHandle]) -> Self {
        let Sorted {
            solids,
            corners,
            others,
            boxes,
        } = sort(colliders, handles);
        let layout = Layout::over(bounds(&boxes));
        let (start, items) = layout.bin(&boxes);
        let corner_bounds = corners.iter().map(polygon_bounds).collect();
        StaticGrid {
            solids,
            corners,
            corner_bounds,
            others,
            min: layout.min,
            cell: layout.cell,
            nx: layout.nx,
            ny: layout.ny,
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

    /// The solids listed in cell `c` (row-major index).
    fn cell_items(&self, c: usize) -> &[u32] {
        &self.items[self.start[c] as usize..self.start[c + 1] as usize]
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
        mailbox.next_query();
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
                for &k in self.cell_items(j * self.nx + i) {
                    if !mailbox.first_visit(k) {
                        continue;
                    }
                    let (cub, pose) = &self.solids[k as usize];
                    keep(cub.project_point(pose, p, true));
                }
            }
        }
    }
}

/// The Apartment's physics and the grid of its static solids, for the LiDAR's tests.
#[cfg(test)]
pub(super) fn apartment() -> (crate::physics::Physics, StaticGrid) {
    use crate::map::MapSpec;
    use crate::physics::{Physics, WorldConfig};
    let physics = Physics::new(&MapSpec::apartment(), WorldConfig::default()).unwrap();
    let grid = StaticGrid::build(&physics.rapier().colliders, physics.static_colliders());
    (physics, grid)
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;
    use rapier2d::parry::shape::Ball;
    use rapier2d::prelude::*;

    use super::{Mailbox, apartment};
    use crate::physics::ColliderKind;

    fn is_static(_h: ColliderHandle, c: &Collider) -> bool {
        matches!(ColliderKind::of(c), ColliderKind::Static(_))
    }

    /// The wall points the people react to are the broad phase's, as a set.
    #[test]
    fn nearest_points_equal_broad_phase_projection() {
        let (physics, grid) = apartment();
        let mut mailbox = Mailbox::new(&grid);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(8);
        for _ in 0..2_000 {
            let p = Vector::new(rng.random_range(-0.5..12.5), rng.random_range(-0.5..9.5));
            let mut got = Vec::new();
            grid.nearest_points(p, 1.0, &mut mailbox, &mut got);
            let filter = QueryFilter::default().predicate(&is_static);
            let mut want: Vec<(f64, f64)> = physics
                .rapier()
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
