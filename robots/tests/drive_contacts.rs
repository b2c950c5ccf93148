//! Contacts and slip that need the world: walls stop the robot without tunnelling, fast
//! turns on the wet tiles slide, a person blocks it, and everything is bit-for-bit
//! reproducible.

mod common;

use std::f64::consts::PI;

use common::{apartment_with_rusty, run, rusty_following};
use rand::{RngExt, SeedableRng};
use robots::navigation::random_tour;
use robots::{DriveConfig, Robot, RobotModel};
use world::people::CrowdSpec;
use world::{LidarNoise, LidarSpec, Pose2, World, WorldConfig, Xoshiro256PlusPlus};

const RUSTY_RADIUS: f64 = 0.18;

#[test]
fn driven_into_walls_it_stops_and_never_tunnels() {
    // 40 seeded runs: a random free spot and heading in the living room or kitchen, full
    // throttle (2 m/s, 4 N m per wheel: 6x the default push) for 3 s. At every step the
    // chassis disc must stay clear of every wall and piece of furniture (5 mm allowance for
    // rapier's contact softness), and by the end it must have been stopped by something.
    let config = DriveConfig {
        max_wheel_speed: 2.0,
        max_acceleration: 4.0,
        max_wheel_torque: Some(4.0),
        ..DriveConfig::default()
    };
    let mut stopped = 0;
    for seed in 0..40u64 {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut world = World::apartment();
        let start = loop {
            let (x, y) = (rng.random_range(0.3..11.7), rng.random_range(0.3..3.7));
            if world.is_free(x, y, RUSTY_RADIUS + 0.05) {
                break Pose2::new(x, y, rng.random_range(-PI..PI));
            }
        };
        let mut robot = Robot::spawn(&mut world, &RobotModel::rusty(), start, &config).unwrap();
        let mut worst = f64::INFINITY;
        for _ in 0..(3.0 / world.dt()).round() as usize {
            robot.set_twist(2.0, 0.0);
            robot.step(&mut world).unwrap();
            let p = robot.true_pose(&world).unwrap();
            assert!(
                world.is_free(p.x, p.y, RUSTY_RADIUS - 0.005),
                "seed {seed}: chassis at {p:?} overlaps a solid (start {start:?})"
            );
            worst = worst.min(p.x.min(12.0 - p.x).min(p.y).min(9.0 - p.y));
        }
        assert!(
            worst > RUSTY_RADIUS - 0.005,
            "seed {seed}: outside the flat"
        );
        let v = world.physics().bodies[robot.body()].linvel().length();
        if v < 0.05 {
            stopped += 1;
        }
    }
    // 3 s at 2 m/s is 6 m: in these rooms (at most 7.4 m across) nearly every run ends
    // against something; a few glance along a wall and keep sliding.
    assert!(
        stopped >= 30,
        "only {stopped}/40 runs ended stopped against an obstacle"
    );
}

#[test]
fn pushing_a_wall_on_wet_tiles_spins_the_wheels_on_dry_floor_stalls_the_motor() {
    // Facing the island's south face (y = 1.8) from the wet strip, and the outer wall from the
    // dry living room; 4 s of full throttle.
    let drive = |start: Pose2| {
        let (mut world, mut robot) = apartment_with_rusty(start, &DriveConfig::default());
        run(&mut world, &mut robot, 4.0, |_, r| r.set_twist(1.0, 0.0));
        let s = *robot.slip();
        (
            s.wheel_travel[0],
            s.ground_travel[0],
            robot.true_pose(&world).unwrap(),
        )
    };
    let (wheel, ground, p) = drive(Pose2::new(10.0, 1.25, PI / 2.0));
    println!("wet: wheel {wheel:.3} m, ground {ground:.3} m, stopped at {p:?}");
    assert!(
        (p.y - (1.8 - RUSTY_RADIUS)).abs() < 0.01,
        "stopped at the island: {p:?}"
    );
    assert!(
        wheel > ground + 2.0,
        "wheels spin against the island: {wheel} vs {ground}"
    );
    let (wheel, ground, p) = drive(Pose2::new(3.5, 1.5, -PI / 2.0));
    println!("dry: wheel {wheel:.3} m, ground {ground:.3} m, stopped at {p:?}");
    assert!(
        (p.y - (0.05 + RUSTY_RADIUS)).abs() < 0.01,
        "stopped at the wall: {p:?}"
    );
    // The default motors (3 m/s^2 worth of torque) cannot beat 0.8 friction: they stall.
    assert!(
        wheel < ground + 0.2,
        "stalled, not spinning: {wheel} vs {ground}"
    );
}

