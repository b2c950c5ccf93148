//! Odometry error comes from the physics: quantization, slip, calibration. Each test drives
//! Rusty in the Apartment and compares the encoder odometry with rapier's true pose.

mod common;

use std::f64::consts::TAU;

use common::{apartment_with_rusty, odom_in_world, run, trapezoid};
use robots::{DriveConfig, OdometryCalibration};
use world::Pose2;

/// Rusty's geometry (pinned in urdf_synthetic.rs).
const R: f64 = 0.04;
const B: f64 = 0.28;

fn config(
    ticks_per_rev: u32,
    wheel_radius_factor: f64,
    wheel_separation_factor: f64,
) -> DriveConfig {
    DriveConfig {
        odometry: OdometryCalibration {
            wheel_radius_factor,
            wheel_separation_factor,
            ticks_per_rev,
        },
        ..DriveConfig::default()
    }
}

/// Along-track and cross-track error of `est` against `truth`, for a drive heading `yaw`.
fn track_errors(truth: Pose2, est: Pose2, yaw: f64) -> (f64, f64) {
    let (dx, dy) = (est.x - truth.x, est.y - truth.y);
    (
        dx * yaw.cos() + dy * yaw.sin(),
        -dx * yaw.sin() + dy * yaw.cos(),
    )
}

#[test]
fn straight_drive_without_slip_matches_truth_within_quantization() {
    // 4 m along the corridor at 0.5 m/s, 0.5 m/s^2: far below dry-floor grip.
    let ticks = 1024;
    let tick = TAU * R / ticks as f64; // 0.245 mm
    let spawn = Pose2::new(1.0, 4.75, 0.0);
    let (mut world, mut robot) = apartment_with_rusty(spawn, &config(ticks, 1.0, 1.0));
    run(&mut world, &mut robot, 12.0, |t, r| {
        r.set_twist(trapezoid(t, 0.5, 0.5, 4.0), 0.0)
    });
    let truth = robot.true_pose(&world).unwrap();
    let odom = odom_in_world(spawn, robot.odom_pose());
    let slip = robot.slip();
    assert_eq!(slip.saturated_steps, [0, 0], "no tyre may saturate");
    assert!(slip.slip_distance.iter().all(|&d| d < 1e-5), "{slip:?}");
    assert!((truth.x - 5.0).abs() < 0.01, "drove 4 m: {truth:?}");
    // One tick per wheel is the quantization; the second tick allows for rapier's f32
    // position rounding of the truth (measured ~0.1 mm over these 4 m).
    let (along, across) = track_errors(truth, odom, 0.0);
    println!("along {along:.2e} m, across {across:.2e} m, tick {tick:.2e} m");
    assert!(
        along.abs() <= 2.0 * tick,
        "along-track error {along} > 2 ticks"
    );
    assert!(
        across.abs() <= 2.0 * tick,
        "cross-track error {across} > 2 ticks"
    );
    assert!(
        (odom.yaw - truth.yaw).abs() <= 2.0 * tick / B,
        "{odom:?} vs {truth:?}"
    );
}

/// Drives the aggressive profile (6 m/s^2 to 1.2 m/s, 2.2 m) from `spawn` heading +x and
/// returns (true distance, odometry distance, slip ratio, left tyre's saturated time in s).
fn aggressive_run(spawn: Pose2) -> (f64, f64, f64, f64) {
    let cfg = DriveConfig {
        max_acceleration: 6.0,
        ..config(4096, 1.0, 1.0)
    };
    let (mut world, mut robot) = apartment_with_rusty(spawn, &cfg);
    run(&mut world, &mut robot, 4.0, |t, r| {
        r.set_twist(trapezoid(t, 6.0, 1.2, 2.2), 0.0)
    });
    let truth = robot.true_pose(&world).unwrap();
    let odom = robot.odom_pose();
    let slip = robot.slip();
    (
        (truth.x - spawn.x).hypot(truth.y - spawn.y),
        odom.x.hypot(odom.y),
        slip.slip_ratio(),
        slip.saturated_steps[0] as f64 * world.dt(),
    )
}

