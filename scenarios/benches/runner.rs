//! The runner's speed: simulating one scenario log (world + robot + 360-beam LiDAR at 10 Hz),
//! replaying it into each standard localizer, and whole `run`s over a few seeds with 1 and 2
//! worker threads (the suite's "under 3 minutes on 2 cores" budget is spent here).
//!
//! Scenario: the built-in `tracking` cut to SIM_SECONDS. After the criterion groups the bench
//! prints the figures a user plans with: simulated seconds per wall second for the simulation
//! and for each replay, and the wall cost of one (trial, localizer) run at 1 and 2 threads.

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use scenarios::events::Silent;
use scenarios::runner::{Prepared, RunOptions, prepare, replay, run, simulate};
use scenarios::spec::{LoadedScenario, builtin};

/// Simulated seconds per log.
const SIM_SECONDS: f64 = 20.0;
/// Seeds (trials) of the whole-run group.
const TRIALS: u32 = 4;

fn scenario(trials: u32) -> LoadedScenario {
    let mut sc = builtin("tracking").unwrap().unwrap();
    sc.spec.duration_s.value = SIM_SECONDS;
    sc.spec.trials.value = trials;
    sc
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
}

fn options() -> RunOptions {
    RunOptions {
        master_seed: 1,
        git_revision: Some("bench".into()),
        ..RunOptions::default()
    }
}

/// This process's CPU time (user + system), seconds, from `/proc/self/stat` (Linux; clock
/// ticks assumed 100 Hz, the kernel's USER_HZ); `None` elsewhere. CPU per wall second tells a
/// missing 2-thread speed-up on a shared machine (the pool got one core's worth) from a
/// serial runner (it would use one core's worth while idle cores wait).
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the `(comm)`: state is field 3, utime 14, stime 15.
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn whole_run(p: &[Prepared]) -> usize {
    run(p, &options(), &Silent).runs.len()
}

/// The built-in spec of a localizer entry (the bench's scenario has only built-in ones).
fn builtin_spec(e: &scenarios::spec::LocalizerEntry) -> &localizers::LocalizerSpec {
    e.spec.as_ref().expect("a built-in localizer")
}

fn bench_runner(c: &mut Criterion) {
    let sc = scenario(1);
    let prepared = prepare(&sc).unwrap();
    let log = simulate(&prepared, 1, 0).unwrap();
    let mut group = c.benchmark_group("runner_tracking_20s");
    group.sample_size(10);
    group.bench_function("simulate_log", |b| {
        b.iter(|| black_box(simulate(&prepared, 1, 0).unwrap().ticks.len()))
    });
    for e in sc.localizers() {
        group.bench_function(format!("replay_{}", e.name), |b| {
            b.iter(|| black_box(replay(&log, builtin_spec(e), 7, &[], None).steps.len()))
        });
    }
    let many = [prepare(&scenario(TRIALS)).unwrap()];
    for threads in [1, 2] {
        let tp = pool(threads);
        group.bench_function(format!("run_{TRIALS}_trials_{threads}_threads"), |b| {
            b.iter(|| tp.install(|| black_box(whole_run(&many))))
        });
    }
    group.finish();

    // The planning figures, measured directly (one pass each).
    let t0 = Instant::now();
    let log = simulate(&prepared, 1, 1).unwrap();
    let sim_wall = t0.elapsed().as_secs_f64();
    eprintln!(
        "simulate: {:.0} simulated s per wall s ({SIM_SECONDS} s, {} scans, in {sim_wall:.3} s)",
        SIM_SECONDS / sim_wall,
        log.ticks.len()
    );
    for e in sc.localizers() {
        let t0 = Instant::now();
        let r = replay(&log, builtin_spec(e), 7, &[], None);
        let wall = t0.elapsed().as_secs_f64();
        eprintln!(
            "replay {:<17} {:>7.0} simulated s per wall s ({:.1} ms per run of {SIM_SECONDS} s{})",
            e.name,
            SIM_SECONDS / wall,
            wall * 1e3,
            r.failure
                .map(|f| format!("; FAILED: {f}"))
                .unwrap_or_default()
        );
    }
    let runs = TRIALS as usize * sc.localizers().len();
    let mut walls = Vec::new();
    for threads in [1, 2] {
        let tp = pool(threads);
        let cpu0 = cpu_seconds();
        let t0 = Instant::now();
        let n = tp.install(|| whole_run(&many));
        let wall = t0.elapsed().as_secs_f64();
        let cpu = cpu_seconds().zip(cpu0).map(|(b, a)| b - a);
        assert_eq!(n, runs);
        walls.push(wall);
        eprintln!(
            "run {TRIALS} trials x {} localizers, {threads} thread(s): {wall:.2} s, \
             {:.0} ms per (trial, localizer) run, {:.0} simulated s per wall s, \
             CPU s per wall s {}",
            sc.localizers().len(),
            wall * 1e3 / runs as f64,
            f64::from(TRIALS) * SIM_SECONDS / wall,
            cpu.map_or("-".into(), |c| format!("{:.2}", c / wall))
        );
    }
    eprintln!("2-thread speed-up: {:.2}x", walls[0] / walls[1]);
}

criterion_group!(benches, bench_runner);
criterion_main!(benches);
