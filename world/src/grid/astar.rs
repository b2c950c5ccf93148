//! A* on an 8-connected cell grid: the one search both the people (on their clearance grid)
//! and the robot's planner (on the inflated occupancy grid) use.
//!
//! Octile heuristic (admissible and consistent, so paths are shortest on the grid), no corner
//! cutting (a diagonal step needs both orthogonal cells passable), ties broken by cell index
//! so the same grid always yields the same path.

use std::cell::RefCell;
#[cfg(test)]
use std::cmp::Ordering;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::f64::consts::SQRT_2;

/// An open-list entry of the plain search (kept in the tests as the reference).
#[cfg(test)]
#[derive(Clone, Copy, PartialEq)]
struct Open {
    f: f64,
    idx: usize,
}
#[cfg(test)]
impl Eq for Open {}
#[cfg(test)]
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        // BinaryHeap is a max-heap: reverse for the smallest f, then the smallest index.
        o.f.total_cmp(&self.f).then_with(|| o.idx.cmp(&self.idx))
    }
}
#[cfg(test)]
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// The 8 moves, in the fixed order the search expands them.
const MOVES: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// The passable 8-neighbours of cell `idx` (row-major, `width` x `height`) with their step
/// lengths in cells; a diagonal only when both orthogonal cells are passable too.
pub fn neighbours<'a>(
    width: usize,
    height: usize,
    passable: impl Fn(usize, usize) -> bool + 'a,
    idx: usize,
) -> impl Iterator<Item = (usize, f64)> + 'a {
    let (x, y) = ((idx % width) as i64, (idx / width) as i64);
    let (w, h) = (width as i64, height as i64);
    let ok = move |x: i64, y: i64| {
        x >= 0 && y >= 0 && x < w && y < h && passable(x as usize, y as usize)
    };
    MOVES
        .into_iter()
        .filter(move |&(dx, dy)| {
            ok(x + dx, y + dy) && (dx == 0 || dy == 0 || (ok(x + dx, y) && ok(x, y + dy)))
        })
        .map(move |(dx, dy)| {
            let len = if dx != 0 && dy != 0 { SQRT_2 } else { 1.0 };
            (((y + dy) * w + (x + dx)) as usize, len)
        })
}

/// One thread's reusable search state. Costs and parents are stamped with the search that
/// wrote them, so a search touches only the cells it reaches: no grid-sized fill and no fresh
/// grid-sized allocation per search (for the people's 0.1 m grid of the Apartment those were
/// two 86 kB buffers, freshly mapped and page-faulted in for every plan). It holds no result
/// state: answers do not depend on what ran before on the thread.
#[derive(Default)]
struct Scratch {
    stamp: Vec<u32>,
    g: Vec<f64>,
    parent: Vec<usize>,
    search: u32,
    heap: BinaryHeap<Reverse<u128>>,
}

/// The open-list key of `(f, idx)`: f's bits above the index. For f >= 0 (costs and the
/// heuristic never go negative) the IEEE bits order as the numbers do, so the u128 order is
/// exactly "smallest f, then smallest index" (the plain search's `Open` order, kept in the tests) at the price
/// of one integer compare.
fn key(f: f64, idx: usize) -> Reverse<u128> {
    debug_assert!(f >= 0.0);
    Reverse(((f.to_bits() as u128) << 64) | idx as u128)
}

/// `(f, idx)` of a [`key`].
fn unkey(k: Reverse<u128>) -> (f64, usize) {
    (f64::from_bits((k.0 >> 64) as u64), k.0 as u64 as usize)
}

