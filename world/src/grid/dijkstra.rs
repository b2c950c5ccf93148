//! Dijkstra distance fields on the same 8-connected cell graph A* searches: the exact
//! shortest-path length from one source cell to every cell, the raw material of landmark
//! (ALT) heuristics.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::astar::neighbours;

/// The shortest-path length in cells from `source` to every cell of a `width` x `height`
/// grid, moving as [`super::astar::astar`] does (8 moves, diagonals of sqrt 2 and no corner
/// cutting) through cells where `passable(ix, iy)` holds; `f64::INFINITY` where unreachable.
/// An impassable or out-of-range source reaches nothing (all infinite but the source itself,
/// which is 0 when it is in range).
pub fn distance_field(
    width: usize,
    height: usize,
    passable: impl Fn(usize, usize) -> bool,
    source: usize,
) -> Vec<f64> {
    let n = width * height;
    let mut dist = vec![f64::INFINITY; n];
    if source >= n {
        return dist;
    }
    dist[source] = 0.0;
    if !passable(source % width, source / width) {
        return dist;
    }
    // Keys as in A*: a distance's IEEE bits order as the numbers do for d >= 0.
    let mut heap = BinaryHeap::new();
    heap.push(Reverse(((0f64.to_bits() as u128) << 64) | source as u128));
    while let Some(Reverse(k)) = heap.pop() {
        let (d, idx) = (f64::from_bits((k >> 64) as u64), k as u64 as usize);
        if d > dist[idx] {
            continue; // stale
        }
        for (m, len) in neighbours(width, height, &passable, idx) {
            let nd = d + len;
            if nd < dist[m] {
                dist[m] = nd;
                heap.push(Reverse(((nd.to_bits() as u128) << 64) | m as u128));
            }
        }
    }
    dist
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::astar::astar;
    use std::f64::consts::SQRT_2;

    fn path_len(width: usize, path: &[usize]) -> f64 {
        path.windows(2)
            .map(|w| {
                let (ax, ay) = (w[0] % width, w[0] / width);
                let (bx, by) = (w[1] % width, w[1] / width);
                if ax != bx && ay != by { SQRT_2 } else { 1.0 }
            })
            .sum()
    }

    #[test]
    fn open_grid_distances_are_octile() {
        let d = distance_field(6, 4, |_, _| true, 0);
        // (5, 3): 3 diagonal + 2 straight steps.
        assert!((d[3 * 6 + 5] - (3.0 * SQRT_2 + 2.0)).abs() < 1e-12);
        assert_eq!(d[0], 0.0);
        assert_eq!(d[4], 4.0);
    }

    #[test]
    fn walls_lengthen_and_cut_off() {
        // Column x = 2 blocked except a gap at y = 0; the corner cell (5, 3) boxed in by
        // (4, 3), (5, 2) and (4, 2).
        let pass = |x: usize, y: usize| {
            !((x == 2 && y != 0) || (x, y) == (4, 3) || (x, y) == (5, 2) || (x, y) == (4, 2))
        };
        let d = distance_field(6, 4, pass, 6); // source (0, 1)
        assert!(
            d[3 * 6 + 5].is_infinite(),
            "the boxed-in corner is unreachable"
        );
        assert!(d[6 + 2].is_infinite(), "wall cells are not entered");
        // (3, 1): down to the gap at (2, 0) and back up, no corner cutting at the gap.
        let via_gap = astar(6, 4, pass, 6, 6 + 3).unwrap();
        assert!((d[6 + 3] - path_len(6, &via_gap)).abs() < 1e-12);
        assert!(
            d[6 + 3] > 3.0,
            "longer than the straight line: {}",
            d[6 + 3]
        );
    }

    /// 200 seeded random grids: the field equals A*'s shortest path length everywhere A*
    /// finds one, and is infinite exactly where A* finds none.
    #[test]
    fn field_equals_astar_lengths() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for trial in 0..200u64 {
            let (w, h) = (8 + (trial % 17) as usize, 6 + (trial % 11) as usize);
            let blocked = trial % 40;
            let cells: Vec<bool> = (0..w * h).map(|_| next() % 100 >= blocked).collect();
            let pass = |x: usize, y: usize| cells[y * w + x];
            let src = (next() % (w * h) as u64) as usize;
            if !cells[src] {
                continue;
            }
            let d = distance_field(w, h, pass, src);
            for _ in 0..10 {
                let t = (next() % (w * h) as u64) as usize;
                match astar(w, h, pass, src, t) {
                    Some(p) => assert!(
                        (d[t] - path_len(w, &p)).abs() < 1e-9,
                        "trial {trial}: {} vs {}",
                        d[t],
                        path_len(w, &p)
                    ),
                    None => assert!(d[t].is_infinite(), "trial {trial}"),
                }
            }
        }
    }
}
