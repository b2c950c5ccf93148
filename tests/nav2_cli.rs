//! `locbench run FILE --nav2-params P`: Nav2's own parameter file (from `../shared/fixtures/nav2/`,
//! skipped with a message where absent) adds a localizer named `nav2` to the run, its notes
//! are printed once, and a bad file is refused with its name and the key before anything runs.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn locbench(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .output()
        .expect("runs the binary")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-nav2cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const SHORT: &str = "name: short\ntrials: 1\nduration_s: 4\n\
route:\n  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75]]\n  max_speed_mps: 0.5\n\
task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}\n\
localizers:\n  - {name: mcl, spec: {type: mcl, max_particles: 200}}\n";

#[test]
fn nav2_params_adds_a_nav2_localizer_and_prints_its_notes_once() {
    let fixture =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/fixtures/nav2/nav2_params_main.yaml");
    if !fixture.is_file() {
        println!(
            "SKIP: {} is absent (the shared Nav2 fixtures)",
            fixture.display()
        );
        return;
    }
    let d = tmp("ok");
    let sc = d.join("short.yaml");
    std::fs::write(&sc, SHORT).unwrap();
    let out = locbench(&[
        "run",
        sc.to_str().unwrap(),
        "--nav2-params",
        fixture.to_str().unwrap(),
        "--no-write",
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stdout.lines().any(|l| l.contains("nav2")) && stdout.lines().any(|l| l.contains("mcl")),
        "{stdout}"
    );
    assert!(stdout.contains("2 runs"), "{stdout}");
    let note = "`tf_broadcast` has no effect here: there is no tf tree to publish map -> odom to";
    assert_eq!(stderr.matches(note).count(), 1, "{stderr}");
}

#[test]
fn a_bad_nav2_params_file_is_refused_naming_file_and_key() {
    let d = tmp("bad");
    let sc = d.join("short.yaml");
    std::fs::write(&sc, SHORT).unwrap();
    let p = d.join("p.yaml");
    std::fs::write(&p, "amcl:\n  ros__parameters:\n    max_partcles: 10\n").unwrap();
    let out = locbench(&[
        "run",
        sc.to_str().unwrap(),
        "--nav2-params",
        p.to_str().unwrap(),
        "--no-write",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!(
            "{}: `amcl.ros__parameters.max_partcles`: unknown AMCL parameter `max_partcles`",
            p.display()
        )),
        "{stderr}"
    );
}
