//! External localizers end to end: the two shipped examples (pure Python, and Rust on the
//! `localizers` crate) track a simulated run through the protocol, and every way a process
//! can misbehave ends only its own run, as a scored failure with the reason and its stderr,
//! while the other localizers of the run and the results directory stay intact.
//!
//! The Python cases need `python3` (any 3.x, standard library only); they skip with a printed
//! reason where it is absent.

use std::path::{Path, PathBuf};
use std::process::Command;

use scenarios::report::Summary;
use scenarios::results::{RunFailure, RunResult};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn python() -> Option<&'static str> {
    let ok = Command::new("python3")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!("SKIP: python3 not found; the Python external-localizer cases need it");
    }
    ok.then_some("python3")
}

fn temp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-ext-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A 20 s tracking loop through the living room, the corridor and room B, with `localizers`
/// (YAML list items) after a built-in MCL.
fn scenario(name: &str, trials: u32, localizers: &str) -> String {
    format!(
        r#"
name: {name}
trials: {trials}
duration_s: 20
lidar: {{noise: {{sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0]]
  max_speed_mps: 0.5
task: {{type: tracking, initial_sigma_xy_m: 0.1, initial_sigma_yaw_deg: 5}}
localizers:
  - {{name: mcl, spec: {{type: mcl, max_particles: 500}}}}
{localizers}
"#
    )
}

fn locbench(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .output()
        .expect("the locbench binary runs")
}

fn read_summary(dir: &Path) -> Summary {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    Summary::from_json(&text, "summary.json").expect("a summary")
}

fn runs_of<'a>(s: &'a Summary, localizer: &str) -> Vec<&'a RunResult> {
    s.runs
        .iter()
        .filter(|r| r.key.localizer == localizer)
        .collect()
}

