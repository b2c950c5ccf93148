//! Path planning for the robot: A* on the occupancy grid inflated by the robot's radius, then
//! string-pulled to the few waypoints a pure-pursuit follower wants.
//!
//! A cell is passable when its clearance (distance from its centre to the nearest blocked
//! cell's edge, from the exact distance transform) is at least the inflation radius. Unknown
//! cells block, as they do for Nav2's global costmap by default. Search is 8-connected with
//! the octile heuristic (admissible and consistent, so paths are shortest on the grid) and
//! ties broken by cell index, so the same grid always yields the same path.

use world::grid::astar;
use world::{OccupancyGrid, Pose2};

use super::clearance::squared_distance_cells;
use crate::error::RobotError;

/// A grid prepared for planning with one inflation radius.
#[derive(Debug, Clone)]
pub struct Planner {
    width: usize,
    height: usize,
    resolution: f64,
    origin: Pose2,
    passable: Vec<bool>,
    inflation: f64,
}

impl Planner {
    /// Prepares `grid` for a robot needing `inflation` metres of clearance (its footprint's
    /// radius plus a margin).
    pub fn new(grid: &OccupancyGrid, inflation: f64) -> Result<Planner, RobotError> {
        if !(inflation.is_finite() && inflation >= 0.0) {
            return Err(RobotError::invalid(
                "<planner>",
                "inflation",
                "a radius >= 0 m",
                inflation,
            ));
        }
        if grid.width == 0 || grid.height == 0 || grid.data.len() != grid.width * grid.height {
            return Err(RobotError::invalid(
                "<planner>",
                "grid",
                "a non-empty grid with width * height cells",
                format!(
                    "{} x {} with {} cells",
                    grid.width,
                    grid.height,
                    grid.data.len()
                ),
            ));
        }
        let res = grid.resolution;
        let passable = squared_distance_cells(grid, false, true)
            .into_iter()
            .map(|d2| d2.sqrt() * res - 0.5 * res >= inflation)
            .collect();
        Ok(Planner {
            width: grid.width,
            height: grid.height,
            resolution: res,
            origin: grid.origin,
            passable,
            inflation,
        })
    }

    /// The inflation radius, m.
    pub fn inflation(&self) -> f64 {
        self.inflation
    }

    /// The cell containing a world point, if inside the grid.
    pub fn cell(&self, x: f64, y: f64) -> Option<usize> {
        let (s, c) = self.origin.yaw.sin_cos();
        let (dx, dy) = (x - self.origin.x, y - self.origin.y);
        let gx = (c * dx + s * dy) / self.resolution;
        let gy = (-s * dx + c * dy) / self.resolution;
        if gx < 0.0 || gy < 0.0 {
            return None;
        }
        let (cx, cy) = (gx.floor() as usize, gy.floor() as usize);
        (cx < self.width && cy < self.height).then_some(cy * self.width + cx)
    }

    /// World coordinates of a cell's centre.
    pub fn center(&self, idx: usize) -> (f64, f64) {
        let gx = ((idx % self.width) as f64 + 0.5) * self.resolution;
        let gy = ((idx / self.width) as f64 + 0.5) * self.resolution;
        self.origin.transform_point(gx, gy)
    }

    /// Whether the robot's centre may be at `(x, y)`.
    pub fn is_passable(&self, x: f64, y: f64) -> bool {
        self.cell(x, y).is_some_and(|i| self.passable[i])
    }

    /// Number of cells in the grid.
    pub fn cell_count(&self) -> usize {
        self.passable.len()
    }

    /// Indices of all passable cells, in index order.
    pub fn passable_cells(&self) -> Vec<usize> {
        (0..self.passable.len())
            .filter(|&i| self.passable[i])
            .collect()
    }

    /// The 8-neighbours of a cell with their step lengths in cells; diagonals only when both
    /// orthogonal cells are passable too (no cutting corners).
    pub(crate) fn neighbours(&self, idx: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        astar::neighbours(
            self.width,
            self.height,
            move |x, y| self.passable[y * self.width + x],
            idx,
        )
    }

