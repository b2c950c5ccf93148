//! `Landmarks`: the ALT heuristic (A*, Landmarks, Triangle inequality; Goldberg and Harrelson
//! 2005) for the grid planner. For a landmark cell L with exact distances d_L, the
//! triangle inequality gives |d_L(goal) - d_L(n)| <= dist(n, goal) for every cell n, a
//! consistent lower bound; the max over a few far-apart landmarks is one too. Indoors it is
//! far tighter than the octile distance (which ignores walls), so A* stops flooding the room
//! it starts in when the goal is through a doorway.

use super::navgrid::NavGrid;
use crate::grid::astar::neighbours;
use crate::grid::dijkstra::distance_field;

/// How many landmarks: the bound is a max over them, a cell's distances sit side by side
/// (32 bytes, at most two cache lines per heuristic evaluation), and the tables cost one Dijkstra
/// per landmark plus one. Measured on the Apartment (`cargo bench -p world --bench
/// planning`): 8 landmarks plan in 36.3 us and build in 3.14 ms, 4 in 36.8 us and 1.70 ms;
/// the tables are rebuilt for every world and door state, so 4.
pub const LANDMARKS: usize = 4;

/// Landmark distance tables for one grid and one disc radius.
#[derive(Debug, Clone)]
pub struct Landmarks {
    /// The disc radius the distances were computed for, metres.
    radius: f64,
    /// `NavGrid::fingerprint` of the grid they were computed on.
    grid: u64,
    /// The landmark cells (row-major indices), farthest-point order.
    cells: Vec<usize>,
    /// `dist[cell * LANDMARKS + k]`: path length in cells from landmark k to `cell`
    /// (infinite where unreachable; unused slots infinite when fewer landmarks exist).
    dist: Vec<f64>,
}

impl Landmarks {
    /// Picks up to [`LANDMARKS`] landmarks for discs of radius `r` on `g` by farthest-point
    /// selection (each new one the passable cell farthest, by path length, from those chosen:
    /// landmarks at the map's extremities give the tightest bounds), all in the grid's largest
    /// connected region, and stores their distance fields. Costs a flood of the grid, one
    /// Dijkstra per landmark and one to start.
    pub fn build(g: &NavGrid, r: f64) -> Landmarks {
        let (w, h) = (g.width, g.height);
        let pass = |x: usize, y: usize| g.passable(x, y, r);
        let n = w * h;
        let mut dist = vec![f64::INFINITY; n * LANDMARKS];
        let mut cells = Vec::with_capacity(LANDMARKS);
        let Some(seed) = largest_region_seed(g, r) else {
            return Landmarks {
                radius: r,
                grid: g.fingerprint(),
                cells,
                dist,
            };
        };
        // Distance from the nearest chosen landmark (first: from an arbitrary passable cell).
        let mut nearest = distance_field(w, h, pass, seed);
        for k in 0..LANDMARKS {
            let far = nearest
                .iter()
                .enumerate()
                .filter(|(_, d)| d.is_finite() && **d > 0.0)
                .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))
                .map(|(i, _)| i);
            let Some(l) = far else { break };
            let field = distance_field(w, h, pass, l);
            for (i, d) in field.iter().enumerate() {
                dist[i * LANDMARKS + k] = *d;
                // The arbitrary first cell only seeds the search for landmark 0.
                if k == 0 || *d < nearest[i] {
                    nearest[i] = *d;
                }
            }
            cells.push(l);
        }
        Landmarks {
            radius: r,
            grid: g.fingerprint(),
            cells,
            dist,
        }
    }

    /// True when these tables were built on `g` (by fingerprint: the same geometry, door
    /// state and resolution) for discs of radius `r`. Tables of another grid give no bound
    /// there: a door closed in one and open in the other breaks admissibility.
    pub fn fits(&self, g: &NavGrid, r: f64) -> bool {
        self.radius == r && self.grid == g.fingerprint()
    }

    /// The disc radius these tables are for, metres.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The landmark cells, row-major indices.
    pub fn cells(&self) -> &[usize] {
        &self.cells
    }

    /// True when some landmark reaches exactly one of the two cells: they are then in
    /// different connected regions (a closed door between them), and no path joins them.
    /// False says nothing (both may lie in regions no landmark reaches; a cell outside the
    /// grid).
    pub fn separated(&self, a: usize, b: usize) -> bool {
        let (Some(da), Some(db)) = (self.of(a), self.of(b)) else {
            return false;
        };
        da.iter()
            .zip(db)
            .any(|(x, y)| x.is_finite() != y.is_finite())
    }

    /// A lower bound on the path length in cells from `cell` to `goal`: the max over the
    /// landmarks that reach both of |d_L(goal) - d_L(cell)| (0 when none does, or a cell is
    /// outside the grid).
    pub fn bound(&self, cell: usize, goal: usize) -> f64 {
        let (Some(a), Some(b)) = (self.of(cell), self.of(goal)) else {
            return 0.0;
        };
        let mut best = 0.0f64;
        for k in 0..LANDMARKS {
            let d = (b[k] - a[k]).abs();
            // inf - inf is NaN and inf - finite is inf: neither is a bound (the landmark
            // misses one of the two cells), so only finite differences count.
            if d.is_finite() && d > best {
                best = d;
            }
        }
        best
    }

    /// A cell's distances from the landmarks; `None` for a cell outside the grid.
    fn of(&self, cell: usize) -> Option<&[f64]> {
        self.dist
            .get(cell.checked_mul(LANDMARKS)?..cell.checked_add(1)?.checked_mul(LANDMARKS)?)
    }
}

/// The first cell (row-major) of the largest 8-connected region where a disc of radius `r`
/// fits, moving as A* does. Farthest-point selection never leaves the region it starts in, so
/// starting at the first passable cell would spend every landmark on whatever pocket comes
/// first (a closet, a speck of free space outside a scanned map's walls) and leave the main
/// space with the octile bound.
fn largest_region_seed(g: &NavGrid, r: f64) -> Option<usize> {
    let (w, h) = (g.width, g.height);
    let pass = |x: usize, y: usize| g.passable(x, y, r);
    let mut seen = vec![false; w * h];
    let mut stack = Vec::new();
    let mut best: Option<(usize, usize)> = None; // (cells, seed)
    for (cx, cy) in g.passable_cells(r) {
        let seed = cy * w + cx;
        if seen[seed] {
            continue;
        }
        seen[seed] = true;
        stack.push(seed);
        let mut cells = 0;
        while let Some(c) = stack.pop() {
            cells += 1;
            for (m, _) in neighbours(w, h, pass, c) {
                if !seen[m] {
                    seen[m] = true;
                    stack.push(m);
                }
            }
        }
        if best.is_none_or(|(most, _)| cells > most) {
            best = Some((cells, seed));
        }
    }
    best.map(|(_, seed)| seed)
}

#[cfg(test)]
#[path = "landmarks_tests.rs"]
mod tests;
