//! `Landmarks`: the ALT heuristic (A*, Landmarks, Triangle inequality; Goldberg and Harrelson
//! 2005) for the people's planner. For a landmark cell L with exact distances d_L, the
//! triangle inequality gives |d_L(goal) - d_L(n)| <= dist(n, goal) for every cell n, a
//! consistent lower bound; the max over a few far-apart landmarks is one too. Indoors it is
//! far tighter than the octile distance (which ignores walls), so A* stops flooding the room
//! it starts in when the goal is through a doorway.

use super::navgrid::NavGrid;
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
    /// landmarks at the map's extremities give the tightest bounds) and stores their distance
    /// fields. Costs one Dijkstra per landmark plus one to start.
    pub fn build(g: &NavGrid, r: f64) -> Landmarks {
        let (w, h) = (g.width, g.height);
        let pass = |x: usize, y: usize| g.passable(x, y, r);
        let n = w * h;
        let mut dist = vec![f64::INFINITY; n * LANDMARKS];
        let mut cells = Vec::with_capacity(LANDMARKS);
        let Some((sx, sy)) = g.nth_passable(r, 0) else {
            return Landmarks {
                radius: r,
                grid: g.fingerprint(),
                cells,
                dist,
            };
        };
        // Distance from the nearest chosen landmark (first: from an arbitrary passable cell).
        let mut nearest = distance_field(w, h, pass, sy * w + sx);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::astar::{astar, octile};
    use crate::map::MapSpec;

    fn apartment_grid() -> NavGrid {
        let spec = MapSpec::apartment();
        NavGrid::build(&spec.static_obstacles(), &spec.extent(), 0.1)
    }

    /// A seeded xorshift64 stream (the tests need no more than that, and no dependency).
    fn xorshift(mut state: u64) -> impl FnMut() -> u64 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        }
    }

    /// The octile length of a cell path, in cells.
    fn path_len(g: &NavGrid, p: &[usize]) -> f64 {
        p.windows(2)
            .map(|w| {
                octile(
                    w[0] % g.width,
                    w[0] / g.width,
                    w[1] % g.width,
                    w[1] / g.width,
                )
            })
            .sum()
    }

    #[test]
    fn landmarks_are_spread_and_reach_their_own_cells() {
        let g = apartment_grid();
        let lm = Landmarks::build(&g, 0.25);
        assert_eq!(lm.cells().len(), LANDMARKS);
        for (k, &c) in lm.cells().iter().enumerate() {
            assert_eq!(lm.dist[c * LANDMARKS + k], 0.0);
            assert!(g.passable(c % g.width, c / g.width, 0.25));
        }
        // Farthest-point selection: any two landmarks are at least 2 m of path apart.
        for (i, &a) in lm.cells().iter().enumerate() {
            for k in 0..i {
                let d = lm.dist[a * LANDMARKS + k];
                assert!(
                    d * g.resolution > 2.0,
                    "landmarks {k} and {i} {d} cells apart"
                );
            }
        }
    }

    /// 400 seeded start/goal pairs on the Apartment grid: the bound never exceeds the true
    /// shortest path (admissible), and through doorways it beats the octile distance.
    #[test]
    fn bound_is_admissible_and_tighter_than_octile() {
        let g = apartment_grid();
        let r = 0.25;
        let lm = Landmarks::build(&g, r);
        let cells = g.passable_cells(r);
        let mut next = xorshift(0x1234_5678_9abc_def1);
        let (mut tighter, mut found) = (0, 0);
        for _ in 0..400 {
            let a = cells[(next() % cells.len() as u64) as usize];
            let b = cells[(next() % cells.len() as u64) as usize];
            let (s, t) = (a.1 * g.width + a.0, b.1 * g.width + b.0);
            let Some(path) = astar(g.width, g.height, |x, y| g.passable(x, y, r), s, t) else {
                continue;
            };
            found += 1;
            let len = path_len(&g, &path);
            let bound = lm.bound(s, t);
            assert!(bound <= len + 1e-9, "bound {bound} > path {len}");
            if bound > octile(a.0, a.1, b.0, b.1) + 1.0 {
                tighter += 1;
            }
        }
        assert!(found > 350, "{found}");
        assert!(
            tighter > found / 4,
            "tighter than octile in {tighter}/{found}"
        );
    }

    /// 300 seeded pairs with room B's door closed: A* guided by the landmarks finds paths
    /// exactly as long as plain octile A* (the bound is consistent, so optimality holds), both
    /// refuse the same unreachable goals, and `separated` never refuses a reachable one.
    #[test]
    fn guided_search_keeps_shortest_lengths() {
        let spec = MapSpec::apartment();
        let closed = spec.obstacles_with_doors(|_| Some(false));
        let g = NavGrid::build(&closed, &spec.extent(), 0.1);
        let r = 0.25;
        let lm = Landmarks::build(&g, r);
        let cells = g.passable_cells(r);
        let mut next = xorshift(0x0bad_cafe_f00d_1234);
        let len = |p: &[usize]| path_len(&g, p);
        let (mut found, mut refused, mut told) = (0, 0, 0);
        for _ in 0..300 {
            let a = cells[(next() % cells.len() as u64) as usize];
            let b = cells[(next() % cells.len() as u64) as usize];
            let (s, t) = (a.1 * g.width + a.0, b.1 * g.width + b.0);
            let pass = |x: usize, y: usize| g.passable(x, y, r);
            let plain = astar(g.width, g.height, pass, s, t);
            let guided =
                crate::grid::astar::astar_with_heuristic(g.width, g.height, pass, s, t, |x, y| {
                    lm.bound(y * g.width + x, t)
                });
            match (&plain, &guided) {
                (Some(p), Some(q)) => {
                    found += 1;
                    assert!(!lm.separated(s, t));
                    assert!((len(p) - len(q)).abs() < 1e-9, "{} vs {}", len(p), len(q));
                }
                (None, None) => {
                    refused += 1;
                    told += usize::from(lm.separated(s, t));
                }
                _ => panic!("plain {plain:?} vs guided {guided:?}"),
            }
        }
        assert!(
            found > 150 && refused > 5,
            "found {found}, refused {refused}"
        );
        // `separated` is sound (never claimed for a reachable pair, asserted above) and here
        // tells apart most unreachable ones (those where a landmark is on one side).
        assert!(told * 2 > refused, "told apart {told} of {refused}");
    }

    /// Tables are used only on the grid they were built on: the closed-door tables, trusted
    /// on the open-door grid, would call the living room and room B separated.
    #[test]
    fn tables_of_another_door_state_or_radius_are_not_used() {
        use crate::people::{plan_path, plan_path_with};
        let spec = MapSpec::apartment();
        let grid = |open| {
            NavGrid::build(
                &spec.obstacles_with_doors(|_| Some(open)),
                &spec.extent(),
                0.1,
            )
        };
        let (open, closed) = (grid(true), grid(false));
        assert_eq!(open.fingerprint(), grid(true).fingerprint());
        assert_ne!(open.fingerprint(), closed.fingerprint());
        let r = 0.25;
        let of_closed = Landmarks::build(&closed, r);
        assert!(of_closed.fits(&closed, r));
        assert!(!of_closed.fits(&open, r));
        assert!(!of_closed.fits(&closed, 0.3));
        let (a, b) = ((3.5, 3.0), (6.0, 7.0)); // living room -> room B, no line of sight
        let index = |p: (f64, f64)| {
            let (x, y) = open.cell(p.0, p.1).unwrap();
            y * open.width + x
        };
        assert!(of_closed.separated(index(a), index(b)));
        let through = plan_path_with(&open, Some(&of_closed), a, b, r).expect("the door is open");
        assert_eq!(Some(through), plan_path(&open, a, b, r));
        assert!(plan_path_with(&closed, Some(&of_closed), a, b, r).is_none());
        // Cells outside the grid: no bound, not separated, no panic.
        let n = open.width * open.height;
        assert_eq!(of_closed.bound(n, 0), 0.0);
        assert!(!of_closed.separated(0, usize::MAX));
    }

    #[test]
    fn a_grid_with_no_room_for_the_disc_has_no_landmarks() {
        let g = apartment_grid();
        let lm = Landmarks::build(&g, 50.0);
        assert!(lm.cells().is_empty());
        assert_eq!(lm.bound(0, 1), 0.0);
    }
}
