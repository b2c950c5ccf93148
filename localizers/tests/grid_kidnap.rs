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
