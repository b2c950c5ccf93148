//! Random tours: a seeded sequence of free goals, each reachable from the last, and the
//! planned path through them, so every seed drives a different route on any map (the
//! Apartment rasterized, or a ROS map_server file).

use std::collections::VecDeque;

use rand::RngExt;
use world::Xoshiro256PlusPlus;

use super::planner::Planner;
use crate::error::RobotError;

/// A generated tour.
#[derive(Debug, Clone, PartialEq)]
pub struct Tour {
    /// The goals in visiting order (world frame, m).
    pub goals: Vec<(f64, f64)>,
    /// The planned waypoints from the start through every goal (start excluded).
    pub waypoints: Vec<(f64, f64)>,
}

/// Draws `n_goals` goals uniformly among the passable cells connected to `start`, each at
/// least `min_leg` metres (straight line) from the previous one, and plans the legs. Only
/// `rng` decides, so the same seed gives the same tour.
pub fn random_tour(
    planner: &Planner,
    start: (f64, f64),
    rng: &mut Xoshiro256PlusPlus,
    n_goals: usize,
    min_leg: f64,
) -> Result<Tour, RobotError> {
    let unsatisfiable = |problem: String| {
        RobotError::invalid(
            "<random tour>",
            "start",
            "a start with reachable free space",
            problem,
        )
    };
    let s = planner
        .nearest_passable(start.0, start.1, 0.5)
        .ok_or_else(|| unsatisfiable(format!("no passable cell within 0.5 m of {start:?}")))?;
    let reachable = connected_cells(planner, s);
    if reachable.len() < 2 {
        return Err(unsatisfiable(format!(
            "only {} reachable cell(s) from {start:?}",
            reachable.len()
        )));
    }
    let mut goals = Vec::with_capacity(n_goals);
    let mut waypoints = Vec::new();
    let mut from = start;
    for _ in 0..n_goals {
        // Up to 64 draws for a goal far enough away; then take the last draw anyway (a small
        // map may not have min_leg of room).
        let mut goal = planner.center(reachable[rng.random_range(0..reachable.len())]);
        for _ in 0..64 {
            if (goal.0 - from.0).hypot(goal.1 - from.1) >= min_leg {
                break;
            }
            goal = planner.center(reachable[rng.random_range(0..reachable.len())]);
        }
        // Connected by construction, so the plan exists.
        let leg = planner
            .plan(from, goal)
            .ok_or_else(|| unsatisfiable(format!("no path from {from:?} to {goal:?}")))?;
        waypoints.extend(leg);
        goals.push(goal);
        from = goal;
    }
    Ok(Tour { goals, waypoints })
}

/// The passable cells 8-connected to `seed`, in index order.
fn connected_cells(planner: &Planner, seed: usize) -> Vec<usize> {
    let mut seen = vec![false; planner.cell_count()];
    let mut queue = VecDeque::from([seed]);
    seen[seed] = true;
    while let Some(c) = queue.pop_front() {
        for (n, _) in planner.neighbours(c) {
            if !seen[n] {
                seen[n] = true;
                queue.push_back(n);
            }
        }
    }
    (0..seen.len()).filter(|&i| seen[i]).collect()
}
