//! End-to-end tests of the suite: scenario text -> simulation -> localizers -> scores ->
//! summary, through the library and through the `locbench` binary. Kept short (a few simulated
//! seconds per run) so the whole file runs in seconds.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

use scenarios::events::{Reporter, Reporters, RunnerEvent, Silent};
use scenarios::report::{ResultsDir, ResultsDirOptions, Summary, merge};
use scenarios::results::{Partition, RunFailure};
use scenarios::runner::{Prepared, RunOptions, prepare, run};
use scenarios::spec::{LoadedScenario, load_str};

/// A short tracking loop in the living room and corridor, two localizers.
const SHORT: &str = r#"
name: short
trials: 2
duration_s: 8
lidar: {noise: {sigma_hit: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [5.5, 4.75]]
  max_speed_mps: 0.5
task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}
localizers:
  - {name: amcl, spec: {type: amcl, max_particles: 500, min_particles: 200}}
  - {name: mcl, spec: {type: mcl, max_particles: 300}}
"#;

/// A short kidnapped run: 12 s with the kidnap at 5 s.
const KIDNAP: &str = r#"
name: short_kidnap
trials: 2
duration_s: 12
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75]]
  max_speed_mps: 0.4
task: {type: kidnapped, kidnap_at_s: 5, min_distance_m: 3}
localizers:
  - {name: amcl, spec: {type: amcl, max_particles: 500, min_particles: 200}}
"#;

fn prepared(texts: &[&str]) -> Vec<Prepared> {
    texts
        .iter()
        .map(|t| {
            let sc: LoadedScenario = load_str(t, "<test>", None).expect("valid scenario");
            prepare(&sc).expect("prepares")
        })
        .collect()
}

