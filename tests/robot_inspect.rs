//! `locbench robot inspect` as a user runs it: the binary, its stdout, stderr and exit code.

use std::path::PathBuf;
use std::process::{Command, Output};

fn locbench(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .output()
        .expect("runs the binary")
}

/// A file of `../shared/fixtures/urdf/`, or `None` (with a note) where the fixtures are absent,
/// as on a fresh clone.
fn fixture(name: &str) -> Option<PathBuf> {
    let dir = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/fixtures/urdf"
    ));
    if !dir.is_dir() {
        eprintln!("SKIP: fixture directory {} is absent", dir.display());
        return None;
    }
    Some(dir.join(name))
}

#[test]
fn inspect_without_a_file_reports_rusty_as_json() {
    let out = locbench(&["robot", "inspect", "--json"]);
    assert!(out.status.success(), "{out:?}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(v["name"], "rusty");
    assert_eq!(v["wheel_separation"], 0.28);
    assert_eq!(v["wheel_radius"], 0.04);
    assert_eq!(v["footprint"][0]["shape"], "circle");
    assert_eq!(v["footprint"][0]["radius"], 0.18);
    assert_eq!(v["laser_link"], "laser");
    // x y z roll pitch yaw of the laser in the base frame.
    let mount: Vec<f64> = v["laser_mount"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(mount, [0.06, 0.0, 0.15, 0.0, 0.0, 0.0]);
    assert_eq!(v["laser_inverted"], false);
}

#[test]
fn inspect_prints_the_mp_400_numbers_and_its_inverted_laser() {
    let Some(file) = fixture("mp_400.urdf") else {
        return;
    };
    let out = locbench(&["robot", "inspect", file.to_str().unwrap()]);
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    for expected in [
        "wheel separation 0.5200 m",
        "wheel radius     0.0765 m",
        "laser link       lidar_1_link",
        "roll -3.1416",
        "inverted (mounted upside down: angles run clockwise)",
    ] {
        assert!(text.contains(expected), "missing {expected:?} in\n{text}");
    }
}

#[test]
fn inspect_refuses_xacro_and_missing_files_with_exit_code_2() {
    let mut cases = vec![(
        PathBuf::from("/nonexistent/robot.urdf"),
        "cannot read the URDF file",
    )];
    if let Some(f) = fixture("sam_bot_xacro.urdf") {
        cases.push((f, "expand it with xacro first"));
    }
    if let Some(f) = fixture("turtlebot3_burger_ns_main.urdf") {
        cases.push((f, "xacro"));
    }
    for (file, expected) in cases {
        let out = locbench(&["robot", "inspect", file.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {err}", file.display());
        assert!(out.stdout.is_empty(), "{}", file.display());
        assert!(
            err.contains(&file.display().to_string()) && err.contains(expected),
            "{}: {err}",
            file.display()
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}
