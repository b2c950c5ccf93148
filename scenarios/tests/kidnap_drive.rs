//! After the kidnap the robot keeps driving its route (rejoined from the teleport target), so
//! the localizers get corrections to recover with: the built-in `kidnapped`, 8 trials.

use scenarios::log::LogEvent;
use scenarios::runner::{prepare, simulate};
use scenarios::spec::builtin;

#[test]
fn the_kidnapped_robot_keeps_moving_after_the_teleport() {
    let sc = builtin("kidnapped").unwrap().unwrap();
    let p = prepare(&sc).unwrap();
    let speed = sc.spec.route.max_speed_mps.value;
    let mut travelled = Vec::new();
    for trial in 0..8 {
        let log = simulate(&p, 1, trial).unwrap();
        let k = log
            .ticks
            .iter()
            .position(|t| {
                t.events
                    .iter()
                    .any(|e| matches!(e, LogEvent::Kidnap { .. }))
            })
            .expect("every trial is kidnapped");
        let after = &log.ticks[k..];
        let d: f64 = after
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0].true_pose, w[1].true_pose);
                (b.x - a.x).hypot(b.y - a.y)
            })
            .sum();
        let window = after.last().unwrap().t - after[0].t;
        travelled.push((trial, d, window));
    }
    println!("(trial, metres after the kidnap, seconds): {travelled:?}");
    // Without the rejoin (the follower pursuing its old carrot from the new pose) 6 of these
    // 8 trials drove < 2 m after the kidnap (0.5-1.9 m; 28 m in all); with it every trial
    // drives >= 4.4 m (69 m in all; turns, back-offs and the route's end take the rest).
    for &(trial, d, window) in &travelled {
        assert!(
            d >= 4.0,
            "trial {trial}: {d:.2} m in {window:.1} s at <= {speed} m/s"
        );
    }
    let total: f64 = travelled.iter().map(|t| t.1).sum();
    assert!(total >= 50.0, "{total:.1} m in all");
}

/// Guards the random tour's start: with master seed 1, trials 19 and 44 of the built-in
/// `kidnapped` drew a start pose in a pocket from which no goal was reachable, and the simulation
/// failed ("no reachable goal for the random tour"), which scored all five localizers of
/// those trials as failures that were the harness's. Now such a start is drawn again.
#[test]
fn a_start_in_a_pocket_is_drawn_again_instead_of_failing_the_trial() {
    let sc = builtin("kidnapped").unwrap().unwrap();
    let p = prepare(&sc).unwrap();
    for trial in [19, 44] {
        let log = simulate(&p, 1, trial).unwrap_or_else(|e| panic!("trial {trial}: {e}"));
        let start = log.ticks[0].true_pose;
        let end = log.ticks.last().unwrap().true_pose;
        let moved = (end.x - start.x).hypot(end.y - start.y);
        assert!(log.kidnap_t.is_some(), "trial {trial} is kidnapped");
        assert!(
            log.ticks.len() > 400,
            "trial {trial}: the whole 45 s is simulated"
        );
        println!("trial {trial}: start {start:?}, {moved:.1} m from it at the end");
    }
}
