//! Simulated seconds per wall second: Rusty driving a random tour through the Apartment with
//! 10 people walking and a 360-beam scan at 10 Hz (the target: >= 1000x real time on
//! one core). One iteration simulates the first SIM_SECONDS from a fresh scene (setup
//! excluded, but the crowd's planning tables, built on first use, included); the steady-state
//! speed-up over a minute is printed after the run.

use std::hint::black_box;
use std::time::Instant;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use robots::navigation::{Driver, FollowerState, TourScene, TourSceneSpec};
use robots::{DriveConfig, Robot, RobotModel};
use world::{LidarNoise, LidarSpec, Pose2, World, Xoshiro256PlusPlus};

const SIM_SECONDS: f64 = 10.0;

struct Setup {
    world: World,
    robot: Robot,
    driver: Driver,
    rng: Xoshiro256PlusPlus,
}

/// The scene with a `goals`-goal tour: enough for the robot to be still driving when the
/// measured span ends (standing at the last goal is cheaper and would flatter the figure).
fn setup(seed: u64, goals: usize) -> Setup {
    let scene = TourScene::apartment(&TourSceneSpec {
        seed,
        goals,
        ..TourSceneSpec::default()
    })
    .unwrap();
    Setup {
        world: scene.world,
        robot: scene.robot,
        driver: scene.driver,
        rng: scene.rng,
    }
}

/// Simulates `seconds`: driver + robot + world every step, a scan every 0.1 s.
fn simulate(s: &mut Setup, seconds: f64, lidar: &LidarSpec) -> usize {
    let steps = (seconds / s.world.dt()).round() as usize;
    let scan_every = (1.0 / (lidar.rate_hz * s.world.dt())).round() as usize;
    let mut beams = 0;
    for k in 0..steps {
        s.driver.update(&s.world, &mut s.robot).unwrap();
        s.robot.step(&mut s.world).unwrap();
        if k % scan_every == 0 {
            let (pose, inverted) = s.robot.laser_pose(&s.world).unwrap();
            let scan = s
                .world
                .scan(pose, inverted, lidar, Some(s.robot.body()), &mut s.rng)
                .unwrap();
            beams += scan.ranges.len();
        }
    }
    beams
}

fn drive_route(c: &mut Criterion) {
    let lidar = LidarSpec {
        noise: LidarNoise::typical(),
        ..LidarSpec::default()
    };
    assert_eq!(lidar.beams, 360);
    assert_eq!(lidar.rate_hz, 10.0);
    let mut group = c.benchmark_group("robot_route_10_people_scan_10hz");
    group.sample_size(10);
    group.bench_function("simulate_10_s", |b| {
        b.iter_batched(
            || setup(7, 6),
            |mut s| black_box(simulate(&mut s, SIM_SECONDS, &lidar)),
            BatchSize::LargeInput,
        )
    });
    group.finish();
    // The figure the issue asks for, measured directly over 60 simulated seconds: the median
    // of 5 runs (one run is at the mercy of whatever else this shared machine is doing).
    let mut walls = Vec::new();
    let mut state = FollowerState::Following;
    for _ in 0..5 {
        let mut s = setup(11, 12);
        let t0 = Instant::now();
        simulate(&mut s, 60.0, &lidar);
        walls.push(t0.elapsed().as_secs_f64());
        state = s.driver.follower().state();
        assert_ne!(
            state,
            FollowerState::Finished,
            "the tour ended inside the measured minute"
        );
    }
    walls.sort_by(f64::total_cmp);
    let wall = walls[2];
    eprintln!(
        "robot_route_10_people_scan_10hz: {:.0} simulated s per wall s (60 s simulated in {:.3} s, median of 5: {:.3?}; driver {:?})",
        60.0 / wall,
        wall,
        walls,
        state
    );
}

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

criterion_group!(benches, drive_route, robot_step);
criterion_main!(benches);
