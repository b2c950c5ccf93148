//! Every fixture URDF that is not deliberately broken loads (with options where the README
//! says they are needed) with the README's numbers: drive kind, separation, radius, laser link
//! and pose. Skips, saying so, where the fixtures are absent.

mod common;

use std::f64::consts::PI;

use common::fixture;
use robots::{Derived, DriveKind, RobotModel, UrdfError, UrdfOptions};

/// ROSbot 2's laser joint says `rpy="0 0 3.14"`: 179.91 deg, not pi.
#[allow(clippy::approx_constant)]
const ROSBOT_2_LASER_YAW: f64 = 3.14;

/// One fixture's expected numbers, from the fixtures README.
struct Expected {
    file: &'static str,
    laser_option: Option<&'static str>,
    drive: DriveKind,
    separation: f64,
    radius: f64,
    laser: &'static str,
    /// x, y, z, yaw of the laser in the base frame.
    pose: [f64; 4],
}

const EXPECTED: [Expected; 11] = [
    Expected {
        file: "turtlebot3_burger.urdf",
        laser_option: None,
        drive: DriveKind::Differential,
        separation: 0.160,
        radius: 0.033,
        laser: "base_scan",
        pose: [-0.032, 0.0, 0.172, 0.0],
    },
    Expected {
        file: "turtlebot3_waffle_pi.urdf",
        laser_option: None,
        drive: DriveKind::Differential,
        separation: 0.288,
        radius: 0.033,
        laser: "base_scan",
        pose: [-0.064, 0.0, 0.122, 0.0],
    },
    Expected {
        file: "sam_bot.urdf",
        laser_option: None,
        drive: DriveKind::Differential,
        separation: 0.36,
        radius: 0.10,
        laser: "lidar_link",
        pose: [0.0, 0.0, 0.12, 0.0],
    },
    Expected {
        file: "mp_400.urdf",
        laser_option: None,
        drive: DriveKind::Differential,
        separation: 0.52,
        radius: 0.0765,
        laser: "lidar_1_link",
        pose: [0.230, 0.0, f64::NAN, f64::NAN],
    },
    Expected {
        file: "rosbot_2.urdf",
        laser_option: None,
        drive: DriveKind::SkidSteer,
        separation: 0.220,
        radius: 0.04,
        laser: "laser",
        pose: [0.02, 0.0, 0.058, ROSBOT_2_LASER_YAW],
    },
    Expected {
        file: "rosbot_2r.urdf",
        laser_option: None,
        drive: DriveKind::SkidSteer,
        separation: 0.192,
        radius: 0.0425,
        laser: "laser",
        pose: [0.02, 0.0, 0.1338, PI],
    },
    Expected {
        file: "mir_100.urdf",
        laser_option: Some("front_laser_link"),
        drive: DriveKind::Differential,
        separation: 0.445208,
        radius: 0.0625,
        laser: "front_laser_link",
        pose: [0.429646, 0.2358, 0.1914, PI / 4.0],
    },
    Expected {
        file: "mir_100.urdf",
        laser_option: Some("back_laser_link"),
        drive: DriveKind::Differential,
        separation: 0.445208,
        radius: 0.0625,
        laser: "back_laser_link",
        pose: [-0.354354, -0.2358, 0.1914, -3.0 * PI / 4.0],
    },
    Expected {
        file: "mir_250.urdf",
        laser_option: Some("front_laser_link"),
        drive: DriveKind::Differential,
        separation: 0.403,
        radius: 0.100,
        laser: "front_laser_link",
        pose: [0.310515, 0.205, 0.1914, PI / 4.0],
    },
    Expected {
        file: "mir_250.urdf",
        laser_option: Some("back_laser_link"),
        drive: DriveKind::Differential,
        separation: 0.403,
        radius: 0.100,
        laser: "back_laser_link",
        pose: [-0.319485, -0.205, 0.1914, -3.0 * PI / 4.0],
    },
    Expected {
        file: "turtlebot4_lite.urdf",
        laser_option: None,
        drive: DriveKind::Differential,
        separation: 0.233,
        radius: 0.03575,
        laser: "rplidar_link",
        pose: [0.003936, 0.0, 0.139493, PI / 2.0],
    },
];

