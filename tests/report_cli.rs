//! `locbench report` on what it is given: a results directory (the page is written, and what
//! the directory lacks is listed on it), and the bad inputs it must refuse by name: a
//! directory that is not a results directory and a summary of another schema version.

use std::path::{Path, PathBuf};
use std::process::Command;

use scenarios::results::SCHEMA_VERSION;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn locbench(args: &[&str], extra: &[&Path]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args(args)
        .args(extra)
        .output()
        .expect("runs the binary")
}

const TINY: &str = r#"
name: tiny
trials: 2
duration_s: 4
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75]]
  max_speed_mps: 0.5
task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}
localizers:
  - {name: mcl, spec: {type: mcl, max_particles: 200}}
"#;

#[test]
fn a_directory_without_a_summary_is_refused_naming_it() {
    let d = tmp("empty");
    let out = locbench(&["report"], &[&d]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&d.display().to_string()), "{err}");
    assert!(err.contains("not a results directory"), "{err}");
    assert!(!d.join("index.html").exists(), "nothing written");
}

#[test]
fn another_schema_version_is_refused_with_the_version() {
    let d = tmp("schema");
    std::fs::write(
        d.join("summary.json"),
        r#"{"schema_version": 99, "runs": [], "aggregates": []}"#,
    )
    .unwrap();
    let out = locbench(&["report"], &[&d]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("summary.json"), "{err}");
    assert!(err.contains("schema_version 99"), "{err}");
}

#[test]
fn missing_run_files_are_listed_on_the_page_and_the_rest_is_drawn() {
    let d = tmp("missing");
    let file = d.join("tiny.yaml");
    std::fs::write(&file, TINY).unwrap();
    let results = d.join("results");
    let out = locbench(
        &["run", "--quiet", "--replay", "none", "--out"],
        &[&results, &file],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        results.join("index.html").is_file(),
        "written at the end of a run"
    );
    let gone = results.join("runs/tiny/1/mcl/timeseries.csv");
    std::fs::remove_file(&gone).unwrap();
    let page_dir = d.join("page");
    let out = locbench(&["report", "--out"], &[&page_dir, &results]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("1 expected files are missing"), "{err}");
    let html = std::fs::read_to_string(page_dir.join("index.html")).unwrap();
    assert!(
        html.contains("runs/tiny/1/mcl/timeseries.csv"),
        "listed on the page"
    );
    // Trial 0 still has its series: its error plot is drawn; trial 1 has none to draw.
    assert!(page_dir.join("plots/error/tiny_0.svg").is_file());
    assert!(!page_dir.join("plots/error/tiny_1.svg").exists());
    let svg = std::fs::read_to_string(page_dir.join("plots/success.svg")).unwrap();
    assert_eq!(
        svg.matches("@font-face").count(),
        1,
        "the font travels with the SVG"
    );
}

#[test]
fn a_comparison_page_marks_the_regressed_pair() {
    let d = tmp("compare");
    let file = d.join("tiny.yaml");
    // Three trials: enough for the paired RMSE interval.
    std::fs::write(&file, TINY.replace("trials: 2", "trials: 3")).unwrap();
    let base = d.join("base");
    let out = locbench(
        &["run", "--quiet", "--replay", "none", "--no-report", "--out"],
        &[&base, &file],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The candidate: the same summary with the position RMSE three times worse.
    let mut s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(base.join("summary.json")).unwrap()).unwrap();
    let m = &mut s["aggregates"][0]["rmse_position_m"]["median"];
    *m = serde_json::json!(m.as_f64().unwrap() * 3.0 + 0.05);
    // ... and every run's, which the paired comparison reads.
    for r in s["runs"].as_array_mut().unwrap() {
        let trial = r["key"]["trial"].as_f64().unwrap();
        let m = &mut r["tracking"]["rmse_position_m"];
        *m = serde_json::json!(m.as_f64().unwrap() * 3.0 + 0.05 + 0.001 * trial);
    }
    let cand = d.join("cand.json");
    std::fs::write(&cand, s.to_string()).unwrap();
    let page = d.join("compare.html");
    let out = locbench(&["compare", "--html"], &[&page, &base, &cand]);
    assert_eq!(out.status.code(), Some(1), "a regression exits 1: {out:?}");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("1 regression(s) beyond tolerance"), "{html}");
    assert_eq!(html.matches("<tr class=\"regression\">").count(), 1);
    assert!(html.contains("<td>tiny</td><td>mcl</td>"));
    assert_eq!(
        html.matches("<svg").count(),
        2,
        "baseline and candidate charts"
    );
}

/// `compare` refuses a baseline of another schema version, naming both versions, before it
/// reads any score (schema 2 changed what `runs` counts and added fields; comparing across
/// would flag or hide changes no localizer made). It used to report only "not supported". A
/// schema 2 baseline, whose failures are bare text, still compares with schema 3.
#[test]
fn compare_refuses_two_schema_versions_naming_both() {
    let d = tmp("compare-versions");
    let file = d.join("tiny.yaml");
    std::fs::write(&file, TINY).unwrap();
    let new = d.join("new");
    let out = locbench(
        &["run", "--quiet", "--replay", "none", "--no-report", "--out"],
        &[&new, &file],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(new.join("summary.json")).unwrap()).unwrap();
    s["schema_version"] = serde_json::json!(1);
    let old = d.join("old.json");
    std::fs::write(&old, s.to_string()).unwrap();
    let out = locbench(&["compare"], &[&old, &new]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    let current = format!("(schema_version {SCHEMA_VERSION})");
    assert!(
        err.contains("(schema_version 1) with") && err.contains(&current),
        "{err}"
    );
    assert!(err.contains("re-run the baseline"), "{err}");
    s["schema_version"] = serde_json::json!(2);
    s["runs"][0]["failure"] = serde_json::json!("diverged at t = 1.00 s: stored as text");
    std::fs::write(&old, s.to_string()).unwrap();
    let out = locbench(&["compare"], &[&old, &new]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(2), "{err}");
}

/// The gate, as the CI job uses it. A degraded MCL (60 particles instead of 500, motion noise
/// alphas 2.0) on the same seeds is flagged from the paired trials; a re-run is not, and
/// neither is a re-run with another master seed. Before the paired comparison the gate compared
/// medians with a 20% tolerance: a degradation that made the true error 3-4x worse moved the
/// reported RMSE 6-9% and was not flagged. Also: `--tolerances FILE` is read (a tolerance wide
/// enough passes the degraded filter) and a bad key in it is refused by name.
#[test]
fn the_gate_flags_a_degraded_filter_from_paired_trials_and_passes_a_rerun() {
    const BASE: &str = r#"
name: gate
trials: 8
duration_s: 20
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0]]
  max_speed_mps: 0.5
