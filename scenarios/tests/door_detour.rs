//! A door that closes across the route: the robot must not stand at it for the rest of the
//! run, lap after lap. The route loops through room B's doorway; the door closes at 3 s, before the robot gets
//! there. The runner's detour (after a back-off, when the map with the doors as they are says
//! the path ahead is blocked) takes it on along the corridor instead.

use scenarios::runner::{prepare, simulate};
use scenarios::spec::load_str;

const SCENARIO: &str = r#"
name: door_detour
description: room B's door closes across the route
trials: 1
duration_s: 100
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[3.0, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75], [10.5, 4.75], [3.0, 4.75]]
  loop: true
  max_speed_mps: 0.5
events:
  - {at_s: 3, door: room_b, state: closed}
task: {type: tracking}
"#;

#[test]
fn the_robot_goes_on_past_a_door_closed_across_its_route() {
    let sc = load_str(SCENARIO, "door_detour.yaml", None).unwrap();
    let p = prepare(&sc).unwrap();
    // The robot drives on its true pose and there are no people: one trial says it all.
    for trial in 0..1 {
        let log = simulate(&p, 1, trial).unwrap();
        let after: Vec<_> = log.ticks.iter().filter(|t| t.t >= 3.0).collect();
        let metres: f64 = after
            .windows(2)
            .map(|w| {
                (w[1].true_pose.x - w[0].true_pose.x).hypot(w[1].true_pose.y - w[0].true_pose.y)
            })
            .sum();
        let max_x = after.iter().map(|t| t.true_pose.x).fold(f64::MIN, f64::max);
        let max_y = after.iter().map(|t| t.true_pose.y).fold(f64::MIN, f64::max);
        // Laps: visits to the corridor's east end (x > 9.5) separated by a return west of x 4.
        let (mut laps, mut east) = (0, false);
        for t in &after {
            if !east && t.true_pose.x > 9.5 {
                laps += 1;
                east = true;
            } else if east && t.true_pose.x < 4.0 {
                east = false;
            }
        }
        println!(
            "trial {trial}: {metres:.1} m after the door closed, max x {max_x:.2}, max y {max_y:.2}, {laps} laps"
        );
        // Without the detour the robot reaches the door by ~8 s and then only waits and backs
        // off 0.3 m at a time (measured over 45 s: 3.7 m driven after 3 s, never past x
        // 5.98). With it, over 100 s: 31.6 m, down the corridor to x 10.37 and back, twice.
        // Twice matters: a looped route repeats its first waypoint at each lap, and before the
        // follower merged repeated points the robot stood at the end of lap one for good.
        assert!(
            max_y < 5.5,
            "trial {trial}: entered room B through a closed door"
        );
        assert!(
            max_x > 9.5,
            "trial {trial}: never got past the door (max x {max_x:.2})"
        );
        assert!(laps >= 2, "trial {trial}: {laps} lap(s)");
        assert!(metres > 25.0, "trial {trial}: only {metres:.1} m");
    }
}
