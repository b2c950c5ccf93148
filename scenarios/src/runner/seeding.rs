//! Seeded initial beliefs for global runs: particles in exact twin pairs, so that every
//! hypothesis has its look-alike from the first step (the chapter's twin rooms).
//!
//! Two symmetries of the Apartment (world/tests/symmetry.rs): rooms A and C are mirror images
//! about x = 6, and translates of each other by (+8, 0) except for the doorway (10 cm further
//! east in C). Only the translation makes a LiDAR ambiguous: from a mirrored pose the scan is
//! the mirror image (beam i reads what beam -i reads at the twin), which a likelihood model
//! tells apart unless the view is itself symmetric; from a translated pose it is the same
//! scan, beam for beam, but for the beams that pass through the doorway.

use localizers::{CellState, OccupancyGrid, Pose2 as LPose};
use rand::RngExt;
use rand_xoshiro::Xoshiro256PlusPlus;

/// Clearance of seeded particles from occupied and unknown cells, metres: a robot's centre is
/// never closer to a wall than its radius (Rusty: 0.18 m), and coarse grids refuse particles
/// in cells that touch a wall.
pub const SEED_CLEARANCE_M: f64 = 0.2;

/// True when every cell within the square of half-side [`SEED_CLEARANCE_M`] around `(x, y)`
/// is free.
pub fn clear_at(map: &OccupancyGrid, x: f64, y: f64) -> bool {
    let r = SEED_CLEARANCE_M;
    let (x0, y0) = map.world_to_cell(x - r, y - r);
    let (x1, y1) = map.world_to_cell(x + r, y + r);
    (y0..=y1).all(|iy| (x0..=x1).all(|ix| map.get(ix, iy) == CellState::Free))
}

/// `n` particles (rounded down to pairs) in pairs `(p, twin(p))`: `p` uniform over the free
/// cells (uniform position in the cell, uniform heading), kept only when both `p` and its twin
/// are clear of walls. Gives up after `100 n` draws (a map with no twin space returns fewer).
fn twin_pairs(
    map: &OccupancyGrid,
    n: u32,
    rng: &mut Xoshiro256PlusPlus,
    twin: impl Fn(LPose) -> LPose,
) -> Vec<LPose> {
    let free = map.free_cells();
    let mut out = Vec::with_capacity(n as usize);
    let res = map.resolution();
    let o = map.origin();
    let mut tries = 0u64;
    while out.len() + 1 < n as usize && !free.is_empty() && tries < 100 * u64::from(n) {
        tries += 1;
        let (cx, cy) = free[rng.random_range(0..free.len())];
        let x = o.x + (f64::from(cx) + rng.random::<f64>()) * res;
        let y = o.y + (f64::from(cy) + rng.random::<f64>()) * res;
        let th = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let p = LPose::new(x, y, th);
        let q = twin(p);
        if !(clear_at(map, p.x, p.y) && clear_at(map, q.x, q.y)) {
            continue;
        }
        out.push(p);
        out.push(q);
    }
    out
}

/// Mirrored particle pairs over the free cells of `map`: (x, y, th) and (2a - x, y, pi - th),
/// both free; `n` particles in all.
pub fn mirrored_pairs(
    map: &OccupancyGrid,
    axis_x: f64,
    n: u32,
    rng: &mut Xoshiro256PlusPlus,
) -> Vec<LPose> {
    twin_pairs(map, n, rng, |p| {
        LPose::new(
            2.0 * axis_x - p.x,
            p.y,
            localizers::normalize_angle(std::f64::consts::PI - p.theta),
        )
    })
}

/// Translated particle pairs over the free cells of `map`: (x, y, th) and (x + dx, y + dy, th),
/// both free; `n` particles in all.
pub fn translated_pairs(
    map: &OccupancyGrid,
    dx: f64,
    dy: f64,
    n: u32,
    rng: &mut Xoshiro256PlusPlus,
) -> Vec<LPose> {
    twin_pairs(map, n, rng, |p| LPose::new(p.x + dx, p.y + dy, p.theta))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// A 4 x 2 m box (0.1 m cells) with a wall column at x in [0.5, 0.6).
    fn box_with_wall() -> OccupancyGrid {
        let (w, h) = (40, 20);
        let cells = (0..w * h)
            .map(|i| {
                if i % w == 5 {
                    CellState::Occupied
                } else {
                    CellState::Free
                }
            })
            .collect();
        OccupancyGrid::new(w, h, 0.1, 0.0, 0.0, cells).unwrap()
    }

    #[test]
    fn mirrored_pairs_are_exact_mirrors_in_free_space() {
        // The wall's mirror image about x = 2 is free: every pair must be an exact mirror and
        // keep 0.2 m from the wall (and from the grid's edge, which reads as unknown) on both
        // sides.
        let map = box_with_wall();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        let p = mirrored_pairs(&map, 2.0, 200, &mut rng);
        assert_eq!(p.len(), 200);
        for pair in p.chunks(2) {
            let (a, b) = (pair[0], pair[1]);
            assert!((a.x + b.x - 4.0).abs() < 1e-12 && a.y == b.y);
            assert!(
                localizers::normalize_angle(a.theta + b.theta - std::f64::consts::PI).abs() < 1e-9
            );
            assert!(clear_at(&map, a.x, a.y) && clear_at(&map, b.x, b.y));
            for p in [a, b] {
                assert!(p.x < 0.3 || p.x > 0.75, "{p:?}");
            }
        }
    }

    #[test]
    fn translated_pairs_are_exact_translates_in_free_space() {
        // Shift (+1.5, 0): the first of each pair must lie where both it and its shift are
        // clear: x in [0.2, 2.3] (the grid's right edge), never within 0.2 m of the wall at
        // [0.5, 0.6) nor of the wall's pre-image [-1.0, -0.9) (outside the grid anyway).
        let map = box_with_wall();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(4);
        let p = translated_pairs(&map, 1.5, 0.0, 300, &mut rng);
        assert_eq!(p.len(), 300);
        let mut left_of_wall = 0;
        for pair in p.chunks(2) {
            let (a, b) = (pair[0], pair[1]);
            assert!((b.x - a.x - 1.5).abs() < 1e-12, "{a:?} {b:?}");
            assert_eq!((b.y, b.theta), (a.y, a.theta), "{a:?} {b:?}");
            assert!(clear_at(&map, a.x, a.y) && clear_at(&map, b.x, b.y));
            // The twin keeps clear of the wall too: a in [0.3 - 1.5, 0.8 - 1.5) is impossible.
            assert!(a.x >= 0.2 && a.x <= 2.3, "{a:?}");
            assert!(
                !(0.3..0.8).contains(&a.x) && !(0.3..0.8).contains(&b.x),
                "{a:?} {b:?}"
            );
            left_of_wall += usize::from(a.x < 0.3);
        }
        // x in [0.2, 0.3) is 0.1 of the ~1.6 m of admissible width: a few pairs, not none.
        assert!(left_of_wall > 0 && left_of_wall < 30, "{left_of_wall}");
    }

    #[test]
    fn no_twin_space_gives_up_with_what_it_found() {
        // Shifting a 4 m wide grid by 5 m leaves no pair clear: none, after 100 n draws.
        let map = box_with_wall();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
        assert!(translated_pairs(&map, 5.0, 0.0, 50, &mut rng).is_empty());
    }
}