task: {type: tracking, initial_sigma_xy_m: 0.1, initial_sigma_yaw_deg: 5}
localizers:
  - {name: mcl, spec: {type: mcl, max_particles: 500}}
"#;
    let d = tmp("gate");
    let base = d.join("base.yaml");
    let worse = d.join("worse.yaml");
    std::fs::write(&base, BASE).unwrap();
    std::fs::write(
        &worse,
        BASE.replace(
            "{type: mcl, max_particles: 500}",
            "{type: mcl, max_particles: 60, alpha1: 2.0, alpha2: 2.0, alpha3: 2.0, alpha4: 2.0}",
        ),
    )
    .unwrap();
    let run = |file: &Path, out: &str, seed: &str| {
        let o = locbench(
            &[
                "run",
                "-q",
                "--replay",
                "none",
                "--no-report",
                "--seed",
                seed,
                "--out",
            ],
            &[&d.join(out), file],
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        d.join(out)
    };
    let (b, again, other, w) = (
        run(&base, "b", "1"),
        run(&base, "again", "1"),
        run(&base, "other", "2"),
        run(&worse, "w", "1"),
    );
    let compare = |x: &Path, y: &Path, extra: &[&Path]| {
        let mut args: Vec<&Path> = extra.to_vec();
        args.extend([x, y]);
        let o = locbench(&["compare"], &args);
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr),
        )
    };
    let (code, out) = compare(&b, &w, &[]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("1 of them trial by trial"), "{out}");
    assert!(
        out.contains("WORSE:  gate / mcl: rmse_position_m +")
            && out.contains("over 8 paired trials"),
        "{out}"
    );
    for y in [&again, &other] {
        let (code, out) = compare(&b, y, &[]);
        assert_eq!(code, Some(0), "{out}");
    }
    let wide = d.join("wide.yaml");
    std::fs::write(&wide, "rmse_share: 100.0\nrmse_floor_m: 1.0\n").unwrap();
    let (code, out) = compare(&b, &w, &[Path::new("--tolerances"), &wide]);
    assert_eq!(code, Some(0), "{out}");
    let bad = d.join("bad.yaml");
    std::fs::write(&bad, "rmse_shar: 0.1\n").unwrap();
    let (code, out) = compare(&b, &w, &[Path::new("--tolerances"), &bad]);
    assert_eq!(code, Some(2), "{out}");
    assert!(
        out.contains("bad.yaml") && out.contains("rmse_shar"),
        "{out}"
    );
}

/// A trial whose world cannot be simulated (a kidnap target 40 m away in a 12 m x 9 m
/// apartment) is the harness's failure: named on stderr with its trial, seed and reason, in
/// no localizer's denominator, and the run exits 1 (runs failed; 2 is kept for bad input)
/// unless `--allow-sim-failures`. It exited 2, like a bad input, before exit codes were
/// decided in one place; its reason was bare text before it was typed.
#[test]
fn a_simulation_failure_is_named_left_out_and_fails_the_run() {
    let d = tmp("simfail");
    let file = d.join("far.yaml");
    std::fs::write(
        &file,
        TINY.replace("name: tiny", "name: far").replace(
            "task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}",
            "task: {type: kidnapped, kidnap_at_s: 2, min_distance_m: 40}",
        ),
    )
    .unwrap();
    let results = d.join("results");
    let out = locbench(&["run", "--quiet", "--out"], &[&results, &file]);
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    for want in [
        "SIMULATION FAILURES (2 trials",
        "2 trials could not be simulated",
        "far trial 0 (master seed 1): ",
        "far trial 1 (master seed 1): ",
        "no free kidnap target 40 m away",
        "--allow-sim-failures",
    ] {
        assert!(err.contains(want), "{want:?} not in {err}");
    }
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(results.join("summary.json")).unwrap())
            .unwrap();
    let a = &s["aggregates"][0];
    assert_eq!(a["runs"], 0, "{a}");
    assert_eq!(a["simulation_failures"], 2);
    assert_eq!(a["failures"], 0, "no localizer failed");
    // Typed in result.json: the part that refused, then its message.
    let why = &s["runs"][0]["simulation_failure"];
    assert_eq!(why["kind"], "setup", "{why}");
    assert!(
        why["message"]
            .as_str()
            .is_some_and(|m| m.starts_with("no free kidnap target 40 m away")),
        "{why}"
    );
    assert!(
        results.join("index.html").is_file(),
        "the report is still written"
    );
    let out = locbench(
        &["run", "--quiet", "--allow-sim-failures", "--out"],
        &[&d.join("again"), &file],
    );
    assert_eq!(out.status.code(), Some(0), "{out:?}");
}