impl Scratch {
    /// Starts a search over `n` cells.
    fn begin(&mut self, n: usize) {
        if self.stamp.len() < n {
            self.stamp.resize(n, 0);
            self.g.resize(n, f64::INFINITY);
            self.parent.resize(n, usize::MAX);
        }
        self.search = self.search.wrapping_add(1);
        if self.search == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.search = 1;
        }
        self.heap.clear();
    }

    fn g(&self, i: usize) -> f64 {
        if self.stamp[i] == self.search {
            self.g[i]
        } else {
            f64::INFINITY
        }
    }

    fn set(&mut self, i: usize, g: f64, parent: usize) {
        self.stamp[i] = self.search;
        self.g[i] = g;
        self.parent[i] = parent;
    }
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// A shortest path from cell `start` to cell `goal` through cells where `passable(ix, iy)`
/// holds, as cell indices including both ends; `None` when `goal` is unreachable. The start
/// cell itself is not tested.
///
/// The expansion is [`neighbours`]' (same moves, same order, same step lengths), written out
/// with the popped cell's coordinates at hand: one integer division per expansion instead of
/// one per heuristic evaluation, and each orthogonal neighbour's passability asked once for
/// the diagonals too; the search state is a per-thread `Scratch`. The same grid gives the
/// same path as the plain form (pinned by a test).
pub fn astar(
    width: usize,
    height: usize,
    passable: impl Fn(usize, usize) -> bool,
    start: usize,
    goal: usize,
) -> Option<Vec<usize>> {
    astar_with_heuristic(width, height, passable, start, goal, |_, _| 0.0)
}

/// The octile distance in cells between `(x, y)` and `(tx, ty)`: the exact length of a
/// shortest 8-connected path on an open grid.
pub fn octile(x: usize, y: usize, tx: usize, ty: usize) -> f64 {
    let (dx, dy) = (x.abs_diff(tx) as f64, y.abs_diff(ty) as f64);
    dx.max(dy) + (SQRT_2 - 1.0) * dx.min(dy)
}

/// [`astar`] with a tighter heuristic: the search uses `max(octile, extra(x, y))`, so
/// `extra` must be a consistent lower bound on the remaining path length in cells from
/// `(x, y)` to `goal` (0 adds nothing; landmark bounds qualify, see
/// `world::Landmarks`). Shortest paths have the same length whatever the bound; a
/// tighter bound only expands fewer cells (and may pick another among equally short paths).
pub fn astar_with_heuristic(
    width: usize,
    height: usize,
    passable: impl Fn(usize, usize) -> bool,
    start: usize,
    goal: usize,
    extra: impl Fn(usize, usize) -> f64,
) -> Option<Vec<usize>> {
    let n = width * height;
    if start >= n || goal >= n {
        return None;
    }
    let (tx, ty) = (goal % width, goal / width);
    let h = |x: usize, y: usize| octile(x, y, tx, ty).max(extra(x, y));
    SCRATCH.with(|scratch| {
        let mut scratch = scratch.borrow_mut();
        search(&mut scratch, width, height, &passable, start, goal, &h)
    })
}

