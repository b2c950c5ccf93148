//! Tests of [`super::Landmarks`]: admissibility, optimality of the guided search, the
//! grid they belong to, and where the landmarks go.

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
    use crate::nav::{plan_path, plan_path_with};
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

/// A closet in the bottom-left corner (the first passable cells, row-major) and the main
/// room around it: the landmarks serve the main room.
#[test]
fn landmarks_go_to_the_largest_region_not_the_first_pocket() {
    use crate::geometry::{Obstacle, Rect};
    let extent = Rect {
        x0: 0.0,
        y0: 0.0,
        x1: 10.0,
        y1: 6.0,
    };
    let wall = |a, b| Obstacle::from_wall(a, b, 0.1);
    let walls = [
        wall((0.0, 0.05), (10.0, 0.05)),
        wall((0.0, 5.95), (10.0, 5.95)),
        wall((0.05, 0.0), (0.05, 6.0)),
        wall((9.95, 0.0), (9.95, 6.0)),
        // The closet: x, y < 1.5, closed on both inner sides.
        wall((1.5, 0.0), (1.5, 1.55)),
        wall((0.0, 1.5), (1.55, 1.5)),
    ];
    let g = NavGrid::build(&walls, &extent, 0.1);
    let r = 0.2;
    let first = g.nth_passable(r, 0).unwrap();
    let in_closet = |(cx, cy): (usize, usize)| {
        let (x, y) = g.center(cx, cy);
        x < 1.5 && y < 1.5
    };
    assert!(in_closet(first), "the closet must come first: {first:?}");
    let lm = Landmarks::build(&g, r);
    assert_eq!(lm.cells().len(), LANDMARKS);
    for &c in lm.cells() {
        assert!(
            !in_closet((c % g.width, c / g.width)),
            "landmark {c} in the closet"
        );
    }
    // And they bound paths in the main room: across it, the bound is the full distance.
    let cell = |x: f64, y: f64| {
        let (cx, cy) = g.cell(x, y).unwrap();
        cy * g.width + cx
    };
    assert!(lm.bound(cell(2.5, 3.0), cell(9.0, 3.0)) > 60.0);
}

#[test]
fn a_grid_with_no_room_for_the_disc_has_no_landmarks() {
    let g = apartment_grid();
    let lm = Landmarks::build(&g, 50.0);
    assert!(lm.cells().is_empty());
    assert_eq!(lm.bound(0, 1), 0.0);
}