#[test]
fn wet_kitchen_tiles_with_an_aggressive_profile_over_report_distance() {
    // The wet strip is x 8..11, y 1.0..1.7 (friction 0.2). Rusty's motors can push 3 m/s^2,
    // the wet tiles transmit at most 0.2 g of the wheels' load: the wheels spin.
    let (true_d, odom_d, ratio, saturated) = aggressive_run(Pose2::new(8.3, 1.35, 0.0));
    println!(
        "wet: true {true_d:.4} m, odometry {odom_d:.4} m, slip ratio {ratio:.4}, saturated {saturated:.2} s"
    );
    // Measured (dt 0.02 s): slip ratio 0.0180, odometry 3.89 cm long over 2.161 m, the left
    // tyre saturated for 1.52 s (at dt 0.01 s: 0.0123, 2.67 cm over 2.173 m; at dt 0.005 s:
    // 0.0114, 2.50 cm over 2.175 m).
    assert!(ratio > 0.005, "slip ratio {ratio}");
    assert!(odom_d > true_d + 0.01, "odometry {odom_d} vs true {true_d}");
    assert!(saturated > 0.5, "saturated {saturated} s");
    // The same profile on the dry corridor floor (0.8) does not slip.
    let (true_d, odom_d, ratio, saturated) = aggressive_run(Pose2::new(1.0, 4.75, 0.0));
    println!("dry: true {true_d:.4} m, odometry {odom_d:.4} m, slip ratio {ratio:.2e}");
    assert_eq!(saturated, 0.0);
    assert!(
        ratio.abs() < 1e-4 && (odom_d - true_d).abs() < 1e-3,
        "{ratio} {odom_d} {true_d}"
    );
}

#[test]
fn one_percent_radius_error_gives_one_percent_distance_error() {
    let spawn = Pose2::new(1.0, 4.75, 0.0);
    let (mut world, mut robot) = apartment_with_rusty(spawn, &config(4096, 1.01, 1.0));
    run(&mut world, &mut robot, 12.0, |t, r| {
        r.set_twist(trapezoid(t, 0.5, 0.5, 4.0), 0.0)
    });
    let truth = robot.true_pose(&world).unwrap();
    let true_d = truth.x - spawn.x;
    let odom_d = robot.odom_pose().x;
    let error = odom_d / true_d - 1.0;
    println!("true {true_d:.4} m, odometry {odom_d:.4} m, relative error {error:.5}");
    assert!(
        (error - 0.01).abs() < 5e-4,
        "relative distance error {error}"
    );
    assert!(robot.odom_pose().yaw.abs() < 1e-9);
}

#[test]
fn spinning_in_place_gives_the_right_yaw() {
    // 1 rad/s for 3 s in the open living room: the base stays put, odometry yaw = true yaw.
    let spawn = Pose2::new(3.0, 2.0, 0.0);
    let ticks = 4096;
    let (mut world, mut robot) = apartment_with_rusty(spawn, &config(ticks, 1.0, 1.0));
    run(&mut world, &mut robot, 4.0, |t, r| {
        r.set_twist(0.0, if t < 3.0 { 1.0 } else { 0.0 })
    });
    let truth = robot.true_pose(&world).unwrap();
    let odom = robot.odom_pose();
    let tick_yaw = TAU * R / ticks as f64 / B;
    println!(
        "true yaw {:.6}, odometry yaw {:.6}, tick {tick_yaw:.2e} rad",
        truth.yaw, odom.yaw
    );
    // The reference ramps at 1.5 m/s^2 surface: 0.02 s of ramp each way, so 3.0 rad +- ramp.
    assert!((truth.yaw - 3.0).abs() < 0.01, "true yaw {}", truth.yaw);
    assert!(
        (odom.yaw - truth.yaw).abs() <= 2.0 * tick_yaw,
        "{} vs {}",
        odom.yaw,
        truth.yaw
    );
    assert!(
        (truth.x - spawn.x).hypot(truth.y - spawn.y) < 1e-3,
        "{truth:?}"
    );
    // A separation believed 2 % too wide under-reports the turn by 2 %.
    let (mut world, mut robot) = apartment_with_rusty(spawn, &config(ticks, 1.0, 1.02));
    run(&mut world, &mut robot, 2.0, |t, r| {
        r.set_twist(0.0, if t < 1.5 { 1.0 } else { 0.0 })
    });
    let truth = robot.true_pose(&world).unwrap();
    let ratio = robot.odom_pose().yaw / truth.yaw;
    assert!((ratio - 1.0 / 1.02).abs() < 1e-3, "yaw ratio {ratio}");
}

#[test]
fn a_kidnap_is_invisible_to_the_encoders() {
    let spawn = Pose2::new(1.0, 4.75, 0.0);
    let (mut world, mut robot) = apartment_with_rusty(spawn, &config(4096, 1.0, 1.0));
    run(&mut world, &mut robot, 3.0, |_, r| r.set_twist(0.3, 0.0));
    let before = robot.odom_pose();
    robot
        .teleport(&mut world, Pose2::new(3.0, 2.0, 1.0))
        .unwrap();
    robot.step(&mut world).unwrap();
    let after = robot.odom_pose();
    // The odometry advanced by one step's roll (<= 0.3 m/s * 5 ms), not by the 3.6 m jump.
    let moved = (after.x - before.x).hypot(after.y - before.y);
    assert!(
        moved < 0.3 * world.dt() + 1e-4,
        "odometry moved {moved} m over the kidnap"
    );
    assert!((after.yaw - before.yaw).abs() < 1e-9);
    let truth = robot.true_pose(&world).unwrap();
    assert!(
        (truth.x - 3.0).abs() < 0.01 && (truth.y - 2.0).abs() < 0.01,
        "{truth:?}"
    );
}

