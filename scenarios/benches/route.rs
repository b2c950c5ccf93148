//! The simulation on the suite's own path: `simulate` (the runner's code, with its scene
//! construction, route follower at 50 Hz, detours, and a 360-beam scan recorded at 10 Hz)
//! for Rusty on the built-in `long_run` random tour of the Apartment with 10 people walking.
//! No localizer runs: this is what every localizer's log costs before any of them sees it.
//!
//! The criterion group times the first SIM_SECONDS of a trial, setup included (the world, the
//! tour, the crowd and its planning tables are part of what a trial costs). After it the bench
//! prints the figure users plan with: simulated seconds per CPU second of this thread over
//! LONG_SECONDS, the median of 5 trials (CPU time, so another process holding the core does
//! not count).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use scenarios::runner::{Prepared, prepare, simulate};
use scenarios::spec::builtin;

/// Simulated seconds per criterion iteration.
const SIM_SECONDS: f64 = 10.0;
/// Simulated seconds per directly measured trial.
const LONG_SECONDS: f64 = 60.0;
/// People walking.
const PEOPLE: u32 = 10;

fn prepared(seconds: f64) -> Prepared {
    let mut sc = builtin("long_run").unwrap().unwrap();
    sc.spec.duration_s.value = seconds;
    sc.spec.crowd.people = PEOPLE;
    prepare(&sc).unwrap()
}

/// This thread's CPU time so far, seconds (Linux `/proc/thread-self/schedstat`, first field);
/// `None` where that file does not exist.
fn thread_cpu_s() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = stat.split_whitespace().next()?.parse().ok()?;
    Some(ns as f64 * 1e-9)
}

fn bench_route(c: &mut Criterion) {
    let short = prepared(SIM_SECONDS);
    let lidar = &short.scenario.spec.lidar;
    assert_eq!((lidar.beams, lidar.rate_hz), (360, 10.0));
    let mut group = c.benchmark_group("suite_simulation_10_people_scan_10hz");
    group.sample_size(10);
    group.bench_function("simulate_10_s", |b| {
        b.iter(|| black_box(simulate(&short, 1, 0).unwrap().ticks.len()))
    });
    group.finish();

    let long = prepared(LONG_SECONDS);
    let mut factors = Vec::new();
    for trial in 0..5 {
        let cpu0 = thread_cpu_s();
        let log = simulate(&long, 1, trial).unwrap();
        let Some(cpu) = thread_cpu_s().zip(cpu0).map(|(b, a)| b - a) else {
            eprintln!("suite_simulation: no per-thread CPU clock on this system");
            return;
        };
        assert_eq!(log.ticks.len(), (LONG_SECONDS * 10.0) as usize);
        factors.push(LONG_SECONDS / cpu);
    }
    factors.sort_by(f64::total_cmp);
    eprintln!(
        "suite_simulation: {:.0}x real time per core (median of 5 trials of {LONG_SECONDS} s, \
         setup included; all {:.0?})",
        factors[2], factors
    );
}

criterion_group!(benches, bench_route);
criterion_main!(benches);