/// Median over trials of the position RMSE.
fn rmse(runs: &[&RunResult]) -> f64 {
    let mut v: Vec<f64> = runs
        .iter()
        .map(|r| r.tracking.rmse_position_m.unwrap_or(f64::INFINITY))
        .collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Both trials ran as an external localizer without failure, localized at >= 95% of scans,
/// with a median position RMSE under 0.15 m.
fn assert_tracks(runs: &[&RunResult]) {
    assert_eq!(runs.len(), 2);
    for r in runs {
        assert_eq!(r.failure, None, "{:?}", r.stderr_tail);
        assert_eq!(r.localizer_kind, "external");
        assert!(r.tracking.success, "{}: {:?}", r.key.path(), r.tracking);
    }
    assert!(rmse(runs) < 0.15, "median RMSE {}", rmse(runs));
}

/// The pure-Python MCL, added with `--localizer-cmd`, tracks both trials: no failure, the
/// truth within 0.3 m / 10 deg at >= 95% of scans (the suite's tracking success), a
/// measured CPU cost per correcting update, and its estimates in the trial's ROS 2 bag.
#[test]
fn python_example_tracks_through_the_protocol() {
    let Some(py) = python() else { return };
    let dir = temp("py");
    let file = dir.join("s.yaml");
    std::fs::write(&file, scenario("ext_py", 2, "")).unwrap();
    let script = root().join("examples/external/python_mcl.py");
    let cmd = format!("{py} '{}'", script.display());
    let out = dir.join("out");
    let o = locbench(&[
        "run",
        file.to_str().unwrap(),
        "--localizer-cmd",
        &cmd,
        "--localizer-name",
        "python_mcl",
        "--mcap",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = read_summary(&out);
    let py_runs = runs_of(&s, "python_mcl");
    assert_tracks(&py_runs);
    // The bag is written from the scored runs' tracks, so the process's estimates are in it
    // beside the built-in MCL's (they used to be left out: bags replayed built-ins only).
    let meta = std::fs::read_to_string(out.join("runs/ext_py/0/bag/metadata.yaml")).unwrap();
    for topic in ["/locbench/python_mcl/pose", "/locbench/mcl/pose"] {
        assert!(meta.contains(topic), "{topic} not in the bag:\n{meta}");
    }
    for r in &py_runs {
        let ms = r.cost.ms_per_update_median.expect("a measured update cost");
        assert!(ms > 0.0, "{ms}");
    }
    assert!(
        out.join("runs/ext_py/0/python_mcl/timeseries.csv")
            .is_file()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The Rust example (AMCL from the `localizers` crate behind the protocol, built by
/// `cargo test --all-targets` as an example) tracks through a scenario file's `external:`.
#[test]
fn rust_example_tracks_through_the_protocol() {
    // Examples are built beside the test binaries' directory: target/<profile>/examples.
    let exe = std::env::current_exe().unwrap();
    let examples = exe.parent().unwrap().parent().unwrap().join("examples");
    let bin = examples.join("external_rust_mcl");
    if !bin.is_file() {
        eprintln!(
            "SKIP: {} not built (run `cargo test --all-targets` or `cargo build --example external_rust_mcl`)",
            bin.display()
        );
        return;
    }
    let dir = temp("rs");
    let entry = format!(
        "  - {{name: rust_mcl, external: {{command: ['{}'], timeout_s: 10}}}}",
        bin.display()
    );
    let file = dir.join("s.yaml");
    std::fs::write(&file, scenario("ext_rs", 2, &entry)).unwrap();
    let out = dir.join("out");
    let o = locbench(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = read_summary(&out);
    assert_tracks(&runs_of(&s, "rust_mcl"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every misbehaviour ends only the misbehaving localizer's run, from the tick it happened,
/// with the reason and the process's stderr in summary.json; the built-in MCL of the same run
/// is unaffected, and the exit code is 0 (a localizer failing is a result, not an error).
#[test]
fn misbehaving_processes_fail_alone_with_the_reason() {
    let Some(py) = python() else { return };
    let script = root().join("tests/external/fault_localizer.py");
    let cases = [
        // (mode, at tick, expected failure text, expected stderr line)
        (
            "crash",
            5,
            "at tick 5 (t = 0.50 s): the process exited (exit status: 3)",
            true,
        ),
        (
            "hang",
            5,
            "at tick 5 (t = 0.50 s): no answer within 1 s",
            true,
        ),
        ("garbage", 5, "malformed output", true),
        ("nan", 5, "NaN and Infinity are not JSON numbers", true),
        (
            "wrong_seq",
            5,
            "expected the answer to tick 5, got an answer to tick 6",
            true,
        ),
        ("exit", 5, "the process exited (exit status: 0)", true),
        (
            "version",
            0,
            "expected protocol version 1 (the version this locbench speaks), got protocol version 99",
            false,
        ),
        (
            "refuse",
            0,
            "the localizer reported an error: this localizer cannot start tracking",
            false,
        ),
    ];
    let mut entries = String::new();
    for (mode, at, _, _) in &cases {
        entries.push_str(&format!(
            "  - {{name: {mode}, external: {{command: [{py}, '{}', {mode}, '{at}'], timeout_s: 1}}}}\n",
            script.display()
        ));
    }
    entries.push_str(&format!(
        "  - {{name: ok, external: {{command: [{py}, '{}', ok, '0']}}}}\n",
        script.display()
    ));
    let dir = temp("faults");
    let file = dir.join("s.yaml");
    std::fs::write(
        &file,
        scenario("faults", 1, &entries).replace("duration_s: 20", "duration_s: 3"),
    )
    .unwrap();
    let out = dir.join("out");
    let o = locbench(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = read_summary(&out);
    for (mode, at, text, stderr) in &cases {
        let r = runs_of(&s, mode)[0];
        let Some(RunFailure::External { message: why }) = r.failure.clone() else {
            panic!(
                "{mode}: not an external localizer's failure: {:?}",
                r.failure
            );
        };
        assert!(why.contains(text), "{mode}: {why}");
        assert!(
            why.contains(&format!("external localizer `{mode}`")),
            "{mode}: {why}"
        );
        if *stderr {
            let line = format!("fault_localizer: {mode} at tick {at}");
            assert!(r.stderr_tail.contains(&line), "{mode}: {:?}", r.stderr_tail);
        }
        // The run still has a record per scan; the scans before the fault have estimates.
        let csv = std::fs::read_to_string(out.join(format!("runs/faults/0/{mode}/timeseries.csv")))
            .unwrap();
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        assert_eq!(rows.len(), 30, "{mode}");
        let with_estimate = rows
            .iter()
            .filter(|l| !l.split(',').nth(4).unwrap().is_empty())
            .count();
        assert_eq!(with_estimate, *at as usize, "{mode}");
    }
    for name in ["mcl", "ok"] {
        let r = runs_of(&s, name)[0];
        assert_eq!(r.failure, None, "{name}");
        assert!(
            out.join(format!("runs/faults/0/{name}/result.json"))
                .is_file()
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A command that cannot start is refused before anything runs, naming the file and field.
#[test]
fn a_missing_program_is_refused_up_front() {
    let dir = temp("missing");
    let file = dir.join("s.yaml");
    let entry = "  - {name: mine, external: {command: [./no_such_localizer.py]}}";
    std::fs::write(&file, scenario("missing", 1, entry)).unwrap();
    let o = locbench(&["run", file.to_str().unwrap(), "--no-write", "-q"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("localizers[1].external.command"), "{err}");
    assert!(err.contains("no_such_localizer.py (no such file)"), "{err}");
    let good = dir.join("good.yaml");
    std::fs::write(&good, scenario("good", 1, "")).unwrap();
    let o = locbench(&[
        "run",
        good.to_str().unwrap(),
        "--localizer-cmd",
        "no-such-prog-xyz",
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--localizer-cmd: cannot start \"no-such-prog-xyz\" (not found on PATH)"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