fn close(what: &str, got: f64, want: f64) {
    // NaN in the table: not listed by the README.
    assert!(
        want.is_nan() || (got - want).abs() <= 1e-6,
        "{what}: got {got}, want {want}"
    );
}

#[test]
fn every_usable_fixture_has_the_readme_numbers() {
    for e in &EXPECTED {
        let Some(path) = fixture(e.file) else { return };
        let options = UrdfOptions {
            laser_link: e.laser_option.map(str::to_string),
            ..UrdfOptions::default()
        };
        let m = RobotModel::from_urdf_file(&path, &options)
            .unwrap_or_else(|err| panic!("{} must load: {err}", e.file));
        let at = format!("{} ({:?})", e.file, e.laser_option);
        assert_eq!(m.drive, e.drive, "{at}");
        close(
            &format!("{at} separation"),
            m.wheel_separation,
            e.separation,
        );
        close(&format!("{at} radius"), m.wheel_radius, e.radius);
        assert_eq!(m.laser_mount.link, e.laser, "{at}");
        let l = &m.laser_mount;
        close(&format!("{at} laser x"), l.x, e.pose[0]);
        close(&format!("{at} laser y"), l.y, e.pose[1]);
        close(&format!("{at} laser z"), l.z, e.pose[2]);
        // Yaw compared on the circle: pi and -pi are one heading.
        let dyaw = (l.yaw - e.pose[3] + PI).rem_euclid(2.0 * PI) - PI;
        assert!(
            e.pose[3].is_nan() || dyaw.abs() < 1e-6,
            "{at} yaw {}",
            l.yaw
        );
        let upside_down = e.file == "mp_400.urdf";
        assert_eq!(l.inverted(), upside_down, "{at}");
        assert_eq!(m.provenance.wheel_radius, Derived::Urdf, "{at}");
    }
}

#[test]
fn skid_steers_drive_all_four_wheels() {
    for (file, joints) in [
        (
            "rosbot_2r.urdf",
            [
                "fl_wheel_joint",
                "rl_wheel_joint",
                "fr_wheel_joint",
                "rr_wheel_joint",
            ],
        ),
        (
            "rosbot_2.urdf",
            [
                "front_left_wheel_hinge",
                "rear_left_wheel_hinge",
                "front_right_wheel_hinge",
                "rear_right_wheel_hinge",
            ],
        ),
    ] {
        let Some(path) = fixture(file) else { return };
        let m = RobotModel::from_urdf_file(&path, &UrdfOptions::default()).unwrap();
        let names: Vec<&str> = m.wheels.iter().map(|w| w.joint.as_str()).collect();
        assert_eq!(names, joints, "{file}");
    }
}

#[test]
fn mir_without_a_laser_option_lists_both_lasers_with_poses() {
    let Some(path) = fixture("mir_100.urdf") else {
        return;
    };
    let e = RobotModel::from_urdf_file(&path, &UrdfOptions::default()).unwrap_err();
    assert!(matches!(e, UrdfError::AmbiguousLaserLink { .. }), "{e:?}");
    let msg = e.to_string();
    for needle in [
        "front_laser_link at (x 0.4296, y 0.2358, z 0.1914, yaw 45.0 deg)",
        "back_laser_link at (x -0.3544, y -0.2358, z 0.1914, yaw -135.0 deg)",
        "laser_link: NAME",
        "--laser-link NAME",
    ] {
        assert!(msg.contains(needle), "missing {needle:?} in {msg}");
    }
}

#[test]
fn leftover_xacro_in_unread_places_is_a_warning_not_a_refusal() {
    let Some(path) = fixture("turtlebot4_lite.urdf") else {
        return;
    };
    let m = RobotModel::from_urdf_file(&path, &UrdfOptions::default()).unwrap();
    assert!(
        m.warnings
            .iter()
            .any(|w| w.contains("$(find") && w.contains("parameters")),
        "{:?}",
        m.warnings
    );
    let Some(path) = fixture("rosbot_2.urdf") else {
        return;
    };
    let m = RobotModel::from_urdf_file(&path, &UrdfOptions::default()).unwrap();
    for needle in [
        "<pose> inside <link>",
        "stray text \"0\"",
        "<joint_properties>",
        "<surface>",
    ] {
        assert!(
            m.warnings.iter().any(|w| w.contains(needle)),
            "missing {needle:?} in {:?}",
            m.warnings
        );
    }
}
