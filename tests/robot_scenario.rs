//! A scenario's `robot:` block with a URDF: its overrides reach the loader, and a URDF error
//! points at the scenario's `urdf:` line first, then at the URDF's own line.

use std::path::{Path, PathBuf};
use std::process::Command;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-robot-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A tiny tracking scenario whose line 10 is `robot: {robot}`.
fn scenario(robot: &str) -> String {
    format!(
        "name: robot\ntrials: 1\nduration_s: 2\nroute:\n  waypoints: [[2.0, 3.0], [3.75, 3.2]]\n  max_speed_mps: 0.5\ntask: {{type: tracking}}\nlocalizers:\n  - {{name: ok, spec: {{type: mcl, max_particles: 100}}}}\nrobot: {robot}\n"
    )
}

/// A four-wheel skid steer, its line 3 the front left wheel's joint origin (`origin`).
fn skid_urdf(origin: &str) -> String {
    let wheel = |n: &str, xyz: &str| {
        format!(
            "<link name=\"{n}\"><collision><origin rpy=\"1.5708 0 0\"/><geometry><cylinder radius=\"0.04\" length=\"0.03\"/></geometry></collision><inertial><mass value=\"0.2\"/><inertia ixx=\"0.0001\" ixy=\"0\" ixz=\"0\" iyy=\"0.0001\" iyz=\"0\" izz=\"0.0001\"/></inertial></link><joint name=\"{n}_joint\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"{n}\"/><origin xyz=\"{xyz}\"/><axis xyz=\"0 1 0\"/></joint>\n"
        )
    };
    format!(
        "<robot name=\"skid\">\n<link name=\"base_link\"><collision><origin xyz=\"0 0 0.05\"/><geometry><box size=\"0.2 0.2 0.08\"/></geometry></collision><inertial><mass value=\"3\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"/></inertial></link>\n{}{}{}{}<link name=\"laser\"/><joint name=\"l\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"laser\"/><origin xyz=\"0 0 0.15\"/></joint>\n</robot>\n",
        wheel("fl", origin),
        wheel("rl", "-0.05 0.1 0"),
        wheel("fr", "0.05 -0.1 0"),
        wheel("rr", "-0.05 -0.1 0")
    )
}

fn run(d: &Path, text: &str) -> (Option<i32>, String) {
    let file = d.join("s.yaml");
    std::fs::write(&file, text).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_locbench"))
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(d.join("out"))
        .args(["-q", "--replay", "none", "--no-report", "--no-series"])
        .output()
        .expect("runs the binary");
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn a_urdf_error_points_at_the_urdf_line_then_the_urdf_s_own() {
    let d = dir("bad");
    std::fs::write(d.join("r.urdf"), skid_urdf("0.05 0.1")).unwrap();
    let (code, err) = run(&d, &scenario("{urdf: r.urdf}"));
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("s.yaml:10:15: field `robot.urdf`"), "{err}");
    assert!(
        err.contains("r.urdf: line 3: <robot/joint/origin> xyz=\"0.05 0.1\""),
        "{err}"
    );
}

#[test]
fn overrides_are_checked_at_their_own_line_and_a_skid_steer_runs() {
    let d = dir("skid");
    std::fs::write(d.join("r.urdf"), skid_urdf("0.05 0.1 0")).unwrap();
    let (code, err) = run(&d, &scenario("{urdf: r.urdf, wheel_radius_m: -0.04}"));
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("s.yaml:10:39: field `robot.wheel_radius_m`"),
        "{err}"
    );
    let (code, err) = run(&d, &scenario("{urdf: r.urdf, laser_link: nope}"));
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("field `robot.laser_link`"), "{err}");
    let (code, err) = run(&d, &scenario("{urdf: r.urdf, footprint_radius_m: 0.15}"));
    assert_eq!(code, Some(0), "{err}");
}
