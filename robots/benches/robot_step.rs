//! The robot's own share of a simulated step: one physics step (pre_step + rapier +
//! post_step) of Rusty alone in the Apartment, and the tyre solve alone. The whole simulation
//! on the suite's path (world, people, scans, the runner's driver) is timed by the scenarios
//! crate's `route` bench.

use criterion::{Criterion, criterion_group, criterion_main};
use robots::{DriveConfig, Robot, RobotModel};
use world::{Pose2, World};

/// The robot's own share: one physics step (pre_step + rapier + post_step) of Rusty alone in
/// the Apartment, and the tyre solve alone.
fn robot_step(c: &mut Criterion) {
    let mut world = World::apartment();
    let mut robot = Robot::spawn(
        &mut world,
        &RobotModel::rusty(),
        Pose2::new(3.5, 3.0, 0.0),
        &DriveConfig::default(),
    )
    .unwrap();
    robot.set_twist(0.2, 0.3);
    c.bench_function("robot_step_apartment_no_people", |b| {
        b.iter(|| robot.step(&mut world).unwrap())
    });
    c.bench_function("robot_pre_step", |b| {
        b.iter(|| robot.pre_step(&mut world).unwrap())
    });
}

criterion_group!(benches, robot_step);
criterion_main!(benches);
