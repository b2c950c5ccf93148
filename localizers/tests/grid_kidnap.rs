//! Kidnap recovery of the grid localizer: with the probability floor a teleported robot is
//! found again; without it the belief stays where the robot was.

mod grid_support;

use std::sync::Arc;

use grid_support::{Step, TOUR, apartment, drive, mount, odom_of, odometry_from, route};
use localizers::{GridConfig, GridLocalizer, Initialization, Localizer};

/// The kitchen loop the robot is teleported into.
const KITCHEN: &[(f64, f64)] = &[(10.2, 3.3), (7.8, 3.3), (7.8, 0.8), (10.2, 0.8)];

/// Tracks the tour up to the corridor (x = 5.9 m), then teleports the robot 4.6 m into the
/// kitchen while the odometry carries on seamlessly; returns the steps after the kidnap.
fn kidnapped(cfg: GridConfig) -> Vec<Step> {
    let map = apartment();
    let before = route(TOUR, 0.05, 10f64.to_radians());
    let before = &before[..200];
    let after = route(KITCHEN, 0.05, 10f64.to_radians());
    let odom_before: Vec<_> = before.iter().map(odom_of).collect();
    let odom_after = odometry_from(&odom_before[odom_before.len() - 1], &after);
    let mut loc = GridLocalizer::new(Arc::new(map.clone()), mount(), cfg).expect("grid");
    loc.initialize(&Initialization::Tracking {
        mean: before[0],
        covariance: [[0.04, 0.0, 0.0], [0.0, 0.04, 0.0], [0.0, 0.0, 0.01]],
    })
    .expect("init");
    let tracked = drive(&mut loc, &map, before, &odom_before);
    assert!(tracked[199].error < 0.3, "tracking before the kidnap");
    assert!(
        before[199].distance(&after[0]) > 4.0,
        "a kidnap, not a nudge"
    );
    drive(&mut loc, &map, &after[1..], &odom_after[1..])
}

/// First step index from which the error stays below `tol` to the end.
fn settled(steps: &[Step], tol: f64) -> Option<usize> {
    let last_bad = steps.iter().rposition(|s| s.error >= tol);
    match last_bad {
        None => Some(0),
        Some(i) if i + 1 < steps.len() => Some(i + 1),
        Some(_) => None,
    }
}

#[test]
fn with_the_floor_a_kidnapped_grid_recovers() {
    let steps = kidnapped(GridConfig::with_resolution(0.3, 15.0));
    let at = settled(&steps, 0.3).expect("recovers");
    let reactivated: usize = steps[..at.max(1)].iter().map(|s| s.injected).sum();
    let tail_max = steps[at..].iter().map(|s| s.error).fold(0.0, f64::max);
    println!(
        "floor on: error < 0.3 m from scan {at} after the kidnap ({:.2} m driven), \
         {reactivated} cells reactivated, then max error {tail_max:.3} m",
        at as f64 * 0.05
    );
    assert!(at <= 60, "recovered only after {at} scans");
    assert!(reactivated > 0);
    assert!(!steps.last().unwrap().lost);
}

#[test]
fn without_the_floor_a_kidnapped_grid_stays_lost() {
    let mut cfg = GridConfig::with_resolution(0.3, 15.0);
    cfg.kidnap_floor = 0.0;
    let steps = kidnapped(cfg);
    let min_tail = steps[steps.len() / 2..]
        .iter()
        .map(|s| s.error)
        .fold(f64::INFINITY, f64::min);
    println!(
        "floor off: error never below {min_tail:.3} m over the second half of the {} scans after the kidnap",
        steps.len()
    );
    assert!(steps.iter().all(|s| s.injected == 0));
    assert!(min_tail > 1.0, "min error {min_tail}");
}

/// Three identical walled rooms, 8 m apart, in unknown space: a scan taken in one fits all
/// three equally. Each is 5 m x 4 m inside, with a 1 m x 0.5 m box near one corner so the
/// pose within a room is determined. 0.05 m cells.
fn triplets() -> localizers::OccupancyGrid {
    use localizers::CellState;
    let (w, h) = (460usize, 100usize);
    let mut cells = vec![CellState::Unknown; w * h];
    for room in 0..3 {
        let x0 = 10 + room * 160;
        for iy in 10..=92 {
            for ix in x0..=x0 + 102 {
                let wall = ix == x0 || ix == x0 + 102 || iy == 10 || iy == 92;
                let in_box = (x0 + 15..x0 + 35).contains(&ix) && (20..30).contains(&iy);
                cells[iy * w + ix] = if wall || in_box {
                    CellState::Occupied
                } else {
                    CellState::Free
                };
            }
        }
    }
    localizers::OccupancyGrid::new(w, h, 0.05, 0.0, 0.0, cells).expect("valid map")
}

/// Guards the grid's lost signal. It used to be raised whenever the dominant mode held less
/// than half the mass: on a map of look-alike places (here three identical rooms) the belief
/// splits between them while every scan fits, and the flag stayed up for the whole run. Now it
/// also needs evidence (the scans fitting worse than they used to): none while the scans fit,
/// raised within a few corrections of a kidnap.
#[test]
fn an_ambiguous_belief_whose_scans_fit_is_not_lost_and_a_kidnap_is() {
    use localizers::Pose2;
    let map = triplets();
    let mut loc = GridLocalizer::new(
        Arc::new(map.clone()),
        mount(),
        GridConfig::with_resolution(0.3, 15.0),
    )
    .expect("grid");
    // The same pose in each room: the belief starts (and stays) split three ways.
    let truth0 = Pose2::new(2.5, 2.6, 0.0);
    let twins: Vec<Pose2> = (0..3)
        .map(|k| Pose2::new(truth0.x + 8.0 * k as f64, truth0.y, truth0.theta))
        .collect();
    localizers::Localizer::initialize_particles(&mut loc, &twins).expect("init");
    let along: Vec<Pose2> = (0..30)
        .map(|i| Pose2::new(truth0.x + 0.05 * i as f64, truth0.y, 0.0))
        .collect();
    let odom: Vec<_> = along.iter().map(odom_of).collect();
    let steps = drive(&mut loc, &map, &along, &odom);
    let corrections: Vec<&Step> = steps.iter().filter(|s| s.corrected).collect();
    assert!(corrections.len() >= 5, "{} corrections", corrections.len());
    for s in &corrections {
        assert!(
            s.mass < 0.5,
            "the belief stays split between the rooms: {}",
            s.mass
        );
        assert!(!s.lost, "lost while every scan fits (mass {})", s.mass);
    }
    // Kidnap: the robot is turned 90 degrees and moved 1 m inside its room, the odometry
    // says it kept driving straight.
    let last = *along.last().unwrap();
    let after: Vec<Pose2> = (0..40)
        .map(|i| {
            Pose2::new(
                last.x - 1.0,
                1.5 + 0.05 * i as f64,
                std::f64::consts::FRAC_PI_2,
            )
        })
        .collect();
    let odom_after: Vec<_> = (1..=40)
        .map(|i| odom_of(&Pose2::new(last.x + 0.05 * i as f64, last.y, 0.0)))
        .collect();
    let steps = drive(&mut loc, &map, &after, &odom_after);
    let first_lost = steps.iter().filter(|s| s.corrected).position(|s| s.lost);
    assert!(
        first_lost.is_some_and(|k| k < 5),
        "lost signal within 5 corrections of the kidnap: {first_lost:?}"
    );
}
