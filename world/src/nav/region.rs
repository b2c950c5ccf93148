//! [`NavGrid::region`]: the free space a disc can reach from a cell, so that goals drawn in it
//! are reachable by construction (a random tour's goals, the robot's and people's).

use std::collections::VecDeque;

use super::navgrid::NavGrid;

impl NavGrid {
    /// Every cell a disc of radius `r` can reach from `(cx, cy)` moving between 4-neighbours
    /// where it fits, the start included, in row-major order (bottom row first). Empty when the
    /// disc does not fit at the start. A 4-connected chain of passable cells is a path for the
    /// planner too, so every cell of the region can be planned to.
    pub fn region(&self, cx: usize, cy: usize, r: f64) -> Vec<(usize, usize)> {
        if cx >= self.width || cy >= self.height || !self.passable(cx, cy, r) {
            return Vec::new();
        }
        let mut seen = vec![false; self.width * self.height];
        let mut cells = Vec::new();
        self.flood((cx, cy), r, &mut seen, &mut cells);
        cells.sort_unstable_by_key(|&(x, y)| (y, x));
        cells
    }

    /// The number of cells of the largest connected region where a disc of radius `r` fits
    /// (0 when it fits nowhere): whether a map has room for a robot to drive at all.
    pub fn largest_region_cells(&self, r: f64) -> usize {
        let mut seen = vec![false; self.width * self.height];
        let mut cells = Vec::new();
        let mut largest = 0;
        for (x, y) in self.passable_iter(r) {
            if seen[y * self.width + x] {
                continue;
            }
            cells.clear();
            self.flood((x, y), r, &mut seen, &mut cells);
            largest = largest.max(cells.len());
        }
        largest
    }

    /// Breadth-first fill of the passable cells 4-connected to passable `start`, marking them
    /// in `seen` and listing them in `cells`.
    fn flood(
        &self,
        start: (usize, usize),
        r: f64,
        seen: &mut [bool],
        cells: &mut Vec<(usize, usize)>,
    ) {
        let mut queue = VecDeque::from([start]);
        seen[start.1 * self.width + start.0] = true;
        while let Some((x, y)) = queue.pop_front() {
            cells.push((x, y));
            let mut visit = |nx: usize, ny: usize| {
                let i = ny * self.width + nx;
                if !seen[i] && self.passable(nx, ny, r) {
                    seen[i] = true;
                    queue.push_back((nx, ny));
                }
            };
            if x > 0 {
                visit(x - 1, y);
            }
            if x + 1 < self.width {
                visit(x + 1, y);
            }
            if y > 0 {
                visit(x, y - 1);
            }
            if y + 1 < self.height {
                visit(x, y + 1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::{Obstacle, Rect};

    use super::*;

    /// A 4 m x 2 m box split by a wall at x = 2 with no gap: two regions.
    fn split() -> NavGrid {
        let wall = |x0, y0, x1, y1| Obstacle::from_rect(&Rect::new(x0, y0, x1, y1));
        let obstacles = vec![
            wall(-0.1, -0.1, 4.1, 0.0),
            wall(-0.1, 2.0, 4.1, 2.1),
            wall(-0.1, -0.1, 0.0, 2.1),
            wall(4.0, -0.1, 4.1, 2.1),
            wall(1.95, 0.0, 2.05, 2.0),
        ];
        NavGrid::build(&obstacles, &Rect::new(-0.1, -0.1, 4.1, 2.1), 0.1)
    }

    #[test]
    fn a_wall_splits_the_free_space_into_two_regions() {
        let g = split();
        let (lx, ly) = g.cell(1.0, 1.0).unwrap();
        let (rx, ry) = g.cell(3.0, 1.0).unwrap();
        let left = g.region(lx, ly, 0.2);
        let right = g.region(rx, ry, 0.2);
        assert!(!left.is_empty() && !right.is_empty());
        assert!(left.iter().all(|&(x, y)| g.center(x, y).0 < 2.0));
        assert!(right.iter().all(|&(x, y)| g.center(x, y).0 > 2.0));
        // Both halves together are every passable cell.
        assert_eq!(left.len() + right.len(), g.passable_count(0.2));
        assert_eq!(g.largest_region_cells(0.2), left.len().max(right.len()));
        assert_eq!(g.largest_region_cells(5.0), 0);
        // Inside a wall: no region.
        let (wx, wy) = g.cell(2.0, 1.0).unwrap();
        assert!(g.region(wx, wy, 0.2).is_empty());
    }
}
