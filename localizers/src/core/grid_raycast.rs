//! Ray casting on the occupancy grid (Amanatides & Woo's voxel traversal), for the beam model
//! and for synthesising scans from a map in tests.

use super::grid_map::{CellState, OccupancyGrid};

/// Distance in metres from (x, y) along `angle` to the first occupied cell, or `None` when
/// nothing is hit within `max_range`. Unknown cells inside the map do not stop the ray;
/// leaving the map does (returns `None`). A ray starting inside an occupied cell hits at 0.
///
/// A deliberate difference from Nav2: AMCL's `map_calc_range` (map_range.c) stops on
/// `occ_state > -1`, i.e. on unknown cells as well as occupied ones, and at the map's edge
/// (returning the distance so far). Here unknown is not an obstacle: a map's unknown space is
/// space nobody has seen, not a wall, and the simulated LiDAR sees through it (it stops at the
/// real solids behind), so the expected range of a beam is the distance to the first OCCUPIED
/// cell, as in Probabilistic Robotics' beam model.
///
/// The distance is to the boundary of the first occupied cell the ray enters, exact for the
/// grid's geometry (not stepped at a fixed increment).
pub fn cast(map: &OccupancyGrid, x: f64, y: f64, angle: f64, max_range: f64) -> Option<f64> {
    let res = map.resolution();
    let o = map.origin();
    // Work in cell units so the traversal is resolution-free.
    let gx = (x - o.x) / res;
    let gy = (y - o.y) / res;
    let (dy, dx) = angle.sin_cos();
    let mut ix = gx.floor() as i64;
    let mut iy = gy.floor() as i64;
    let (w, h) = (map.width() as i64, map.height() as i64);
    let inside = |ix: i64, iy: i64| ix >= 0 && iy >= 0 && ix < w && iy < h;
    if !inside(ix, iy) {
        return None;
    }
    if map.get(ix, iy) == CellState::Occupied {
        return Some(0.0);
    }
    let step_x: i64 = if dx > 0.0 { 1 } else { -1 };
    let step_y: i64 = if dy > 0.0 { 1 } else { -1 };
    // Parametric distance (in cells) to the first vertical / horizontal boundary, and between
    // consecutive boundaries.
    let t_delta_x = if dx != 0.0 {
        (1.0 / dx).abs()
    } else {
        f64::INFINITY
    };
    let t_delta_y = if dy != 0.0 {
        (1.0 / dy).abs()
    } else {
        f64::INFINITY
    };
    let mut t_max_x = if dx > 0.0 {
        (ix as f64 + 1.0 - gx) * t_delta_x
    } else if dx < 0.0 {
        (gx - ix as f64) * t_delta_x
    } else {
        f64::INFINITY
    };
    let mut t_max_y = if dy > 0.0 {
        (iy as f64 + 1.0 - gy) * t_delta_y
    } else if dy < 0.0 {
        (gy - iy as f64) * t_delta_y
    } else {
        f64::INFINITY
    };
    let max_t = max_range / res;
    loop {
        let t = if t_max_x < t_max_y {
            ix += step_x;
            let t = t_max_x;
            t_max_x += t_delta_x;
            t
        } else {
            iy += step_y;
            let t = t_max_y;
            t_max_y += t_delta_y;
            t
        };
        if t > max_t || !inside(ix, iy) {
            return None;
        }
        if map.get(ix, iy) == CellState::Occupied {
            return Some(t * res);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// A 10 m x 5 m box at 0.1 m with a one-cell wall all round.
    fn room() -> OccupancyGrid {
        OccupancyGrid::walled_room(100, 50, 0.1)
    }

    #[test]
    fn axis_aligned_rays_hit_the_cell_faces() {
        let m = room();
        // From (2.05, 2.05) the right wall's inner face is at x = 9.9.
        let r = cast(&m, 2.05, 2.05, 0.0, 20.0).unwrap();
        assert!((r - 7.85).abs() < 1e-9, "{r}");
        let up = cast(&m, 2.05, 2.05, FRAC_PI_2, 20.0).unwrap();
        assert!((up - 2.85).abs() < 1e-9, "{up}");
        let left = cast(&m, 2.05, 2.05, std::f64::consts::PI, 20.0).unwrap();
        assert!((left - 1.95).abs() < 1e-9, "{left}");
    }

    #[test]
    fn diagonal_ray_and_max_range() {
        let m = room();
        // 45 degrees from (1.0, 1.0): the top wall face y = 4.9 is reached at 3.9 * sqrt 2.
        let r = cast(&m, 1.0, 1.0, std::f64::consts::FRAC_PI_4, 20.0).unwrap();
        assert!((r - 3.9 * 2f64.sqrt()).abs() < 1e-9, "{r}");
        assert_eq!(cast(&m, 2.05, 2.05, 0.0, 5.0), None);
        assert_eq!(cast(&m, 0.05, 0.05, 0.0, 5.0), Some(0.0));
        assert_eq!(cast(&m, -1.0, 0.05, 0.0, 5.0), None);
    }
}
