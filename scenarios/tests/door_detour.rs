//! A door that closes across the route: the robot must not stand at it for the rest of the
//! run. The route loops through room B's doorway; the door closes at 3 s, before the robot gets
//! there. The runner's detour (after a back-off, when the map with the doors as they are says
//! the path ahead is blocked) takes it on along the corridor instead.

use scenarios::runner::{prepare, simulate};
use scenarios::spec::load_str;

const SCENARIO: &str = r#"
name: door_detour
description: room B's door closes across the route
trials: 1
duration_s: 45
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
        println!(
            "trial {trial}: {metres:.1} m after the door closed, max x {max_x:.2}, max y {max_y:.2}"
        );
        // Without the detour the robot reaches the door by ~8 s and then only waits and backs
        // off 0.3 m at a time for the remaining 37 s (measured: 3.7 m driven after 3 s, never
        // past x 5.98). With it: 13.8 m, down the corridor to x 10.37 and back.
        assert!(
            max_y < 5.5,
            "trial {trial}: entered room B through a closed door"
        );
        assert!(
            max_x > 9.5,
            "trial {trial}: never got past the door (max x {max_x:.2})"
        );
        assert!(metres > 10.0, "trial {trial}: only {metres:.1} m");
    }
}