#[test]
fn fast_turn_on_wet_tiles_slides_sideways_but_not_on_dry_floor() {
    // 0.6 m/s at 4 rad/s (a 0.15 m radius): 2.4 m/s^2 centripetal, more than the 0.2-friction
    // tiles can hold on the wheels' share of the weight (0.2 g * 0.8 = 1.57 m/s^2), far less
    // than dry floor's 0.8. The circle (centre y 1.35) keeps both wheels on the wet strip.
    let turn = |start: Pose2| {
        let (mut world, mut robot) = apartment_with_rusty(start, &DriveConfig::default());
        run(&mut world, &mut robot, 2.0, |_, r| r.set_twist(0.6, 4.0));
        let odom = common::odom_in_world(start, robot.odom_pose());
        let truth = robot.true_pose(&world).unwrap();
        (
            *robot.slip(),
            (odom.x - truth.x).hypot(odom.y - truth.y),
            world.dt(),
        )
    };
    let (wet, wet_error, dt) = turn(Pose2::new(9.0, 1.2, 0.0));
    let (dry, dry_error, _) = turn(Pose2::new(3.0, 3.0, 0.0));
    println!(
        "wet: lateral slide {:.3} m, {} saturated steps, odometry off by {wet_error:.3} m",
        wet.lateral_slide[0] + wet.lateral_slide[1],
        wet.saturated_steps[0] + wet.saturated_steps[1]
    );
    println!(
        "dry: lateral slide {:.2e} m, {} saturated steps, odometry off by {dry_error:.2e} m",
        dry.lateral_slide[0] + dry.lateral_slide[1],
        dry.saturated_steps[0] + dry.saturated_steps[1]
    );
    // Both tyres together saturated for more than 0.5 s of the 2 s.
    assert!(
        (wet.saturated_steps[0] + wet.saturated_steps[1]) as f64 * dt > 0.5,
        "{wet:?}"
    );
    assert_eq!(dry.saturated_steps, [0, 0]);
    // Sideways sliding of the contact points (f64, from the integrated velocities).
    let (wet_slide, dry_slide) = (
        wet.lateral_slide[0] + wet.lateral_slide[1],
        dry.lateral_slide[0] + dry.lateral_slide[1],
    );
    assert!(
        dry_slide < 1e-4 && wet_slide > 0.1,
        "{wet_slide} vs {dry_slide}"
    );
    assert!(
        wet_error > 0.05 && dry_error < 0.005,
        "{wet_error} vs {dry_error}"
    );
}

