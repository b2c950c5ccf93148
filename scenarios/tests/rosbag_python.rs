//! The bag a locbench trial writes, read back by independent ROS 2 readers: the Python
//! packages `mcap` + `mcap-ros2-support` (the MCAP file, decoded from its `ros2msg` schemas)
//! and `rosbags` (the rosbag2 directory through `metadata.yaml`). The script
//! `tests/python/read_bag.py` decodes every message of every topic with both and checks the
//! counts and exact values this test writes to a JSON sidecar.
//!
//! Python: `$LOCBENCH_PYTHON`, else the repository's `.ci/venv/bin/python3` (`.ci/run`
//! creates it); the test skips, saying why, when neither has the packages.

use std::path::{Path, PathBuf};
use std::process::Command;

use scenarios::log::SensorLog;
use scenarios::rosbag::{Track, record_track, write_rosbag2};
use scenarios::runner::{prepare, simulate};
use scenarios::spec::load_str;
use serde_json::{Value, json};

/// 6 s kidnapped run (kidnap at 3 s) with room B's door closing at 2 s.
const SCENARIO: &str = r#"
name: bag_check
trials: 1
duration_s: 6
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75]]
  max_speed_mps: 0.4
task: {type: kidnapped, kidnap_at_s: 3, min_distance_m: 2}
events:
  - {at_s: 2, door: room_b, state: closed}
localizers:
  - {name: amcl, spec: {type: amcl, max_particles: 800, min_particles: 200}}
"#;

fn python() -> Result<PathBuf, String> {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let candidates: Vec<PathBuf> = std::env::var_os("LOCBENCH_PYTHON")
        .map(PathBuf::from)
        .into_iter()
        .chain([repo.join(".ci/venv/bin/python3")])
        .collect();
    for py in &candidates {
        let ok = Command::new(py)
            .args(["-c", "import mcap, mcap_ros2, rosbags"])
            .output()
            .is_ok_and(|o| o.status.success());
        if ok {
            return Ok(py.clone());
        }
    }
    Err(format!(
        "none of {candidates:?} imports mcap, mcap_ros2 and rosbags (run .ci/run or set LOCBENCH_PYTHON)"
    ))
}

fn log() -> SensorLog {
    let sc = load_str(SCENARIO, "<test>", None).expect("valid scenario");
    let p = prepare(&sc).expect("prepares");
    let mut log = simulate(&p, 3, 0).expect("simulates");
    // Upside down, to exercise the roll = pi mount transform.
    log.mount.inverted = true;
    // The Apartment's walls return every beam: one no-return reading to check +inf survives.
    log.ticks[0].scan.ranges[0] = f32::INFINITY;
    log
}

