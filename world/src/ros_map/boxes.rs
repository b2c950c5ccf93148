//! Merging occupied cells into few rectangles: horizontal runs per row, then runs with the same
//! column span in consecutive rows grow into one rectangle. Every occupied cell is covered by
//! exactly one rectangle and no free or unknown cell by any.

use crate::grid::{OCCUPIED, OccupancyGrid};

/// Rectangles of occupied cells as `(col0, row0, col1, row1)`, inclusive, grid rows bottom
/// first, in a deterministic order (by top row, then column).
pub fn merge_occupied(grid: &OccupancyGrid) -> Vec<(usize, usize, usize, usize)> {
    merge_cells(grid, |v| v == OCCUPIED)
}

/// Rectangles covering exactly the cells whose value satisfies `solid`.
pub fn merge_cells(
    grid: &OccupancyGrid,
    solid: impl Fn(i8) -> bool,
) -> Vec<(usize, usize, usize, usize)> {
    let is_solid = |c: usize, r: usize| grid.get(c, r).is_some_and(&solid);
    let mut done = Vec::new();
    // Open rectangles: (col0, col1, row0), extended while the next row has the same run.
    let mut open: Vec<(usize, usize, usize)> = Vec::new();
    for row in 0..=grid.height {
        let mut runs = Vec::new();
        if row < grid.height {
            let mut col = 0;
            while col < grid.width {
                if is_solid(col, row) {
                    let start = col;
                    while col < grid.width && is_solid(col, row) {
                        col += 1;
                    }
                    runs.push((start, col - 1));
                } else {
                    col += 1;
                }
            }
        }
        let mut next_open = Vec::with_capacity(runs.len());
        for &(c0, c1, r0) in &open {
            if runs.contains(&(c0, c1)) {
                next_open.push((c0, c1, r0));
            } else {
                done.push((c0, r0, c1, row - 1));
            }
        }
        for &(c0, c1) in &runs {
            if !next_open.iter().any(|&(a, b, _)| (a, b) == (c0, c1)) {
                next_open.push((c0, c1, row));
            }
        }
        next_open.sort_unstable();
        open = next_open;
    }
    done
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose2;
    use crate::grid::{FREE, UNKNOWN};

    #[test]
    fn rectangles_cover_exactly_the_occupied_cells() {
        // An L shape, a lone cell, and unknown cells that must stay uncovered.
        let mut g = OccupancyGrid::filled(6, 4, 1.0, Pose2::default(), FREE);
        for (c, r) in [
            (0, 0),
            (1, 0),
            (2, 0),
            (0, 1),
            (1, 1),
            (2, 1),
            (0, 2),
            (5, 3),
        ] {
            g.set(c, r, OCCUPIED);
        }
        g.set(4, 0, UNKNOWN);
        let rects = merge_occupied(&g);
        let mut cover = [0; 24];
        for &(c0, r0, c1, r1) in &rects {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    cover[r * 6 + c] += 1;
                }
            }
        }
        for r in 0..4 {
            for c in 0..6 {
                let want = usize::from(g.is_occupied(c, r));
                assert_eq!(cover[r * 6 + c], want, "cell ({c}, {r})");
            }
        }
        assert_eq!(rects.len(), 3, "{rects:?}"); // 3x2 block, the (0,2) cell, the lone cell
    }
}
