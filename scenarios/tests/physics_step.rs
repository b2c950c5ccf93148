//! `physics: {dt_s: ...}` reaches the simulated world: the same scenario at a finer step has
//! the same 10 Hz scan times but its own trajectory, and both drive the route.

use scenarios::runner::{prepare, simulate};
use scenarios::spec::load_str;

fn scenario(physics: &str) -> String {
    format!(
        r#"
name: physics_step
trials: 1
duration_s: 12
lidar: {{noise: {{sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}}}
route:
  waypoints: [[3.0, 4.75], [6.0, 4.75], [9.5, 4.75]]
  max_speed_mps: 0.5
task: {{type: tracking}}
{physics}
"#
    )
}

#[test]
fn a_finer_physics_step_keeps_the_scan_times_and_changes_the_trajectory() {
    let run = |physics: &str| {
        let sc = load_str(&scenario(physics), "physics_step.yaml", None).unwrap();
        let p = prepare(&sc).unwrap();
        simulate(&p, 1, 0).unwrap()
    };
    let coarse = run("");
    let fine = run("physics: {dt_s: 0.01}");
    let times = |l: &scenarios::log::SensorLog| l.ticks.iter().map(|t| t.t).collect::<Vec<_>>();
    assert_eq!(coarse.ticks.len(), 120);
    assert_eq!(times(&coarse), times(&fine));
    let driven = |l: &scenarios::log::SensorLog| {
        l.ticks
            .windows(2)
            .map(|w| {
                (w[1].true_pose.x - w[0].true_pose.x).hypot(w[1].true_pose.y - w[0].true_pose.y)
            })
            .sum::<f64>()
    };
    let (a, b) = (driven(&coarse), driven(&fine));
    println!("driven: {a:.3} m at 0.02 s, {b:.3} m at 0.01 s");
    assert!(a > 3.0 && b > 3.0, "{a} {b}");
    assert!((a - b).abs() < 0.1, "{a} {b}");
    assert_ne!(
        coarse.ticks.last().unwrap().true_pose,
        fine.ticks.last().unwrap().true_pose,
        "the step did not reach the world"
    );
}
