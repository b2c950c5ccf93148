//! Resampling an occupancy grid to another cell size, for `locbench map export --resolution`
//! on a map imported at a different one.
//!
//! The rule, per coarse cell, over the fine cells whose CENTRES lie inside it (or, when none
//! does because the new cells are smaller, the one fine cell under the coarse cell's centre):
//! - occupied if any of them is occupied (a thin wall must survive coarsening, as map_server
//!   users expect of a costmap source);
//! - else free if more than half of them are free;
//! - else unknown (a tie between free and unknown stays unknown: never claim knowledge the map
//!   does not have).
//!
//! Scale-mode values strictly between 0 and 100 count as neither free nor occupied (unknown).
//! The coarse grid keeps the fine grid's origin and covers at least its extent.

use super::occupancy::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
use crate::error::WorldError;

/// `grid` resampled to cells of `resolution` metres by the rule in the module comment.
pub fn resample(grid: &OccupancyGrid, resolution: f64) -> Result<OccupancyGrid, WorldError> {
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(WorldError::invalid(
            "<resample>",
            "resolution",
            "a cell size > 0 metres",
            resolution.to_string(),
        ));
    }
    let fine = grid.resolution;
    let cells = |n: usize| (((n as f64 * fine) / resolution) - 1e-9).ceil().max(1.0) as usize;
    let (w, h) = (cells(grid.width), cells(grid.height));
    // Tallies per coarse cell: (fine cells, free, occupied).
    let mut tally = vec![(0u32, 0u32, 0u32); w * h];
    for fy in 0..grid.height {
        let cy = (((fy as f64 + 0.5) * fine / resolution).floor() as usize).min(h - 1);
        for fx in 0..grid.width {
            let cx = (((fx as f64 + 0.5) * fine / resolution).floor() as usize).min(w - 1);
            let t = &mut tally[cy * w + cx];
            t.0 += 1;
            match grid.data[fy * grid.width + fx] {
                FREE => t.1 += 1,
                OCCUPIED => t.2 += 1,
                _ => {}
            }
        }
    }
    let mut out = OccupancyGrid::filled(w, h, resolution, grid.origin, UNKNOWN);
    for cy in 0..h {
        for cx in 0..w {
            let (n, free, occupied) = tally[cy * w + cx];
            let v = if n == 0 {
                // Finer than the source: the fine cell under this cell's centre.
                let fx =
                    (((cx as f64 + 0.5) * resolution / fine).floor() as usize).min(grid.width - 1);
                let fy =
                    (((cy as f64 + 0.5) * resolution / fine).floor() as usize).min(grid.height - 1);
                match grid.data[fy * grid.width + fx] {
                    v @ (FREE | OCCUPIED) => v,
                    _ => UNKNOWN,
                }
            } else if occupied > 0 {
                OCCUPIED
            } else if 2 * free > n {
                FREE
            } else {
                UNKNOWN
            };
            out.data[cy * w + cx] = v;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose2;

    /// A grid from rows written top first (`#` occupied, `.` free, `?`
    /// unknown).
    fn grid(rows: &[&str], res: f64) -> OccupancyGrid {
        let (w, h) = (rows[0].len(), rows.len());
        let mut g = OccupancyGrid::filled(w, h, res, Pose2::new(1.0, 2.0, 0.0), FREE);
        for (i, row) in rows.iter().enumerate() {
            for (c, ch) in row.chars().enumerate() {
                let v = match ch {
                    '#' => OCCUPIED,
                    '?' => UNKNOWN,
                    _ => FREE,
                };
                g.set(c, h - 1 - i, v);
            }
        }
        g
    }

    #[test]
    fn any_occupied_wins_then_a_free_majority_else_unknown() {
        // 2x2 blocks, left to right: one wall cell; 3 free + 1 unknown; 2 free + 2 unknown
        // (tie); 1 free + 3 unknown. Then a partial block of 2 free fine cells (9 columns).
        let g = grid(&["#...?.??.", "...??.?.."], 0.05);
        let c = resample(&g, 0.10).unwrap();
        assert_eq!((c.width, c.height, c.resolution), (5, 1, 0.10));
        assert_eq!(c.origin, g.origin);
        assert_eq!(c.data, vec![OCCUPIED, FREE, UNKNOWN, UNKNOWN, FREE]);
    }

    #[test]
    fn finer_cells_copy_the_cell_under_their_centre() {
        let g = grid(&["#?", ".."], 0.10);
        let f = resample(&g, 0.05).unwrap();
        assert_eq!((f.width, f.height), (4, 4));
        let top = &f.data[3 * 4..];
        assert_eq!(top, &[OCCUPIED, OCCUPIED, UNKNOWN, UNKNOWN]);
        assert_eq!(f.count(FREE), 8);
    }

    #[test]
    fn same_resolution_is_the_identity_and_bad_sizes_are_refused() {
        let g = grid(&["#.?.", "?.#."], 0.05);
        assert_eq!(resample(&g, 0.05).unwrap(), g);
        for bad in [0.0, -0.1, f64::NAN] {
            let e = resample(&g, bad).unwrap_err().to_string();
            assert!(
                e.contains("resolution: expected a cell size > 0 metres"),
                "{e}"
            );
        }
    }
}
