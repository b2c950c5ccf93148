//! Where the drive_route benchmark's time goes: the same scenario (Rusty on a random tour of
//! the Apartment, 10 people, a 360-beam scan at 10 Hz), simulated for a given number of
//! seconds with each part timed separately. `cargo run --release -p robots --example
//! route_profile -- 120` (also a convenient `perf record` target). Environment knobs for
//! experiments: `LB_DT` (physics step, s), `LB_PEOPLE` (crowd size, default 10), `LB_CCD=0`
//! (the chassis without CCD), `LB_GOALS` (tour goals; by default one per 10 simulated seconds,
//! at least 6, so that the robot is still driving when the run ends: a robot standing at its
//! last goal is cheaper to simulate and would flatter the figure).

use std::time::{Duration, Instant};

use robots::navigation::{FollowerState, TourScene, TourSceneSpec};
use world::{LidarNoise, LidarSpec, WorldConfig};

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(60.0);
    let seed = 11;
    let TourScene {
        mut world,
        mut robot,
        mut driver,
        mut rng,
    } = TourScene::apartment(&TourSceneSpec {
        seed,
        world: WorldConfig {
            dt: env_or("LB_DT", WorldConfig::default().dt),
            ..WorldConfig::default()
        },
        people: env_or("LB_PEOPLE", 10.0) as usize,
        goals: env_or("LB_GOALS", (seconds / 10.0).ceil().max(6.0)) as usize,
        ..TourSceneSpec::default()
    })
    .unwrap();
    if env_or("LB_CCD", 1.0) == 0.0 {
        world.physics_mut().bodies[robot.body()].enable_ccd(false);
    }
    let lidar = LidarSpec {
        noise: LidarNoise::typical(),
        ..LidarSpec::default()
    };
    let steps = (seconds / world.dt()).round() as usize;
    let scan_every = (1.0 / (lidar.rate_hz * world.dt())).round() as usize;
    let mut t = [Duration::ZERO; 5];
    let cpu0 = thread_cpu_ns();
    let all = Instant::now();
    for k in 0..steps {
        let t0 = Instant::now();
        driver.update(&world, &mut robot).unwrap();
        let t1 = Instant::now();
        robot.pre_step(&mut world).unwrap();
        let t2 = Instant::now();
        world.step();
        let t3 = Instant::now();
        robot.post_step(&world).unwrap();
        let t4 = Instant::now();
        t[0] += t1 - t0;
        t[1] += t2 - t1;
        t[2] += t3 - t2;
        t[3] += t4 - t3;
        if k % scan_every == 0 {
            let t5 = Instant::now();
            let (pose, inverted) = robot.laser_pose(&world).unwrap();
            let scan = world
                .scan(pose, inverted, &lidar, Some(robot.body()), &mut rng)
                .unwrap();
            std::hint::black_box(scan);
            t[4] += t5.elapsed();
        }
    }
    let wall = all.elapsed().as_secs_f64();
    if let (Some(a), Some(b)) = (cpu0, thread_cpu_ns()) {
        let cpu = (b - a) as f64 * 1e-9;
        println!(
            "simulation loop CPU time {cpu:.4} s = {:.0}x real time per core (setup excluded)",
            seconds / cpu
        );
    }
    let per_s = |d: Duration| d.as_secs_f64() * 1e3 / seconds;
    println!(
        "{seconds} s simulated in {wall:.3} s = {:.0}x real time; follower {:?}, blocked {:.1} s, {} back-offs, at {:?}",
        seconds / wall,
        driver.follower().state(),
        driver.follower().blocked_time(),
        driver.follower().back_offs(),
        robot.true_pose(&world).unwrap()
    );
    if driver.follower().state() == FollowerState::Finished {
        println!(
            "  warning: the tour finished before the run did; the figure includes time standing still (raise LB_GOALS)"
        );
    }
    let at = robot.true_pose(&world).unwrap();
    if std::env::var("LB_DEBUG").is_ok() {
        let free = robots::navigation::obstacle_ahead(&world, &robot, 2.0, 5).unwrap();
        let path = driver.follower().path();
        println!("  free ahead {free:.3} m; path {path:.2?}");
        for k in 0..5 {
            let reach = robot.model().footprint.reach();
            let off = reach * (2.0 * k as f64 / 4.0 - 1.0);
            let (s, c) = at.yaw.sin_cos();
            let r = world.cast_ray(
                at.x - s * off,
                at.y + c * off,
                at.yaw,
                2.0 + reach,
                Some(robot.body()),
            );
            println!("  ray {k}: offset {off:.3} -> {r:?}");
        }
    }
    for p in world.people() {
        let d = (p.x - at.x).hypot(p.y - at.y);
        if d < 1.5 {
            println!("  person at ({:.2}, {:.2}), {d:.2} m away", p.x, p.y);
        }
    }
    for (name, d) in ["driver", "pre_step", "world.step", "post_step", "scan"]
        .iter()
        .zip(t)
    {
        println!("  {name:<10} {:.3} ms per simulated s", per_s(d));
    }
}

fn env_or(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// This thread's CPU time so far, nanoseconds (Linux `/proc/thread-self/schedstat`, first
/// field); `None` where that file does not exist. Unlike the wall clock it does not count the
/// time the other engineers' builds hold the core.
fn thread_cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}
