//! Shared helpers for the physics tests.
#![allow(dead_code)]

use robots::{DriveConfig, Driver, FollowerConfig, Robot, RobotModel};
use world::{Pose2, World};

/// A fixture URDF of `../shared/fixtures/urdf`, or `None` (saying why) where the folder is
/// absent, as on a user's fresh clone.
pub fn fixture(name: &str) -> Option<std::path::PathBuf> {
    let dir = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/fixtures/urdf"
    ));
    if !dir.is_dir() {
        eprintln!("SKIP: fixture directory {} is absent", dir.display());
        return None;
    }
    Some(dir.join(name))
}

/// Rusty spawned at `start` with a 20 Hz driver for `path` (default follower settings).
pub fn rusty_following(world: &mut World, start: Pose2, path: Vec<(f64, f64)>) -> (Robot, Driver) {
    let robot = Robot::spawn(world, &RobotModel::rusty(), start, &DriveConfig::default()).unwrap();
    let driver = Driver::new(path, FollowerConfig::default(), 20.0).unwrap();
    (robot, driver)
}

/// The Apartment with Rusty spawned at `pose`.
pub fn apartment_with_rusty(pose: Pose2, config: &DriveConfig) -> (World, Robot) {
    let mut world = World::apartment();
    let robot = Robot::spawn(&mut world, &RobotModel::rusty(), pose, config).expect("spawns");
    (world, robot)
}

/// Runs `seconds` of simulation calling `command(t, robot)` before every step.
pub fn run(
    world: &mut World,
    robot: &mut Robot,
    seconds: f64,
    mut command: impl FnMut(f64, &mut Robot),
) {
    let steps = (seconds / world.dt()).round() as usize;
    for _ in 0..steps {
        command(world.time(), robot);
        robot.step(world).expect("steps");
    }
}

/// The odom pose expressed in the world frame, given the spawn pose (the odom frame's origin).
pub fn odom_in_world(spawn: Pose2, odom: Pose2) -> Pose2 {
    spawn.compose(&odom)
}

/// A trapezoidal speed profile: accelerate at `a` to `v`, cruise, brake at `a` to stop after
/// `distance` metres (approximately). Returns the commanded speed at time t.
pub fn trapezoid(t: f64, a: f64, v: f64, distance: f64) -> f64 {
    let t_acc = v / a;
    let d_acc = 0.5 * a * t_acc * t_acc;
    let t_cruise = ((distance - 2.0 * d_acc) / v).max(0.0);
    if t < t_acc {
        a * t
    } else if t < t_acc + t_cruise {
        v
    } else {
        (v - a * (t - t_acc - t_cruise)).max(0.0)
    }
}
