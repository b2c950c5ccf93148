//! A four-wheel skid steer in the rapier drive: every wheel has its own motor and
//! friction-circle tyre, so turning in place scrubs the wheels sideways and the robot turns
//! less than its wheels' travel says. Odometry with the geometric track over-estimates the
//! turn, as on real skid steers; `odometry.wheel_separation_factor` (> 1) corrects it.

mod common;

use common::run;
use robots::{DriveConfig, DriveKind, OdometryCalibration, Robot, RobotModel, UrdfOptions};
use world::{Pose2, World};

/// A 10 kg box on four wheels (radius 0.05) at x = +-0.1, y = +-0.15: track 0.30, wheelbase
/// 0.20, like a ROSbot scaled up. No casters: all weight on the wheels.
fn skid_urdf() -> String {
    let wheel = |name: &str, x: f64, y: f64| {
        format!(
            r#"<link name="{name}_wheel"><collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision>
  <inertial><mass value="0.3"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/></inertial></link>
  <joint name="{name}_joint" type="continuous"><parent link="base_link"/><child link="{name}_wheel"/><origin xyz="{x} {y} 0"/><axis xyz="0 1 0"/></joint>"#
        )
    };
    format!(
        r#"<robot name="skid"><link name="base_link"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.35 0.25 0.1"/></geometry></collision>
  <inertial><mass value="10"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.155"/></inertial></link>
  {}{}{}{}
  <link name="laser"/><joint name="laser_joint" type="fixed"><parent link="base_link"/><child link="laser"/><origin xyz="0 0 0.15"/></joint></robot>"#,
        wheel("fl", 0.1, 0.15),
        wheel("rl", -0.1, 0.15),
        wheel("fr", 0.1, -0.15),
        wheel("rr", -0.1, -0.15)
    )
}

/// True yaw turned and odometry's yaw after 2 s of turning in place at 1 rad/s (commanded
/// with the track the odometry believes), in the open part of the Apartment.
fn turn_in_place(separation_factor: f64) -> (f64, f64) {
    let model = RobotModel::from_urdf_str(&skid_urdf(), "skid.urdf", &UrdfOptions::default())
        .expect("loads");
    assert_eq!(model.drive, DriveKind::SkidSteer);
    assert_eq!(model.wheels.len(), 4);
    let config = DriveConfig {
        odometry: OdometryCalibration {
            wheel_separation_factor: separation_factor,
            ..OdometryCalibration::default()
        },
        ..DriveConfig::default()
    };
    let mut world = World::apartment();
    let spawn = Pose2::new(1.0, 4.75, 0.0);
    let mut robot = Robot::spawn(&mut world, &model, spawn, &config).expect("spawns");
    // Unwrapped yaw: sum the per-step changes.
    let mut truth = 0.0;
    let mut last = spawn.yaw;
    let dt = world.dt();
    let steps = (2.0 / dt).round() as usize;
    for _ in 0..steps {
        run(&mut world, &mut robot, dt, |_, r| r.set_twist(0.0, 1.0));
        let yaw = robot.true_pose(&world).unwrap().yaw;
        truth += world::normalize_angle(yaw - last);
        last = yaw;
    }
    (truth, robot.odom_pose().yaw)
}

#[test]
fn turning_in_place_odometry_over_estimates_the_yaw_and_the_factor_corrects_it() {
    let (truth, odom) = turn_in_place(1.0);
    println!("factor 1.0: true yaw {truth:.4} rad, odometry {odom:.4} rad");
    assert!(truth > 0.2, "the robot turns at all: {truth}");
    assert!(
        odom > truth * 1.05,
        "odometry with the geometric track over-estimates the turn: odom {odom}, true {truth}"
    );
    // The effective track is wider: believing a wider one shrinks the over-estimate.
    let (truth_w, odom_w) = turn_in_place(1.3);
    println!("factor 1.3: true yaw {truth_w:.4} rad, odometry {odom_w:.4} rad");
    let ratio = |t: f64, o: f64| o / t;
    assert!(
        (ratio(truth_w, odom_w) - 1.0).abs() < (ratio(truth, odom) - 1.0).abs(),
        "factor 1.3 must bring odometry closer: {:.3} vs {:.3}",
        ratio(truth_w, odom_w),
        ratio(truth, odom)
    );
}

#[test]
fn a_skid_steer_drives_straight_like_a_differential_one() {
    let model =
        RobotModel::from_urdf_str(&skid_urdf(), "skid.urdf", &UrdfOptions::default()).unwrap();
    let mut world = World::apartment();
    let spawn = Pose2::new(1.0, 4.75, 0.0);
    let mut robot = Robot::spawn(&mut world, &model, spawn, &DriveConfig::default()).unwrap();
    run(&mut world, &mut robot, 3.0, |_, r| r.set_twist(0.3, 0.0));
    let p = robot.true_pose(&world).unwrap();
    assert!(p.x - spawn.x > 0.6, "drove forward: {p:?}");
    assert!((p.y - spawn.y).abs() < 1e-3 && p.yaw.abs() < 1e-3, "{p:?}");
    assert_eq!(robot.all_wheel_spins().len(), 4);
}
