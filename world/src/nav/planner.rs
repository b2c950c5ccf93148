//! A* on the `NavGrid` (8-connected, octile heuristic) with line-of-sight shortcutting, so
//! walkers go straight across open rooms and only bend at doorways and furniture.

use super::landmarks::Landmarks;
use super::navgrid::NavGrid;
use crate::grid::astar::astar_with_heuristic;

/// The nearest cell (within `search` cells) where a disc of radius `r` fits.
fn nearest_passable(g: &NavGrid, x: f64, y: f64, r: f64, search: usize) -> Option<(usize, usize)> {
    let (cx, cy) = g.cell(x, y)?;
    if g.passable(cx, cy, r) {
        return Some((cx, cy));
    }
    let mut best: Option<((usize, usize), f64)> = None;
    let lo = |v: usize| v.saturating_sub(search);
    for ny in lo(cy)..=(cy + search).min(g.height - 1) {
        for nx in lo(cx)..=(cx + search).min(g.width - 1) {
            if g.passable(nx, ny, r) {
                let (px, py) = g.center(nx, ny);
                let d = (px - x).hypot(py - y);
                if best.is_none_or(|(_, bd)| d < bd) {
                    best = Some(((nx, ny), d));
                }
            }
        }
    }
    best.map(|b| b.0)
}

/// A path for a disc of radius `r` from `start` to `goal` on `g` (exported as
/// `world::plan_path`), as waypoints ending at `goal`
/// (the start itself excluded); `None` when the goal is unreachable.
pub fn plan(g: &NavGrid, start: (f64, f64), goal: (f64, f64), r: f64) -> Option<Vec<(f64, f64)>> {
    plan_with(g, None, start, goal, r)
}

/// [`plan`] guided by landmark distances (`Landmarks` built on `g` for radius `r`; ignored
/// when built on another grid or door state or for another radius, see `Landmarks::fits`):
/// paths as short as [`plan`]'s, found expanding far fewer cells.
pub fn plan_with(
    g: &NavGrid,
    landmarks: Option<&Landmarks>,
    start: (f64, f64),
    goal: (f64, f64),
    r: f64,
) -> Option<Vec<(f64, f64)>> {
    // A goal in line of sight is where the string pulling below would jump straight to (it
    // tries the farthest point, the goal, first, and the segment test covers both end cells),
    // so skip the search: most goals are in the walker's own room.
    if g.segment_passable(start, goal, r) {
        return Some(vec![goal]);
    }
    let s = nearest_passable(g, start.0, start.1, r, 4)?;
    let t = nearest_passable(g, goal.0, goal.1, r, 2)?;
    let w = g.width;
    let goal_cell = t.1 * w + t.0;
    let lm = landmarks.filter(|l| l.fits(g, r));
    if lm.is_some_and(|l| l.separated(s.1 * w + s.0, goal_cell)) {
        return None; // a door is closed between them: skip flooding the start's region
    }
    let cells = astar_with_heuristic(
        w,
        g.height,
        |x, y| g.passable(x, y, r),
        s.1 * w + s.0,
        goal_cell,
        |x, y| lm.map_or(0.0, |l| l.bound(y * w + x, goal_cell)),
    )?;
    let mut pts: Vec<(f64, f64)> = cells.iter().map(|&i| g.center(i % w, i / w)).collect();
    pts[0] = start;
    *pts.last_mut()? = goal;
    Some(shortcut(g, &pts, r))
}

/// Greedy string pulling: from each anchor jump to the farthest point still in line of sight.
fn shortcut(g: &NavGrid, pts: &[(f64, f64)], r: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i + 1 < pts.len() {
        let mut j = pts.len() - 1;
        while j > i + 1 && !g.segment_passable(pts[i], pts[j], r) {
            j -= 1;
        }
        out.push(pts[j]);
        i = j;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::MapSpec;

    #[test]
    fn room_a_to_room_c_goes_through_both_doorways() {
        let spec = MapSpec::apartment();
        let g = NavGrid::build(&spec.static_obstacles(), &spec.extent(), 0.1);
        let path = plan(&g, (2.0, 6.5), (10.0, 6.5), 0.25).expect("reachable");
        assert_eq!(*path.last().unwrap(), (10.0, 6.5));
        // Every leg is clear, and the path dips into the corridor (y < 5.5).
        let mut prev = (2.0, 6.5);
        for &p in &path {
            assert!(g.segment_passable(prev, p, 0.25), "{prev:?} -> {p:?}");
            prev = p;
        }
        assert!(path.iter().any(|p| p.1 < 5.45));
    }

    #[test]
    fn closed_door_makes_room_b_unreachable() {
        let spec = MapSpec::apartment();
        let obstacles = spec.obstacles_with_doors(|_| Some(false));
        let g = NavGrid::build(&obstacles, &spec.extent(), 0.1);
        assert!(plan(&g, (6.0, 4.75), (6.0, 7.0), 0.2).is_none());
        assert!(plan(&g, (6.0, 4.75), (2.0, 6.5), 0.2).is_some());
    }
}
