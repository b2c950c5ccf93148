//! After a kidnap the robot must keep driving: the route follower still pursues the old path
//! from the new pose (usually behind a wall), so it stalls on the obstacle ahead and the
//! localizers get almost no corrections. [`rejoin_route`] plans from the teleport target back
//! to where the robot was heading and continues the route from there, so the kidnapped task
//! measures recovery on a moving robot (as the chapter's experiments do).

use world::{NavGrid, plan_path};

/// Index of the segment `route[i] -> route[i + 1]` nearest to `p` (the first one on ties, so
/// a looped route repeated lap after lap resolves to its first lap).
pub fn nearest_segment(route: &[(f64, f64)], p: (f64, f64)) -> Option<usize> {
    let d2 = |a: (f64, f64), b: (f64, f64)| {
        let (qx, qy) = project_on_segment(a, b, p);
        (qx - p.0).powi(2) + (qy - p.1).powi(2)
    };
    let mut best: Option<(usize, f64)> = None;
    for (i, w) in route.windows(2).enumerate() {
        let d = d2(w[0], w[1]);
        if best.is_none_or(|(_, b)| d < b) {
            best = Some((i, d));
        }
    }
    best.map(|(i, _)| i)
}

/// The point of segment `a -> b` nearest to `p` (`a` for a zero-length segment).
pub fn project_on_segment(a: (f64, f64), b: (f64, f64), p: (f64, f64)) -> (f64, f64) {
    let (vx, vy) = (b.0 - a.0, b.1 - a.1);
    let len2 = vx * vx + vy * vy;
    let u = if len2 > 0.0 {
        (((p.0 - a.0) * vx + (p.1 - a.1) * vy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a.0 + u * vx, a.1 + u * vy)
}

/// The route to follow after a teleport from `from` to `to`: an A* path (for a disc of radius
/// `r` on `nav`) from `to` to the end of the segment the robot was on at `from`, then the rest
/// of `route`. When that waypoint is unreachable the next ones are tried (up to 8); `None`
/// when none is, or the route has no segment left.
pub fn rejoin_route(
    nav: &NavGrid,
    route: &[(f64, f64)],
    from: (f64, f64),
    to: (f64, f64),
    r: f64,
) -> Option<Vec<(f64, f64)>> {
    let i = nearest_segment(route, from)?;
    for goal in (i + 1..route.len()).take(8) {
        if let Some(mut leg) = plan_path(nav, to, route[goal], r) {
            leg.extend_from_slice(&route[goal + 1..]);
            return Some(leg);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_segment_projects_onto_segments_and_prefers_the_first_lap() {
        let square = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0), (0.0, 0.0)];
        assert_eq!(nearest_segment(&square, (2.0, 0.3)), Some(0));
        assert_eq!(nearest_segment(&square, (3.8, 2.0)), Some(1));
        assert_eq!(nearest_segment(&square, (1.0, 3.9)), Some(2));
        // Two laps: the same point resolves to lap one.
        let two: Vec<_> = square.iter().chain(&square[1..]).copied().collect();
        assert_eq!(nearest_segment(&two, (3.8, 2.0)), Some(1));
        assert_eq!(nearest_segment(&[(1.0, 1.0)], (0.0, 0.0)), None);
    }

    #[test]
    fn rejoined_route_starts_at_the_target_and_continues_the_old_one() {
        let mut w = world::World::apartment();
        let nav = w.nav_grid();
        // A corridor route; the robot was on its second segment near (6, 4.75) and lands in
        // the living room at (3.5, 2).
        let route = [(1.0, 4.75), (5.0, 4.75), (8.0, 4.75), (11.0, 4.75)];
        let p = rejoin_route(&nav, &route, (6.0, 4.8), (3.5, 2.0), 0.2).unwrap();
        // The plan leaves from the target (its start excluded) and reaches (8, 4.75), then
        // the rest of the route.
        assert_eq!(&p[p.len() - 2..], &[(8.0, 4.75), (11.0, 4.75)]);
        // Every step of the plan, from the target on, is passable for the disc (it goes
        // through the opening at x 3.0-4.5, y 4, not through the wall).
        let from_target: Vec<_> = std::iter::once((3.5, 2.0)).chain(p.clone()).collect();
        for s in from_target.windows(2) {
            assert!(nav.segment_passable(s[0], s[1], 0.2), "{s:?}");
        }
        // The route's end has no segment after it: nothing to rejoin but the last waypoint.
        let end = rejoin_route(&nav, &route, (11.0, 4.75), (3.5, 2.0), 0.2).unwrap();
        assert_eq!(end.last(), Some(&(11.0, 4.75)));
    }
}
