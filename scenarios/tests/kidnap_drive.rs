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
    // drives >= 3.8 m (67 m in all, with goals drawn in the start's region; turns, back-offs
    // and the route's end take the rest).
    for &(trial, d, window) in &travelled {
        assert!(
            d >= 3.0,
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

/// A random tour from a fixed start in a pocket (free space the robot fits in, walled off from
/// the rest) cannot work on any trial: it is refused before anything runs, at the `start`
/// line, instead of failing every trial's simulation. The pocket is found, not hard-coded: the
/// smallest free region of the Apartment's nav grid at the tour's clearance.
#[test]
fn a_fixed_start_in_a_pocket_is_refused_up_front() {
    let sc = builtin("kidnapped").unwrap().unwrap();
    let p = prepare(&sc).unwrap();
    let r = 0.35_f64.max(p.model.footprint.reach());
    let mut w = world::World::new(&p.map, world::WorldConfig::default()).unwrap();
    let nav = w.nav_grid();
    let mut seen = vec![false; nav.width * nav.height];
    let mut pocket = None;
    for cy in 0..nav.height {
        for cx in 0..nav.width {
            if seen[cy * nav.width + cx] || !nav.passable(cx, cy, r) {
                continue;
            }
            let region = nav.region(cx, cy, r);
            for &(x, y) in &region {
                seen[y * nav.width + x] = true;
            }
            let area = region.len() as f64 * nav.resolution * nav.resolution;
            if area < 1.0 && pocket.is_none_or(|(a, _)| area < a) {
                pocket = Some((area, nav.center(cx, cy)));
            }
        }
    }
    let (area, (x, y)) = pocket.expect("the Apartment has pockets behind its furniture");
    println!("pocket of {area:.2} m^2 at ({x:.2}, {y:.2})");
    let text = format!(
        "name: pocket\ntrials: 2\nduration_s: 10\nstart: {{x: {x}, y: {y}, yaw_deg: 0}}\nroute:\n  random_tour: {{goals: 4, clearance_m: 0.35}}\ntask: {{type: tracking}}\n"
    );
    let sc = scenarios::spec::load_str(&text, "pocket.yaml", None).unwrap();
    let e = prepare(&sc).unwrap_err().to_string();
    assert!(e.starts_with("pocket.yaml:4:8: field `start`"), "{e}");
    assert!(e.contains("m^2 of free space"), "{e}");
}

/// Guards the up-front check of a drawn tour start: a map with no connected 1 m^2 where the
/// robot fits used to run, and every trial failed in the simulation ("every one of 20 start
/// poses ... lies in a pocket"), after the whole suite had been scheduled.
#[test]
fn a_map_too_narrow_for_the_robot_is_refused_before_running() {
    // A 2.8 m x 1.2 m corridor: a tour fits at 0.3 m clearance (1.3 m^2), not at 0.65 m.
    let dir = std::env::temp_dir().join(format!("locbench-narrow-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let map = dir.join("corridor.yaml");
    std::fs::write(
        &map,
        "name: corridor\nbounds: [0, 0, 3.2, 1.6]\nwalls:\n  - {from: [0, 0.1], to: [3.2, 0.1], thickness: 0.2}\n  - {from: [0, 1.5], to: [3.2, 1.5], thickness: 0.2}\n  - {from: [0.1, 0], to: [0.1, 1.6], thickness: 0.2}\n  - {from: [3.1, 0], to: [3.1, 1.6], thickness: 0.2}\n",
    )
    .unwrap();
    let scenario = |clearance: f64| {
        format!(
            "name: narrow\ntrials: 1\nduration_s: 5\nmap: {{file: {}}}\nroute:\n  random_tour: {{goals: 2, clearance_m: {clearance}}}\ntask: {{type: tracking}}\n",
            map.display()
        )
    };
    let wide = scenarios::spec::load_str(&scenario(0.65), "narrow.yaml", None).unwrap();
    let e = prepare(&wide).unwrap_err().to_string();
    assert!(e.contains("field `route.random_tour`"), "{e}");
    assert!(e.contains("clearance 0.65 m"), "{e}");
    assert!(e.contains("a largest region of 0.00 m^2"), "{e}");
    let narrow = scenarios::spec::load_str(&scenario(0.3), "narrow.yaml", None).unwrap();
    if let Err(e) = prepare(&narrow) {
        panic!("{e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