fn opts(seed: u64) -> RunOptions {
    RunOptions {
        master_seed: seed,
        git_revision: Some("test".into()),
        ..RunOptions::default()
    }
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .expect("pool")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-e2e-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn a_short_tracking_run_scores_localized() {
    let p = prepared(&[SHORT]);
    let s = run(&p, &opts(3), &Silent);
    assert_eq!(s.runs.len(), 4, "2 trials x 2 localizers");
    let amcl = s.aggregate("short", "amcl").expect("aggregate");
    assert_eq!(amcl.failures, 0);
    let rmse = amcl.rmse_position_m.max.expect("rmse");
    assert!(rmse < 0.3, "tracking rmse {rmse} m");
    for r in s.runs.iter().filter(|r| r.key.localizer == "amcl") {
        // 8 s at 10 Hz; localized (0.3 m, 10 deg) at 90% of the steps or more.
        assert_eq!(r.steps, 80, "{:?}", r.key);
        assert!(
            r.tracking.localized_share >= 0.9,
            "{:?}: {:?}",
            r.key,
            r.tracking
        );
        assert!(r.failure.is_none());
    }
}

#[test]
fn results_are_bit_identical_for_one_and_two_threads() {
    let p = prepared(&[SHORT, KIDNAP]);
    let one = pool(1).install(|| run(&p, &opts(11), &Silent));
    let two = pool(2).install(|| run(&p, &opts(11), &Silent));
    assert_eq!(one.without_timing(), two.without_timing());
    // A different master seed gives different worlds (the kidnap target, the noise).
    let other = pool(2).install(|| run(&p, &opts(12), &Silent));
    assert_ne!(one.without_timing().runs, other.without_timing().runs);
    // The kidnapped scenario was scored as such.
    let k = one.aggregate("short_kidnap", "amcl").unwrap();
    assert!(k.recovery_time_s.is_some() && k.detected.is_some());
}

#[test]
fn partitions_merge_into_the_whole_run() {
    let p = prepared(&[SHORT, KIDNAP]);
    let whole = run(&p, &opts(5), &Silent);
    let parts: Vec<Summary> = (1..=3)
        .map(|m| {
            let mut o = opts(5);
            o.partition = Some(Partition { index: m, count: 3 });
            run(&p, &o, &Silent)
        })
        .collect();
    let n: usize = parts.iter().map(|s| s.runs.len()).sum();
    assert_eq!(n, whole.runs.len(), "parts are disjoint and cover the run");
    let merged = merge(&parts).unwrap();
    assert_eq!(merged.without_timing(), whole.without_timing());
}

/// Counts reused runs.
struct Count(Mutex<(usize, usize)>);
impl Reporter for Count {
    fn on_event(&self, e: &RunnerEvent) {
        if let RunnerEvent::RunFinished { reused, .. } = e {
            let mut c = self.0.lock().unwrap();
            if *reused { c.0 += 1 } else { c.1 += 1 }
        }
    }
}

#[test]
fn resume_reuses_finished_runs_and_writes_the_results_directory() {
    let dir = tmp("resume");
    let p = prepared(&[SHORT]);
    let mut o = opts(9);
    let with_series = ResultsDirOptions {
        write_series: true,
        ..ResultsDirOptions::default()
    };
    let files = ResultsDir::new(&dir, with_series);
    let first = run(&p, &o, &files);
    files.finish().unwrap();
    let run_dir = dir.join("runs/short/0/amcl");
    for f in ["result.json", "timeseries.csv", "truth.tum", "estimate.tum"] {
        assert!(run_dir.join(f).is_file(), "{f}");
    }
    let truth = std::fs::read_to_string(run_dir.join("truth.tum")).unwrap();
    assert_eq!(truth.lines().count(), 80);
    assert_eq!(
        truth.lines().next().unwrap().split(' ').count(),
        8,
        "t x y z qx qy qz qw"
    );
    for f in ["summary.json", "meta.json", "config.json"] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    // Interrupted: one run's result is lost. Resume redoes exactly that one.
    std::fs::remove_file(dir.join("runs/short/1/mcl/result.json")).unwrap();
    let files = ResultsDir::new(&dir, with_series);
    o.finished = files.finished_runs();
    let count = Count(Mutex::new((0, 0)));
    let second = run(&p, &o, &Reporters(vec![&count, &files]));
    files.finish().unwrap();
    assert_eq!(
        *count.0.lock().unwrap(),
        (3, 1),
        "trial 0 reused whole; trial 1 re-simulated for mcl only"
    );
    assert_eq!(first.without_timing(), second.without_timing());
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let s = Summary::from_json(&text, "summary.json").unwrap();
    assert_eq!(s.schema_version, scenarios::results::SCHEMA_VERSION);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn locbench(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .output()
        .expect("runs the binary")
}

#[test]
fn a_bad_scenario_file_is_refused_with_file_line_and_field() {
    let dir = tmp("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        (
            "unknown.yaml",
            SHORT.replace("trials: 2", "trials: 2\ntrails: 3"),
            "trails",
            4,
        ),
        (
            "type.yaml",
            SHORT.replace("duration_s: 8", "duration_s: eight"),
            "duration_s",
            4,
        ),
        (
            // A wrong type inside a localizer's internally tagged `spec`: its own line and key.
            "spec_type.yaml",
            SHORT.replace("max_particles: 300}", "max_particles: lots}"),
            "localizers[1].spec.max_particles",
            12,
        ),
        (
            "negative.yaml",
            SHORT.replace("duration_s: 8", "duration_s: -8"),
            "duration_s",
            4,
        ),
        (
            "wall.yaml",
            SHORT.replace("[5.5, 4.75]]", "[5.5, 4.75], [5.5, 2.0]]"),
            "route.waypoints[4]",
            7,
        ),
    ];
    for (name, text, field, line) in cases {
        let f = dir.join(name);
        std::fs::write(&f, text).unwrap();
        let out = locbench(&["run", "-q", "--no-write", f.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{name} must be refused");
        assert!(
            err.contains(&format!("{}:{line}:", f.display())),
            "{name}: {err}"
        );
        assert!(err.contains(&format!("`{field}`")), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
        if name == "spec_type.yaml" {
            assert!(
                err.contains("expected an unsigned integer (u64), found `lots`"),
                "{err}"
            );
        }
    }
    let out = locbench(&[
        "run",
        "-q",
        "--no-write",
        dir.join("missing.yaml").to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.yaml"));
    std::fs::remove_dir_all(&dir).unwrap();
}

fn write_summary(path: &Path, s: &Summary) {
    std::fs::write(path, serde_json::to_vec_pretty(s).unwrap()).unwrap();
}

#[test]
fn compare_exits_non_zero_on_a_regression() {
    let dir = tmp("compare");
    std::fs::create_dir_all(&dir).unwrap();
    // Three trials: enough for the paired RMSE interval.
    let p = prepared(&[&SHORT.replace("trials: 2", "trials: 3")]);
    let base = run(&p, &opts(4), &Silent);
    // A "new" version whose amcl diverges in every run and tracks 3x worse.
    let mut runs = base.runs.clone();
    for r in runs.iter_mut().filter(|r| r.key.localizer == "amcl") {
        r.failure = Some(RunFailure::Diverged {
            t_s: 1.0,
            message: "test".into(),
        });
        r.tracking.rmse_position_m = r.tracking.rmse_position_m.map(|v| 3.0 * v + 0.05);
    }
    let worse = Summary::from_runs(runs, base.master_seed, "test".into(), None);
    let (b, n) = (dir.join("base.json"), dir.join("new.json"));
    write_summary(&b, &base);
    write_summary(&n, &worse);
    let same = locbench(&["compare", b.to_str().unwrap(), b.to_str().unwrap()]);
    assert!(
        same.status.success(),
        "{}",
        String::from_utf8_lossy(&same.stdout)
    );
    let out = locbench(&["compare", b.to_str().unwrap(), n.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(
        text.contains("short / amcl: failed (diverged / NaN / crashed) runs 0 -> 3 of 3 paired"),
        "{text}"
    );
    assert!(text.contains("short / amcl: rmse_position_m +"), "{text}");
    std::fs::remove_dir_all(&dir).unwrap();
}