#[test]
fn the_chassis_collides_with_a_person_and_cannot_push_through() {
    // A standing person as rapier sees one: a 70 kg disc (r 0.22 m) held by its feet (linear
    // damping 20/s), tagged as a person. The robot drives into it at 0.8 m/s for 4 s: the
    // discs touch but never overlap (5 mm allowance), and the robot gets nowhere near the 3.2 m
    // it commanded: its wheels stall or skid.
    use world::ColliderKind;
    use world::rapier2d::prelude::{ColliderBuilder, RigidBodyBuilder, Vector};
    let (mut world, mut robot) =
        apartment_with_rusty(Pose2::new(2.5, 4.75, 0.0), &DriveConfig::default());
    let (person, _) = world.physics_mut().insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(3.5, 4.75))
            .linear_damping(20.0)
            .lock_rotations(),
        ColliderBuilder::ball(0.22)
            .density((70.0 / (PI * 0.22 * 0.22)) as f32)
            .user_data(ColliderKind::Person(0).to_user_data()),
    );
    let mut closest = f64::INFINITY;
    for _ in 0..(4.0 / world.dt()).round() as usize {
        robot.set_twist(0.8, 0.0);
        robot.step(&mut world).unwrap();
        let p = robot.true_pose(&world).unwrap();
        let q = world.physics().bodies[person].translation();
        let gap = (p.x - q.x as f64).hypot(p.y - q.y as f64) - 0.22 - RUSTY_RADIUS;
        assert!(gap > -0.005, "robot {p:?} overlaps the person at {q:?}");
        closest = closest.min(gap);
    }
    let p = robot.true_pose(&world).unwrap();
    let slip = robot.slip();
    println!(
        "closest gap {closest:.4} m, robot at x {:.3}, wheels {:.3} m vs ground {:.3} m",
        p.x, slip.wheel_travel[0], slip.ground_travel[0]
    );
    assert!(
        closest < 0.005,
        "the robot reached the person (closest gap {closest})"
    );
    assert!(
        p.x - 2.5 < 1.5,
        "pushed the person only a little: robot at {p:?}"
    );
}

fn trajectory(seed: u64) -> Vec<u64> {
    // Five walkers, Rusty on a seeded random tour at 20 Hz control, a noisy 360-beam scan every
    // 0.1 s: every random thing in a scenario run, all from `seed`.
    let start = Pose2::new(2.0, 2.0, 0.3);
    let mut world = World::new(
        &world::MapSpec::apartment(),
        WorldConfig {
            seed,
            ..WorldConfig::default()
        },
    )
    .unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let tour = random_tour(&world.nav_grid(), 0.3, 3, Some(start), &mut rng).unwrap();
    world
        .add_crowd(&CrowdSpec {
            count: 5,
            radius: 0.22,
            speed: 1.0,
            pause: [0.5, 2.0],
            keep_clear: vec![[start.x, start.y, 1.0]],
        })
        .unwrap();
    let (mut robot, mut driver) = rusty_following(&mut world, start, tour.waypoints);
    let lidar = LidarSpec {
        noise: LidarNoise::typical(),
        ..LidarSpec::default()
    };
    let mut out = Vec::new();
    // 10 s, a scan every 0.1 s.
    let scan_every = (0.1 / world.dt()).round() as usize;
    for k in 0..(10.0 / world.dt()).round() as usize {
        driver.update(&world, &mut robot).unwrap();
        robot.step(&mut world).unwrap();
        let p = robot.true_pose(&world).unwrap();
        let o = robot.odom_pose();
        out.extend([p.x, p.y, p.yaw, o.x, o.y, o.yaw].map(f64::to_bits));
        out.extend(
            world
                .people()
                .iter()
                .flat_map(|s| [s.x.to_bits(), s.y.to_bits()]),
        );
        if k % scan_every == 0 {
            let (pose, inverted) = robot.laser_pose(&world).unwrap();
            let scan = world
                .scan(pose, inverted, &lidar, Some(robot.body()), &mut rng)
                .unwrap();
            out.extend(scan.ranges.iter().map(|r| r.to_bits() as u64));
        }
    }
    out
}

#[test]
fn same_seed_same_trajectory_bit_for_bit() {
    // Twice in this thread and once on another thread at the same time.
    let other = std::thread::spawn(|| trajectory(7));
    let a = trajectory(7);
    let b = trajectory(7);
    assert!(a == b, "two runs with seed 7 differ");
    assert!(
        other.join().unwrap() == a,
        "the run on another thread differs"
    );
    assert!(trajectory(8) != a, "a different seed gives a different run");
}
