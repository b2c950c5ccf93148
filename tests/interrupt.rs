//! SIGTERM to the real `locbench run` mid-run: it stops after the simulation in flight,
//! exits 143 with the finished runs and a summary marked `interrupted` written, and
//! `--resume` completes the run to the same summary as an uninterrupted one.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use scenarios::report::Summary;

/// Twelve trials of a 20 s loop, run one simulation at a time (`-j 1`): the run lasts many
/// times as long as the first trial does, so the signal lands mid-run.
const SCENARIO: &str = r#"
name: long_loop
trials: 12
duration_s: 20
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [5.5, 4.75], [3.75, 4.75], [3.75, 3.2]]
  max_speed_mps: 0.5
task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}
localizers:
  - {name: mcl, spec: {type: mcl, max_particles: 300}}
"#;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-int-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn cmd(file: &Path, out: &Path, resume: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_locbench"));
    c.args([
        "run",
        "-q",
        "-j",
        "1",
        "--no-series",
        "--seed",
        "5",
        "--out",
    ])
    .arg(out)
    .arg(file);
    if resume {
        c.arg("--resume");
    }
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

fn results(out: &Path) -> usize {
    let root = out.join("runs/long_loop");
    (0..12)
        .filter(|t| root.join(format!("{t}/mcl/result.json")).is_file())
        .count()
}

fn summary(out: &Path) -> Summary {
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json written");
    Summary::from_json(&text, "summary.json").unwrap()
}

#[test]
fn sigterm_stops_after_the_runs_in_flight_and_resume_finishes_them() {
    let dir = tmp("sigterm");
    let file = dir.join("long_loop.yaml");
    std::fs::write(&file, SCENARIO).unwrap();
    let out = dir.join("out");
    let mut child = cmd(&file, &out, false).spawn().expect("spawns locbench");
    let started = Instant::now();
    while results(&out) == 0 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "locbench ended before any result"
        );
        assert!(
            started.elapsed() < Duration::from_secs(300),
            "no result in 300 s"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    // SAFETY: kill(2) on our own child's pid, which has not been reaped (no wait yet).
    let rc = unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
    assert_eq!(rc, 0);
    let output = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(143), "{err}");
    assert!(err.contains("interrupted by SIGTERM"), "{err}");
    let partial = summary(&out);
    assert!(partial.interrupted);
    let finished = results(&out);
    // One simulation was in flight when the signal came (maybe a second had just started).
    assert!((1..=2).contains(&finished), "{finished} of 12 finished");
    assert_eq!(partial.runs.len(), finished);
    // Resume runs the rest; an uninterrupted run elsewhere gives the same summary.
    let resumed = cmd(&file, &out, true).output().unwrap();
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let whole_dir = dir.join("whole");
    let whole = cmd(&file, &whole_dir, false).output().unwrap();
    assert!(whole.status.success());
    let (resumed, whole) = (summary(&out), summary(&whole_dir));
    assert!(!resumed.interrupted);
    assert_eq!(resumed.runs.len(), 12);
    assert_eq!(resumed.without_timing(), whole.without_timing());
    // The runs finished before the signal are kept as they were.
    for r in &partial.runs {
        let w = whole.runs.iter().find(|w| w.key == r.key).unwrap();
        assert_eq!(r.without_timing(), w.without_timing());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
