//! `locbench run --mcap` then `locbench score`: trajectories produced elsewhere (TUM files and
//! bags) scored against a simulated trial's truth, merged into its results directory.

use std::path::{Path, PathBuf};
use std::process::Command;

use localizers::Pose2;
use scenarios::imported::TrialRecord;
use scenarios::report::Summary;
use scenarios::results::RunResult;
use scenarios::rosbag::encode::BagFile;
use scenarios::rosbag::messages::{
    Covariance6, Header, Pose, PoseWithCovariance, PoseWithCovarianceStamped, Quaternion,
    TfMessage, Time, Transform, TransformStamped, Vector3,
};
use scenarios::rosbag::metadata::Durability;

/// 5 s of tracking, one localizer.
const TINY: &str = r#"
name: tiny
trials: 1
duration_s: 5
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75]]
  max_speed_mps: 0.4
task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}
localizers:
  - {name: amcl, spec: {type: amcl, max_particles: 500, min_particles: 200}}
"#;

fn locbench(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .output()
        .expect("runs locbench");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Runs TINY with `--mcap` into a fresh directory; returns (results dir, trial dir).
fn run_tiny(tag: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("locbench-score-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let yaml = dir.join("tiny.yaml");
    std::fs::write(&yaml, TINY).unwrap();
    let out = dir.join("results");
    let (ok, text) = locbench(&["run", s(&yaml), "--out", s(&out), "--mcap", "-q", "-j", "1"]);
    assert!(ok, "{text}");
    (out.clone(), out.join("runs/tiny/0"))
}

fn result(trial: &Path, name: &str) -> RunResult {
    serde_json::from_str(&std::fs::read_to_string(trial.join(name).join("result.json")).unwrap())
        .unwrap()
}

fn header(t: f64) -> Header {
    Header {
        stamp: Time::from_secs(t),
        frame_id: "map".into(),
    }
}

#[test]
fn shifted_truth_as_tum_scores_its_offset_and_joins_the_summary() {
    let (out, trial) = run_tiny("tum");
    assert!(trial.join("trial.json").is_file() && trial.join("bag/metadata.yaml").is_file());
    let truth = std::fs::read_to_string(trial.join("amcl/truth.tum")).unwrap();
    let shifted: String = truth
        .lines()
        .map(|l| {
            let mut f: Vec<String> = l.split(' ').map(String::from).collect();
            f[1] = format!("{:.6}", f[1].parse::<f64>().unwrap() + 0.05);
            f.join(" ") + "\n"
        })
        .collect();
    let tum = out.join("shifted.tum");
    std::fs::write(&tum, shifted).unwrap();
    let (ok, text) = locbench(&[
        "score",
        s(&trial),
        "--estimate",
        s(&tum),
        "--name",
        "shifted",
    ]);
    assert!(ok, "{text}");
    let r = result(&trial, "shifted");
    let rmse = r.tracking.rmse_position_m.unwrap();
    // 6-decimal TUM text: within 1e-6 m of 0.05.
    assert!((rmse - 0.05).abs() < 1e-6, "rmse {rmse}");
    assert!(r.tracking.rmse_heading_deg.unwrap() < 1e-6);
    assert_eq!(r.localizer_kind, "external");
    assert!(
        r.success(),
        "0.05 m is within the 0.3 m criterion at every scan"
    );
    let sum = Summary::from_json(
        &std::fs::read_to_string(out.join("summary.json")).unwrap(),
        "s",
    )
    .unwrap();
    assert_eq!(sum.runs.len(), 2);
    assert!(
        sum.aggregate("tiny", "shifted")
            .is_some_and(|a| a.runs == 1)
    );
    // compare reads the merged directory like any other.
    let (ok, text) = locbench(&["compare", s(&out), s(&out)]);
    assert!(ok, "{text}");
    // Scoring again replaces the run instead of adding one.
    let (ok, _) = locbench(&[
        "score",
        s(&trial),
        "--estimate",
        s(&tum),
        "--name",
        "shifted",
    ]);
    assert!(ok);
    let sum = Summary::from_json(
        &std::fs::read_to_string(out.join("summary.json")).unwrap(),
        "s",
    )
    .unwrap();
    assert_eq!(sum.runs.len(), 2);
    // A simulated localizer's name is refused; a malformed TUM names its line.
    let (ok, text) = locbench(&["score", s(&trial), "--estimate", s(&tum), "--name", "amcl"]);
    assert!(!ok && text.contains("choose another --name"), "{text}");
    let bad = out.join("bad.tum");
    std::fs::write(&bad, "# header\n0.1 1 2 0 0 0 0 1\n0.2 1 2 0 0 0 1\n").unwrap();
    let (ok, text) = locbench(&["score", s(&trial), "--estimate", s(&bad)]);
    assert!(
        !ok && text.contains("bad.tum:3: expected 8 fields"),
        "{text}"
    );
    std::fs::remove_dir_all(out.parent().unwrap()).unwrap();
}

#[test]
fn bags_score_amcl_pose_tf_and_the_runs_own_estimates() {
    let (out, trial) = run_tiny("bag");
    let rec = TrialRecord::read(&trial.join("trial.json")).unwrap();
    // An /amcl_pose bag: the truth + 0.05 m in y; and /tf map -> odom = truth (-) odometry.
    let path = out.join("external.mcap");
    let mut bag = BagFile::create(&path).unwrap();
    let pose = bag
        .topic(
            "/amcl_pose",
            "geometry_msgs/msg/PoseWithCovarianceStamped",
            Durability::Volatile,
        )
        .unwrap();
    let tf = bag
        .topic("/tf", "tf2_msgs/msg/TFMessage", Durability::Volatile)
        .unwrap();
    for k in &rec.ticks {
        let p = k.true_pose;
        let msg = PoseWithCovarianceStamped {
            header: header(k.t),
            pose: PoseWithCovariance {
                pose: Pose::planar(p.x, p.y + 0.05, p.theta),
                covariance: Covariance6([0.0; 36]),
            },
        };
        bag.write(pose, Time::from_secs(k.t).nanos(), &msg).unwrap();
        let m2o: Pose2 = p.compose(&k.odom_pose.inverse());
        let t = TransformStamped {
            header: header(k.t),
            child_frame_id: "odom".into(),
            transform: Transform {
                translation: Vector3 {
                    x: m2o.x,
                    y: m2o.y,
                    z: 0.0,
                },
                rotation: Quaternion::from_yaw(m2o.theta),
            },
        };
        bag.write(
            tf,
            Time::from_secs(k.t).nanos(),
            &TfMessage {
                transforms: vec![t],
            },
        )
        .unwrap();
    }
    bag.finish().unwrap();
    let (ok, text) = locbench(&[
        "score",
        s(&trial),
        "--estimate",
        s(&path),
        "--name",
        "bag_pose",
    ]);
    assert!(ok && text.contains("/amcl_pose"), "{text}");
    let rmse = result(&trial, "bag_pose").tracking.rmse_position_m.unwrap();
    assert!((rmse - 0.05).abs() < 1e-12, "rmse {rmse}");
    let (ok, text) = locbench(&[
        "score",
        s(&trial),
        "--estimate",
        s(&path),
        "--topic",
        "/tf",
        "--name",
        "bag_tf",
    ]);
    assert!(ok, "{text}");
    let rmse = result(&trial, "bag_tf").tracking.rmse_position_m.unwrap();
    assert!(
        rmse < 1e-9,
        "map->odom composed with the run's odometry is the truth: {rmse}"
    );
    // The trial's own bag (--mcap) holds amcl's estimates: scoring them reproduces its run.
    let bag_dir = trial.join("bag");
    let (ok, text) = locbench(&[
        "score",
        s(&trial),
        "--estimate",
        s(&bag_dir),
        "--topic",
        "/locbench/amcl/pose",
        "--name",
        "amcl_again",
    ]);
    assert!(ok, "{text}");
    let (a, b) = (result(&trial, "amcl"), result(&trial, "amcl_again"));
    let (ra, rb) = (
        a.tracking.rmse_position_m.unwrap(),
        b.tracking.rmse_position_m.unwrap(),
    );
    assert!((ra - rb).abs() < 1e-12, "{ra} vs {rb}");
    assert_eq!(a.tracking.success, b.tracking.success);
    // A truncated MCAP names the file and the byte offset.
    let bytes = std::fs::read(&path).unwrap();
    let cut = out.join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let (ok, text) = locbench(&["score", s(&trial), "--estimate", s(&cut)]);
    assert!(!ok && text.contains("cut.mcap: at byte offset "), "{text}");
    std::fs::remove_dir_all(out.parent().unwrap()).unwrap();
}
