//! Cost of one grid-localization update (prediction + correction + estimate) at the chapter's
//! three operating points, for a lost (uniform) belief and a converged one, single thread;
//! and the localizer's memory. Target at 0.15 m x 5 deg (345 600 pose cells on 12 x 9 m):
//! under 10 ms lost and under 2 ms converged.
//!
//! `cargo bench -p localizers --bench grid`

use std::hint::black_box;
use std::sync::Arc;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};

use localizers::{
    GridConfig, GridLocalizer, Initialization, LaserScan, Localizer, OdometryControl, Pose2,
};

#[path = "../tests/grid_support/mod.rs"]
mod grid_support;
use grid_support::{TOUR, apartment, mount, odom_of, route, scan_at};

/// The operating points: (label, xy metres, yaw degrees).
const POINTS: &[(&str, f64, f64)] = &[
    ("0.8m_45deg", 0.8, 45.0),
    ("0.3m_15deg", 0.3, 15.0),
    ("0.15m_5deg", 0.15, 5.0),
];

/// The tour, its odometry and scans.
struct Drive {
    odom: Vec<Pose2>,
    scans: Vec<LaserScan>,
    poses: Vec<Pose2>,
}

fn tour() -> Drive {
    let map = apartment();
    let poses = route(TOUR, 0.05, 10f64.to_radians());
    let m = mount();
    Drive {
        odom: poses.iter().map(odom_of).collect(),
        scans: poses.iter().map(|p| scan_at(&map, &m, p)).collect(),
        poses,
    }
}

/// This thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), so the figure does not depend on how
/// many other processes share the two cores; `None` if the clock is unavailable.
fn thread_cpu() -> Option<Duration> {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, exclusively borrowed out pointer for clock_gettime.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    (rc == 0).then(|| Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32))
}

/// What a sample measures.
#[derive(Clone, Copy)]
enum Clock {
    /// Elapsed wall time.
    Wall,
    /// This thread's CPU time (falls back to wall time where unavailable).
    ThreadCpu,
}

/// Times `step` only; `reset` (untimed) brings the localizer back to the state to measure, so
/// the localizer's scratch is reused as in steady operation (a clone per sample would time
/// page faults of fresh buffers instead).
fn timed(
    clock: Clock,
    iters: u64,
    loc: &mut GridLocalizer,
    mut reset: impl FnMut(&mut GridLocalizer),
    mut step: impl FnMut(&mut GridLocalizer),
) -> Duration {
    let mut total = Duration::ZERO;
    for _ in 0..iters {
        reset(loc);
        match (clock, thread_cpu()) {
            (Clock::ThreadCpu, Some(c0)) => {
                step(loc);
                total += thread_cpu().unwrap_or(c0).saturating_sub(c0);
            }
            _ => {
                let t0 = Instant::now();
                step(loc);
                total += t0.elapsed();
            }
        }
    }
    total
}

fn updates(c: &mut Criterion) {
    // Wall time is what a user waits; on a shared machine it also counts other processes'
    // turns, so the thread's CPU time is reported alongside.
    for (group_name, clock) in [
        ("grid_update", Clock::Wall),
        ("grid_update_cpu_time", Clock::ThreadCpu),
    ] {
        updates_with(c, group_name, clock);
    }
}

fn updates_with(c: &mut Criterion, group_name: &str, clock: Clock) {
    let map = Arc::new(apartment());
    let d = tour();
    // The timed step: 0.2 m along the first leg (lost), or the step from scan 244 to 248 in
    // the corridor after tracking from scan 200 (converged).
    let u_lost = OdometryControl::between(&d.odom[0], &d.odom[4]);
    let u_conv = OdometryControl::between(&d.odom[244], &d.odom[248]);
    let mut group = c.benchmark_group(group_name);
    group.sample_size(20);
    for &(label, xy, yaw) in POINTS {
        let cfg = GridConfig::with_resolution(xy, yaw);
        let mut loc = GridLocalizer::new(map.clone(), mount(), cfg.clone()).unwrap();
        // One step first so the per-map lookup is padded for this sensor's reach (done once
        // per map, on the first scan).
        loc.initialize(&Initialization::Global).unwrap();
        loc.step(&u_lost, &d.scans[4]).unwrap();
        println!(
            "grid {label}: {} pose cells ({} free (x, y) cells x {} headings), {} bytes",
            loc.pose_cell_count(),
            loc.xy_cell_count(),
            loc.yaw_bins(),
            loc.memory_bytes().unwrap()
        );
        group.bench_function(format!("{label}/lost"), |b| {
            b.iter_custom(|iters| {
                timed(
                    clock,
                    iters,
                    &mut loc,
                    |l| l.initialize(&Initialization::Global).unwrap(),
                    |l| {
                        black_box(l.step(&u_lost, &d.scans[4]).unwrap());
                    },
                )
            })
        });
        for (floor_label, floor) in [("floor", cfg.kidnap_floor), ("no_floor", 0.0)] {
            let mut loc = GridLocalizer::new(
                map.clone(),
                mount(),
                GridConfig {
                    kidnap_floor: floor,
                    ..cfg.clone()
                },
            )
            .unwrap();
            // Converged: tracked from a tight prior over 2 m of corridor (10 updates at the
            // fine grid), untimed, before each timed step.
            let reset = |l: &mut GridLocalizer| {
                l.initialize(&Initialization::Tracking {
                    mean: d.poses[200],
                    covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.003]],
                })
                .unwrap();
                for i in 200..=244 {
                    l.update(&d.odom[i], &d.scans[i], false).unwrap();
                }
            };
            reset(&mut loc);
            println!(
                "grid {label} converged ({floor_label}): {} live (x, y) cells, error {:.3} m",
                loc.live_xy_cell_count(),
                loc.estimate().unwrap().pose.distance(&d.poses[244])
            );
            group.bench_function(format!("{label}/converged_{floor_label}"), |b| {
                b.iter_custom(|iters| {
                    timed(clock, iters, &mut loc, reset, |l| {
                        black_box(l.step(&u_conv, &d.scans[248]).unwrap());
                    })
                })
            });
        }
    }
    group.finish();
}

fn precompute(c: &mut Criterion) {
    let map = Arc::new(apartment());
    c.bench_function("grid_new_0.15m_5deg", |b| {
        b.iter(|| GridLocalizer::new(map.clone(), mount(), GridConfig::default()).unwrap())
    });
}

criterion_group!(benches, updates, precompute);
criterion_main!(benches);