    /// The passable cell nearest to `(x, y)` within `search` metres, preferring the point's own.
    pub fn nearest_passable(&self, x: f64, y: f64, search: f64) -> Option<usize> {
        if let Some(i) = self.cell(x, y).filter(|&i| self.passable[i]) {
            return Some(i);
        }
        let (cx, cy) = self.grid_coords(x, y);
        let r = (search / self.resolution).ceil() as i64;
        let mut best: Option<(f64, usize)> = None;
        for gy in (cy - r).max(0)..=(cy + r).min(self.height as i64 - 1) {
            for gx in (cx - r).max(0)..=(cx + r).min(self.width as i64 - 1) {
                let i = (gy * self.width as i64 + gx) as usize;
                if !self.passable[i] {
                    continue;
                }
                let (px, py) = self.center(i);
                let d = (px - x).hypot(py - y);
                if d <= search && best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, i));
                }
            }
        }
        best.map(|b| b.1)
    }

    fn grid_coords(&self, x: f64, y: f64) -> (i64, i64) {
        let (s, c) = self.origin.yaw.sin_cos();
        let (dx, dy) = (x - self.origin.x, y - self.origin.y);
        (
            ((c * dx + s * dy) / self.resolution).floor() as i64,
            ((-s * dx + c * dy) / self.resolution).floor() as i64,
        )
    }

    /// A shortest collision-free path from `start` to `goal` as waypoints (world frame, the
    /// start excluded, ending at `goal` or, when the goal itself is too close to a wall, at the
    /// nearest passable cell within 0.5 m of it). `None` when unreachable.
    pub fn plan(&self, start: (f64, f64), goal: (f64, f64)) -> Option<Vec<(f64, f64)>> {
        let s = self.nearest_passable(start.0, start.1, 0.5)?;
        let t = self.nearest_passable(goal.0, goal.1, 0.5)?;
        let cells = self.search(s, t)?;
        let mut out = self.string_pull(start, &cells);
        let end = if self.cell(goal.0, goal.1) == Some(t) {
            goal
        } else {
            self.center(t)
        };
        match out.last_mut() {
            Some(last) => *last = end,
            None => out.push(end),
        }
        Some(out)
    }

    /// A* from cell `s` to cell `t` (`world::grid::astar`); the cells of the path including
    /// both ends.
    fn search(&self, s: usize, t: usize) -> Option<Vec<usize>> {
        astar::astar(
            self.width,
            self.height,
            |x, y| self.passable[y * self.width + x],
            s,
            t,
        )
    }

    /// Greedy line-of-sight shortcutting: from each anchor, jump to the farthest path cell
    /// still visible through passable cells.
    fn string_pull(&self, start: (f64, f64), cells: &[usize]) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let mut anchor = start;
        let mut i = 0;
        while i + 1 < cells.len() {
            let mut j = i + 1;
            while j + 1 < cells.len() && self.line_of_sight(anchor, self.center(cells[j + 1])) {
                j += 1;
            }
            anchor = self.center(cells[j]);
            out.push(anchor);
            i = j;
        }
        out
    }

    /// Whether every point of the segment (sampled at a quarter cell) is passable.
    pub fn line_of_sight(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let n = (len / (0.25 * self.resolution)).ceil().max(1.0) as usize;
        (0..=n).all(|k| {
            let t = k as f64 / n as f64;
            self.is_passable(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
        })
    }
}

/// One-shot planning: [`Planner::new`] then [`Planner::plan`].
pub fn plan_path(
    grid: &OccupancyGrid,
    start: (f64, f64),
    goal: (f64, f64),
    inflation: f64,
) -> Result<Option<Vec<(f64, f64)>>, RobotError> {
    Ok(Planner::new(grid, inflation)?.plan(start, goal))
}