/// Counts and exact values the readers must find.
fn sidecar(log: &SensorLog, track: &Track) -> Value {
    let n = log.ticks.len();
    let with_events: Vec<usize> = (0..n)
        .filter(|&i| !log.ticks[i].events.is_empty())
        .collect();
    let est: Vec<usize> = (0..n)
        .filter(|&i| track.steps[i].estimate.is_some())
        .collect();
    let clouds: Vec<usize> = (0..n)
        .filter(|&i| track.steps[i].particles.is_some())
        .collect();
    let scan = &log.ticks[0].scan;
    let inf = scan
        .ranges
        .iter()
        .position(|r| r.is_infinite())
        .expect("a beam with no return");
    let fin = scan
        .ranges
        .iter()
        .position(|r| r.is_finite())
        .expect("a return");
    let occupied = log
        .map
        .cells()
        .iter()
        .position(|c| *c == localizers::CellState::Occupied)
        .expect("a wall");
    let last = &log.ticks[n - 1];
    let e0 = track.steps[est[0]].estimate.expect("estimate");
    let cloud0 = track.steps[clouds[0]]
        .particles
        .as_ref()
        .expect("particles");
    let yaw = log.mount.pose.theta;
    let c = |topic: &str, index: usize, path: &str, value: Value| json!({"topic": topic, "index": index, "path": path, "value": value, "tol": 1e-12});
    json!({
        "profile": "ros2",
        "counts": {
            "/clock": n, "/tf": n, "/tf_static": 1, "/map": 1, "/odom": n, "/scan": n,
            "/ground_truth": n, "/locbench/events": with_events.len(),
            "/locbench/amcl/pose": est.len(), "/locbench/amcl/particles": clouds.len(),
        },
        "checks": [
            c("/scan", 0, "header.frame_id", json!("laser")),
            c("/scan", 0, &format!("ranges.{inf}"), json!("inf")),
            c("/scan", 0, &format!("ranges.{fin}"), json!(f64::from(scan.ranges[fin]))),
            c("/scan", 0, "angle_increment", json!(f64::from(scan.angle_increment as f32))),
            c("/scan", 0, "header.stamp.nanosec", json!(((log.ticks[0].t * 1e9).round() as i64) % 1_000_000_000)),
            c("/odom", n - 1, "pose.pose.position.x", json!(last.odom_pose.x)),
            c("/odom", n - 1, "child_frame_id", json!("base_link")),
            c("/ground_truth", n - 1, "pose.position.y", json!(last.true_pose.y)),
            c("/ground_truth", 0, "header.frame_id", json!("map")),
            c("/tf", 0, "transforms.0.child_frame_id", json!("base_link")),
            c("/tf_static", 0, "transforms.0.transform.rotation.x", json!((yaw / 2.0).cos())),
            c("/tf_static", 0, "transforms.0.transform.rotation.w", json!(0.0)),
            c("/tf_static", 0, "transforms.0.transform.translation.x", json!(log.mount.pose.x)),
            c("/map", 0, "info.width", json!(log.map.width())),
            c("/map", 0, "info.resolution", json!(f64::from(log.map.resolution() as f32))),
            c("/map", 0, &format!("data.{occupied}"), json!(100)),
            c("/map", 0, "info.origin.position.x", json!(log.map.origin().x)),
            c("/clock", n - 1, "clock.sec", json!(last.t.floor())),
            c("/locbench/events", 0, "markers.0.text", json!(log.ticks[with_events[0]].events[0].describe())),
            c("/locbench/amcl/pose", 0, "pose.pose.position.x", json!(e0.pose.x)),
            c("/locbench/amcl/pose", 0, "pose.covariance.0", json!(e0.covariance[0][0])),
            c("/locbench/amcl/pose", 0, "pose.covariance.35", json!(e0.covariance[2][2])),
            c("/locbench/amcl/particles", 0, &format!("poses.{}.position.x", cloud0.len() - 1), json!(cloud0[cloud0.len() - 1].x)),
        ],
    })
}

#[test]
fn python_readers_decode_every_topic() {
    let py = match python() {
        Ok(p) => p,
        Err(why) => {
            println!("SKIPPED python_readers_decode_every_topic: {why}");
            return;
        }
    };
    let log = log();
    assert!(
        log.ticks.iter().any(|t| !t.events.is_empty()),
        "the run has events"
    );
    let sc = load_str(SCENARIO, "<test>", None).expect("valid scenario");
    let track = record_track("amcl", &log, sc.localizers()[0].spec.as_ref().unwrap(), 11);
    let dir = std::env::temp_dir().join(format!("locbench-bag-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bag = dir.join("bag");
    write_rosbag2(&bag, &log, std::slice::from_ref(&track)).expect("writes the bag");
    assert!(bag.join("metadata.yaml").is_file() && bag.join("bag_0.mcap").is_file());
    let side = dir.join("expected.json");
    std::fs::write(
        &side,
        serde_json::to_vec_pretty(&sidecar(&log, &track)).unwrap(),
    )
    .unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/read_bag.py");
    let out = Command::new(&py)
        .arg(&script)
        .arg(&bag)
        .arg(&side)
        .output()
        .expect("runs python");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{text}");
    assert!(out.status.success(), "read_bag.py failed:\n{text}");
    assert!(text.contains("0 failures"), "{text}");
    std::fs::remove_dir_all(&dir).unwrap();
}
