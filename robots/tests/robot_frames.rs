//! Frames of a spawned robot: the laser pose is the base pose composed with the URDF mount,
//! and an upside-down mount is reported as inverted.

use std::f64::consts::FRAC_PI_2;

use robots::{DriveConfig, Robot, RobotModel, UrdfOptions};
use world::{Pose2, World};

#[test]
fn rusty_laser_pose_follows_the_base() {
    let mut world = World::apartment();
    let robot = Robot::spawn(
        &mut world,
        &RobotModel::rusty(),
        Pose2::new(3.0, 2.0, FRAC_PI_2),
        &DriveConfig::default(),
    )
    .unwrap();
    let (laser, inverted) = robot.laser_pose(&world).unwrap();
    // Mount (0.06, 0, yaw 0) in the base frame; the base faces +y.
    assert!(
        (laser.x - 3.0).abs() < 1e-6 && (laser.y - 2.06).abs() < 1e-6,
        "{laser:?}"
    );
    assert!((laser.yaw - FRAC_PI_2).abs() < 1e-6);
    assert!(!inverted);
    assert_eq!(robot.odom_pose(), Pose2::default());
}

#[test]
fn mp_400_spawns_with_its_inverted_laser() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/fixtures/urdf/mp_400.urdf"
    );
    if !std::path::Path::new(path).exists() {
        eprintln!("SKIP: {path} is absent");
        return;
    }
    let model = RobotModel::from_urdf_file(path, &UrdfOptions::default()).unwrap();
    let mut world = World::apartment();
    let mut robot = Robot::spawn(
        &mut world,
        &model,
        Pose2::new(6.0, 4.75, 0.0),
        &DriveConfig::default(),
    )
    .unwrap();
    let (laser, inverted) = robot.laser_pose(&world).unwrap();
    assert!(inverted);
    assert!((laser.x - 6.23).abs() < 1e-5, "{laser:?}");
    // 30+ kg on 0.0765 m spheres drives like Rusty does: 1 s at 0.3 m/s.
    for _ in 0..(1.0 / world.dt()).round() as usize {
        robot.set_twist(0.3, 0.0);
        robot.step(&mut world).unwrap();
    }
    let p = robot.true_pose(&world).unwrap();
    assert!((p.x - 6.0 - 0.3 * (1.0 - 0.1)).abs() < 0.02, "{p:?}");
    assert!((robot.odom_pose().x - (p.x - 6.0)).abs() < 1e-3);
}

#[test]
fn bad_drive_config_is_refused_with_the_field_named() {
    let mut world = World::apartment();
    let cfg = DriveConfig {
        max_acceleration: -1.0,
        ..DriveConfig::default()
    };
    let err = Robot::spawn(
        &mut world,
        &RobotModel::rusty(),
        Pose2::new(3.0, 2.0, 0.0),
        &cfg,
    )
    .unwrap_err();
    assert!(err.to_string().contains("max_acceleration"), "{err}");
    let cfg: Result<DriveConfig, _> = serde_json::from_str(r#"{"max_accel": 1.0}"#);
    assert!(cfg.is_err(), "unknown fields are refused");
}