/// The search proper (see [`astar`]).
fn search(
    s: &mut Scratch,
    width: usize,
    height: usize,
    passable: &impl Fn(usize, usize) -> bool,
    start: usize,
    goal: usize,
    h: &impl Fn(usize, usize) -> f64,
) -> Option<Vec<usize>> {
    s.begin(width * height);
    s.set(start, 0.0, usize::MAX);
    s.heap.push(key(h(start % width, start / width), start));
    let (w, hgt) = (width as i64, height as i64);
    let ok =
        |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < hgt && passable(x as usize, y as usize);
    while let Some(k) = s.heap.pop() {
        let (f, idx) = unkey(k);
        if idx == goal {
            let mut path = vec![goal];
            let mut at = goal;
            while at != start {
                at = s.parent[at];
                path.push(at);
            }
            path.reverse();
            return Some(path);
        }
        let (ux, uy) = (idx % width, idx / width);
        let base = s.g(idx);
        if f > base + h(ux, uy) + 1e-9 {
            continue; // a stale heap entry
        }
        let (x, y) = (ux as i64, uy as i64);
        // Orthogonal neighbours first (MOVES[0..4]), then the diagonals, which need both of
        // their orthogonal cells passable (no corner cutting).
        let open = [ok(x + 1, y), ok(x - 1, y), ok(x, y + 1), ok(x, y - 1)];
        for (k, &(dx, dy)) in MOVES.iter().enumerate() {
            let (mx, my) = (x + dx, y + dy);
            let fits = if k < 4 {
                open[k]
            } else {
                // dx = +-1 -> open[0] / open[1]; dy = +-1 -> open[2] / open[3].
                let side_x = open[usize::from(dx < 0)];
                let side_y = open[2 + usize::from(dy < 0)];
                side_x && side_y && ok(mx, my)
            };
            if !fits {
                continue;
            }
            let len = if k < 4 { 1.0 } else { SQRT_2 };
            let m = (my * w + mx) as usize;
            let cost = base + len;
            if cost < s.g(m) {
                s.set(m, cost, idx);
                s.heap.push(key(cost + h(mx as usize, my as usize), m));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 7 x 5 grid with a wall at x = 3 except a gap at y = 4.
    fn wall(x: usize, y: usize) -> bool {
        x != 3 || y == 4
    }

    #[test]
    fn goes_round_the_wall_through_the_gap() {
        let path = astar(7, 5, wall, 0, 6).expect("reachable");
        assert_eq!(path.first(), Some(&0));
        assert_eq!(path.last(), Some(&6));
        assert!(path.contains(&(4 * 7 + 3)), "{path:?}");
        // Every step is to an 8-neighbour that is passable.
        for w in path.windows(2) {
            assert!(neighbours(7, 5, wall, w[0]).any(|(m, _)| m == w[1]));
        }
    }

    /// The plain form of the search (neighbours() per expansion), kept to pin that the
    /// written-out expansion finds exactly the same paths.
    fn astar_plain(
        width: usize,
        height: usize,
        passable: impl Fn(usize, usize) -> bool,
        start: usize,
        goal: usize,
    ) -> Option<Vec<usize>> {
        let (tx, ty) = ((goal % width) as f64, (goal / width) as f64);
        let h = |i: usize| {
            let (dx, dy) = (
                ((i % width) as f64 - tx).abs(),
                ((i / width) as f64 - ty).abs(),
            );
            dx.max(dy) + (SQRT_2 - 1.0) * dx.min(dy)
        };
        let n = width * height;
        let mut g = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let mut heap = BinaryHeap::new();
        g[start] = 0.0;
        heap.push(Open {
            f: h(start),
            idx: start,
        });
        while let Some(Open { f, idx }) = heap.pop() {
            if idx == goal {
                let mut path = vec![goal];
                let mut at = goal;
                while at != start {
                    at = parent[at];
                    path.push(at);
                }
                path.reverse();
                return Some(path);
            }
            if f > g[idx] + h(idx) + 1e-9 {
                continue;
            }
            for (m, len) in neighbours(width, height, &passable, idx) {
                let cost = g[idx] + len;
                if cost < g[m] {
                    g[m] = cost;
                    parent[m] = idx;
                    heap.push(Open {
                        f: cost + h(m),
                        idx: m,
                    });
                }
            }
        }
        None
    }

    /// 300 seeded random grids (20-49 x 10-34 cells, sizes changing from search to search so
    /// the reused scratch grows and is re-stamped; 0-45 % blocked, random ends): identical
    /// answers.
    #[test]
    fn written_out_search_equals_the_plain_one() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut found = 0;
        for trial in 0..300u64 {
            let (w, h) = (20 + (trial % 30) as usize, 10 + (trial % 25) as usize);
            let blocked_pct = trial % 46;
            let cells: Vec<bool> = (0..w * h).map(|_| next() % 100 >= blocked_pct).collect();
            let pass = |x: usize, y: usize| cells[y * w + x];
            let (s, t) = (
                (next() % (w * h) as u64) as usize,
                (next() % (w * h) as u64) as usize,
            );
            let got = astar(w, h, pass, s, t);
            assert_eq!(got, astar_plain(w, h, pass, s, t), "trial {trial}");
            found += usize::from(got.is_some());
        }
        assert!(found > 100, "most trials have a path: {found}");
    }

    #[test]
    fn no_corner_cutting_and_unreachable_goals() {
        // (1, 0) and (0, 1) blocked: the diagonal from (0, 0) to (1, 1) is refused.
        let blocked = |x: usize, y: usize| !((x, y) == (1, 0) || (x, y) == (0, 1));
        assert_eq!(neighbours(3, 3, blocked, 0).count(), 0);
        assert!(astar(3, 3, blocked, 0, 8).is_none());
        assert_eq!(astar(3, 3, |_, _| true, 4, 4), Some(vec![4]));
        // Octile length on an open grid: 4 diagonal + 2 straight steps = 7 cells.
        let p = astar(7, 5, |_, _| true, 0, 4 * 7 + 6).unwrap();
        assert_eq!(p.len(), 7);
    }
}
