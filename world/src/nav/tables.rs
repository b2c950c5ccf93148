//! `WalkerTables`: what the planner precomputes once per grid (door state) and walker radius,
//! so a new goal costs neither a scan of the grid nor an A* flood of the start room.

use super::landmarks::Landmarks;
use super::navgrid::NavGrid;

/// Extra clearance (beyond the radius) asked of random goals, metres.
pub(crate) const GOAL_MARGIN: f64 = 0.15;

/// Per-radius planning tables on one [`NavGrid`].
#[derive(Debug, Clone)]
pub(crate) struct WalkerTables {
    /// The walker radius these are for, metres.
    pub(crate) radius: f64,
    /// Landmark distances for discs of `radius` (the A* heuristic).
    pub(crate) landmarks: Landmarks,
    /// The cells a random-tour goal may be drawn from: those where a disc of
    /// `radius + GOAL_MARGIN` fits, in `NavGrid::passable_cells` order (row-major indices).
    goal_cells: Vec<u32>,
}

impl WalkerTables {
    /// Builds the tables for walkers of `radius` on `g` (a few Dijkstra fields: milliseconds,
    /// once per door change).
    pub(crate) fn build(g: &NavGrid, radius: f64) -> WalkerTables {
        let r = radius + GOAL_MARGIN;
        let goal_cells = g
            .passable_cells(r)
            .into_iter()
            .map(|(cx, cy)| (cy * g.width + cx) as u32)
            .collect();
        WalkerTables {
            radius,
            landmarks: Landmarks::build(g, radius),
            goal_cells,
        }
    }

    /// How many cells a random goal may be drawn from.
    pub(crate) fn goal_count(&self) -> usize {
        self.goal_cells.len()
    }

    /// The `k`-th goal cell as `(cx, cy)`: `NavGrid::nth_passable(radius + GOAL_MARGIN, k)`
    /// without walking the grid.
    pub(crate) fn goal_cell(&self, g: &NavGrid, k: usize) -> Option<(usize, usize)> {
        let i = *self.goal_cells.get(k)? as usize;
        Some((i % g.width, i / g.width))
    }
}

/// The index in `tables` of the tables for `radius`, built and added if missing.
pub(crate) fn tables_for(tables: &mut Vec<WalkerTables>, g: &NavGrid, radius: f64) -> usize {
    match tables.iter().position(|t| t.radius == radius) {
        Some(i) => i,
        None => {
            tables.push(WalkerTables::build(g, radius));
            tables.len() - 1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::MapSpec;

    #[test]
    fn goal_cells_index_like_the_grid_walk() {
        let spec = MapSpec::apartment();
        let g = NavGrid::build(&spec.static_obstacles(), &spec.extent(), 0.1);
        for radius in [0.2, 0.25, 0.4] {
            let t = WalkerTables::build(&g, radius);
            let r = radius + GOAL_MARGIN;
            assert_eq!(t.goal_count(), g.passable_count(r));
            for k in [
                0,
                1,
                17,
                t.goal_count() / 2,
                t.goal_count() - 1,
                t.goal_count(),
            ] {
                assert_eq!(t.goal_cell(&g, k), g.nth_passable(r, k), "r {radius} k {k}");
            }
            assert_eq!(t.landmarks.radius(), radius);
        }
        let mut cache = Vec::new();
        assert_eq!(tables_for(&mut cache, &g, 0.25), 0);
        assert_eq!(tables_for(&mut cache, &g, 0.3), 1);
        assert_eq!(tables_for(&mut cache, &g, 0.25), 0);
        assert_eq!(cache.len(), 2, "one table per distinct radius");
        assert_eq!(cache[1].radius, 0.3);
    }
}