#[test]
fn tyre_creep_follows_the_traction_force_below_the_friction_limit() {
    // Straight along the dry corridor: accelerate at 0.5 m/s^2 for 1 s, cruise 1 s, brake at
    // 0.5 m/s^2. With C = 10 each wheel creeps by kappa = F / (C N) against the speed
    // reference: per step, slip distance = F / (C N) * v_ref dt, F the wheel's longitudinal
    // ground force (its tyre impulse / dt) and v_ref the larger of its ground and surface
    // speeds when the step began (= the previous step's, rapier leaves velocities alone in
    // between with nothing in contact). Far below the friction limit (0.8): nothing saturates.
    let spawn = Pose2::new(1.0, 4.75, 0.0);
    let creep = |stiffness: Option<f64>| {
        let cfg = DriveConfig {
            longitudinal_stiffness: stiffness,
            ..config(4096, 1.0, 1.0)
        };
        let (mut world, mut robot) = apartment_with_rusty(spawn, &cfg);
        let dt = world.dt();
        let load = robot.drive().wheel_load;
        let profile = |t: f64| {
            if t < 1.0 {
                0.5 * t
            } else if t < 2.0 {
                0.5
            } else {
                (0.5 - 0.5 * (t - 2.0)).max(0.0)
            }
        };
        // [accelerating 0.3-1.0 s, braking 2.3-2.8 s]: (slip, predicted slip, ground, force * dt)
        let mut sums = [[0.0f64; 4]; 2];
        // The previous step's (ground, wheel) travel per wheel: v_ref dt of this one.
        let mut previous = [(0.0f64, 0.0f64); 2];
        for _ in 0..(2.8 / dt).round() as usize {
            let t = world.time();
            robot.set_twist(profile(t), 0.0);
            let before = *robot.slip();
            robot.step(&mut world).unwrap();
            let after = *robot.slip();
            let reference = previous;
            for (i, p) in previous.iter_mut().enumerate() {
                *p = (
                    after.ground_travel[i] - before.ground_travel[i],
                    after.wheel_travel[i] - before.wheel_travel[i],
                );
            }
            let window = if (0.3..1.0).contains(&t) {
                0
            } else if (2.3..2.8).contains(&t) {
                1
            } else {
                continue;
            };
            let contacts = robot.last_contacts().unwrap();
            for i in 0..2 {
                let wheel = after.wheel_travel[i] - before.wheel_travel[i];
                let ground = after.ground_travel[i] - before.ground_travel[i];
                let force = contacts[i].tyre_impulse[0] / dt;
                let kappa = stiffness.map_or(0.0, |c| force / (c * load));
                let s = &mut sums[window];
                s[0] += wheel - ground;
                let v_ref_dt = reference[i].0.abs().max(reference[i].1.abs());
                s[1] += kappa * v_ref_dt;
                s[2] += ground;
                s[3] += force * dt;
            }
        }
        (sums, robot.slip().saturated_steps, robot.model().mass)
    };
    let (sums, saturated, mass) = creep(Some(10.0));
    assert_eq!(saturated, [0, 0]);
    for (name, s, accel, t) in [
        ("accelerating", sums[0], 0.5, 0.7),
        ("braking", sums[1], -0.5, 0.5),
    ] {
        let (kappa, want) = (s[0] / s[2], s[1] / s[2]);
        let force = s[3] / t; // both wheels, N
        println!(
            "creep C = 10, {name}: slip ratio {kappa:.5}, from the forces {want:.5}; ground force \
             {force:.2} N (m a = {:.2} N)",
            mass * accel
        );
        // The traction force is the robot's m a (within the casters' rolling resistance).
        assert!(
            (force - mass * accel).abs() < 0.15 * mass * 0.5,
            "{force} N"
        );
        assert!(kappa.abs() > 0.004, "{name}: {kappa}");
        assert!(
            (kappa / want - 1.0).abs() < 0.01,
            "{name}: {kappa} vs {want}"
        );
    }
    // The rigid default does not creep at all (the same drive).
    let (sums, _, _) = creep(None);
    for s in sums {
        assert!((s[0] / s[2]).abs() < 1e-6, "{s:?}");
    }
}
