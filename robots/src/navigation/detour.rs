//! A door closed across the robot's route (a door event, or a random tour planned while it was
//! open) would hold the robot for the rest of the run: the route follower has no map, so it
//! waits, backs off and retries forever. A real robot's planner sees the closed door in its
//! costmap and goes another way; `detour_route` plays that planner (the scenario runner, which has the map, calls it). When the follower has backed
//! off [`DETOUR_AFTER_BACK_OFFS`] times since the last check and the map, with the doors as
//! they are now, says the path ahead is blocked, [`detour_route`] re-plans from the robot to
//! the first waypoint further along that it can still reach. A person in the way leaves the
//! map path clear, so crowds never trigger it (the robot waits and backs off as before).

use world::{Landmarks, NavGrid, plan_path_with};

use super::rejoin::project_on_segment;

/// Back-offs (each one after `max_blocked_wait` seconds stopped) before the map is consulted:
/// the first, so a robot at a closed door loses one wait (5 s by default), not the run.
pub const DETOUR_AFTER_BACK_OFFS: u32 = 1;

/// How far along the path ahead the map is checked, metres.
pub const BLOCKED_HORIZON_M: f64 = 2.0;

/// True when the next `horizon` metres of `path` from the robot at `at` (from its
/// projection on segment `segment -> segment + 1`, the follower's own) cross a cell where a
/// disc of radius `r` does not fit.
pub fn path_blocked_ahead(
    nav: &NavGrid,
    path: &[(f64, f64)],
    segment: usize,
    at: (f64, f64),
    r: f64,
    horizon: f64,
) -> bool {
    if segment + 1 >= path.len() {
        return false;
    }
    let mut from = project_on_segment(path[segment], path[segment + 1], at);
    let mut left = horizon;
    for &to in &path[segment + 1..] {
        let seg = (to.0 - from.0).hypot(to.1 - from.1);
        let end = if seg > left {
            let f = left / seg;
            (from.0 + f * (to.0 - from.0), from.1 + f * (to.1 - from.1))
        } else {
            to
        };
        if !nav.segment_passable(from, end, r) {
            return true;
        }
        left -= seg;
        if left <= 0.0 {
            break;
        }
        from = to;
    }
    false
}

/// Later waypoints tried as the detour's goal. Those behind a closed door are mostly refused
/// by the landmarks' region test without a search; the cap bounds the rest on a long looped
/// route.
pub const DETOUR_GOALS_TRIED: usize = 64;

/// The route after a detour: an A* path (disc of radius `r` on `nav`, guided by landmarks
/// built for `r`) from `at` to the first waypoint after segment `segment` (the follower's
/// own) that is still reachable (of the next [`DETOUR_GOALS_TRIED`]), then the rest of
/// `path`. `None` when none is (the robot is shut in), in which case the caller keeps the old
/// route.
pub fn detour_route(
    nav: &NavGrid,
    path: &[(f64, f64)],
    segment: usize,
    at: (f64, f64),
    r: f64,
) -> Option<Vec<(f64, f64)>> {
    let landmarks = Landmarks::build(nav, r);
    for goal in (segment + 1..path.len()).take(DETOUR_GOALS_TRIED) {
        // A waypoint itself inside the closed doorway is no goal; the region test inside the
        // planner refuses those behind the door without a search.
        if let Some(mut leg) = plan_path_with(nav, Some(&landmarks), at, path[goal], r) {
            leg.extend_from_slice(&path[goal + 1..]);
            return Some(leg);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use world::MapSpec;

    /// The Apartment's nav grid with room B's door closed or open.
    fn nav(open: bool) -> NavGrid {
        let spec = MapSpec::apartment();
        let obstacles = spec.obstacles_with_doors(|_| Some(open));
        NavGrid::build(&obstacles, &spec.extent(), 0.1)
    }

    /// Along the corridor, into room B through its door (x 6, y 5.5) and back out.
    const INTO_B: [(f64, f64); 5] = [
        (3.0, 4.75),
        (6.0, 4.75),
        (6.0, 7.0),
        (6.0, 4.75),
        (10.0, 4.75),
    ];

    #[test]
    fn a_closed_door_blocks_the_path_ahead_an_open_one_does_not() {
        let (closed, open) = (nav(false), nav(true));
        let at = (6.0, 4.9); // in the corridor, facing the door, on segment 1 -> 2
        assert!(path_blocked_ahead(&closed, &INTO_B, 1, at, 0.2, 2.0));
        assert!(!path_blocked_ahead(&open, &INTO_B, 1, at, 0.2, 2.0));
        // Far from the door the horizon does not reach it.
        assert!(!path_blocked_ahead(
            &closed,
            &INTO_B,
            0,
            (3.2, 4.75),
            0.2,
            2.0
        ));
        // Back out of room B and heading east on segment 3, which starts where segments 0 and
        // 1 meet: the path ahead leads away from the door. A nearest-segment search would pick
        // segment 0 there and see the door ahead; the follower's own segment counts.
        assert!(!path_blocked_ahead(
            &closed,
            &INTO_B,
            3,
            (6.0, 4.75),
            0.2,
            2.0
        ));
        assert!(path_blocked_ahead(
            &closed,
            &INTO_B,
            1,
            (6.0, 4.75),
            0.2,
            2.0
        ));
        // No segment left: nothing ahead.
        assert!(!path_blocked_ahead(
            &closed,
            &INTO_B,
            4,
            (10.0, 4.75),
            0.2,
            2.0
        ));
    }

    #[test]
    fn the_detour_skips_the_room_behind_the_closed_door() {
        let closed = nav(false);
        let route = detour_route(&closed, &INTO_B, 1, (6.0, 4.9), 0.2).expect("a way on");
        // It heads on to the corridor's east end without entering room B (y > 5.5).
        assert_eq!(route.last(), Some(&(10.0, 4.75)));
        assert!(route.iter().all(|p| p.1 < 5.5), "{route:?}");
        // With the door open the next waypoint, inside room B, is reachable: no detour around.
        let open = detour_route(&nav(true), &INTO_B, 1, (6.0, 4.9), 0.2).unwrap();
        assert!(open.iter().any(|p| p.1 > 6.5), "{open:?}");
    }

    #[test]
    fn shut_in_there_is_no_detour() {
        // Inside room B with its door closed, every later waypoint is outside.
        let closed = nav(false);
        let route = [(6.0, 7.0), (6.0, 4.75), (10.0, 4.75)];
        assert!(detour_route(&closed, &route, 0, (6.0, 7.0), 0.2).is_none());
    }
}
