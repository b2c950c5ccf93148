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

/// ROSbot 2's laser joint says `rpy="0 0 3.14"`: 179.91 deg, not pi.
#[allow(clippy::approx_constant)]
const ROSBOT_2_LASER_YAW: f64 = 3.14;

/// `robot inspect --json` of a fixture with extra flags; `None` where the fixtures are absent.
fn inspect_json(name: &str, flags: &[&str]) -> Option<serde_json::Value> {
    let file = fixture(name)?;
    let mut args = vec!["robot", "inspect", "--json", file.to_str().unwrap()];
    args.extend_from_slice(flags);
    let out = locbench(&args);
    assert!(out.status.success(), "{name} {flags:?}: {out:?}");
    Some(serde_json::from_slice(&out.stdout).expect("JSON on stdout"))
}

/// A fixture's README numbers: file, flags, drive, separation, radius, laser link, laser
/// (x, y, z, yaw); NaN where the README gives none.
type Case = (
    &'static str,
    &'static [&'static str],
    &'static str,
    f64,
    f64,
    &'static str,
    [f64; 4],
);

#[test]
fn inspect_accepts_every_usable_fixture_with_the_readme_numbers() {
    let cases: [Case; 9] = [
        (
            "turtlebot3_burger.urdf",
            &[],
            "differential",
            0.160,
            0.033,
            "base_scan",
            [-0.032, 0.0, 0.172, 0.0],
        ),
        (
            "turtlebot3_waffle_pi.urdf",
            &[],
            "differential",
            0.288,
            0.033,
            "base_scan",
            [-0.064, 0.0, 0.122, 0.0],
        ),
        (
            "sam_bot.urdf",
            &[],
            "differential",
            0.36,
            0.10,
            "lidar_link",
            [0.0, 0.0, 0.12, 0.0],
        ),
        (
            "mp_400.urdf",
            &[],
            "differential",
            0.52,
            0.0765,
            "lidar_1_link",
            [0.230, 0.0, f64::NAN, f64::NAN],
        ),
        (
            "rosbot_2.urdf",
            &[],
            "skid_steer",
            0.220,
            0.04,
            "laser",
            [0.02, 0.0, 0.058, ROSBOT_2_LASER_YAW],
        ),
        (
            "rosbot_2r.urdf",
            &[],
            "skid_steer",
            0.192,
            0.0425,
            "laser",
            [0.02, 0.0, 0.1338, std::f64::consts::PI],
        ),
        (
            "mir_100.urdf",
            &["--laser-link", "front_laser_link"],
            "differential",
            0.445208,
            0.0625,
            "front_laser_link",
            [0.429646, 0.2358, 0.1914, std::f64::consts::FRAC_PI_4],
        ),
        (
            "mir_250.urdf",
            &["--laser-link", "back_laser_link"],
            "differential",
            0.403,
            0.100,
            "back_laser_link",
            [
                -0.319485,
                -0.205,
                0.1914,
                -3.0 * std::f64::consts::FRAC_PI_4,
            ],
        ),
        (
            "turtlebot4_lite.urdf",
            &[],
            "differential",
            0.233,
            0.03575,
            "rplidar_link",
            [0.003936, 0.0, 0.139493, std::f64::consts::FRAC_PI_2],
        ),
    ];
    for (file, flags, drive, separation, radius, laser, pose) in cases {
        let Some(v) = inspect_json(file, flags) else {
            return;
        };
        assert_eq!(v["drive"], drive, "{file}");
        let num = |k: &str| v[k].as_f64().unwrap();
        assert!(
            (num("wheel_separation") - separation).abs() < 1e-6,
            "{file}: {v}"
        );
        assert!((num("wheel_radius") - radius).abs() < 1e-6, "{file}: {v}");
        assert_eq!(v["laser_link"], laser, "{file}");
        let mount = &v["laser_mount"];
        for (i, want) in [(0, pose[0]), (1, pose[1]), (2, pose[2]), (5, pose[3])] {
            let got = mount[i].as_f64().unwrap();
            // Yaw on the circle: pi and -pi are one heading.
            let d = (got - want + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(
                want.is_nan() || d.abs() < 1e-6,
                "{file}: mount[{i}] {got} want {want}"
            );
        }
        for key in [
            "drive_joints",
            "wheel_radius",
            "wheel_separation",
            "footprint",
            "laser_mount",
        ] {
            assert!(
                v["derived_from"][key].is_string(),
                "{file}: derived_from.{key} in {v}"
            );
        }
    }
}

#[test]
fn inspect_of_a_two_laser_robot_explains_the_choice_in_text_and_json() {
    let Some(file) = fixture("mir_100.urdf") else {
        return;
    };
    let out = locbench(&["robot", "inspect", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    for needle in [
        "front_laser_link at (x 0.4296",
        "back_laser_link at (x -0.3544",
        "--laser-link NAME",
    ] {
        assert!(err.contains(needle), "missing {needle:?} in {err}");
    }
    let out = locbench(&["robot", "inspect", "--json", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let v: serde_json::Value = serde_json::from_slice(&out.stderr).expect("JSON on stderr");
    assert_eq!(v["error"]["kind"], "ambiguous_laser_link");
    assert!(out.stdout.is_empty());
    let v = inspect_json("mir_100.urdf", &["--laser-link", "front_laser_link"]).unwrap();
    assert_eq!(v["derived_from"]["laser_mount"], "option");
}

#[test]
fn inspect_overrides_are_reported_and_bad_ones_refused_by_name() {
    let Some(v) = inspect_json(
        "turtlebot3_burger.urdf",
        &[
            "--wheel-radius",
            "0.035",
            "--wheel-separation",
            "0.17",
            "--footprint-radius",
            "0.11",
        ],
    ) else {
        return;
    };
    assert_eq!(
        (v["wheel_radius"].as_f64(), v["wheel_separation"].as_f64()),
        (Some(0.035), Some(0.17))
    );
    for key in ["wheel_radius", "wheel_separation", "footprint"] {
        assert_eq!(v["derived_from"][key], "option", "{key}");
    }
    assert_eq!(v["derived_from"]["laser_mount"], "urdf");
    let file = fixture("turtlebot3_burger.urdf").unwrap();
    let f = file.to_str().unwrap();
    for (flags, needle) in [
        (
            vec!["--wheel-radius", "-1"],
            "wheel_radius = -1: expected a finite length > 0",
        ),
        (vec!["--footprint-radius", "0"], "footprint"),
        (
            vec!["--drive-joints", "wheel_left_joint,nope"],
            "candidates (rotary joints about the wheel axle): wheel_left_joint at",
        ),
    ] {
        let mut args = vec!["robot", "inspect", f];
        args.extend(flags.iter().copied());
        let out = locbench(&args);
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(needle),
            "{flags:?}: missing {needle:?} in {err}"
        );
    }
}
