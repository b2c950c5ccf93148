//! `--partition env` through the `locbench` binary: each scheduler's array variables (Slurm,
//! Kubernetes Indexed Job, AWS Batch, GitLab `parallel:`) run two parts, `locbench merge`
//! joins them, and the merge equals the unpartitioned run up to timing. Bad variables and bad
//! merges are refused with the variable or part named, and leave nothing behind.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use scenarios::report::Summary;
use scenarios::results::Meta;
use scenarios::runner::SCHEDULER_VARIABLES;

/// Six short trials (so a hash split of two parts gives each part some), one localizer.
const SCENARIO: &str = r#"
name: env_short
trials: 6
duration_s: 3
lidar: {noise: {sigma_hit: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75]]
  max_speed_mps: 0.5
task: {type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}
localizers:
  - {name: mcl, spec: {type: mcl, max_particles: 200}}
"#;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-env-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary with exactly the scheduler variables `vars` (the machine's own, if any,
/// removed so a CI job's `CI_NODE_INDEX` cannot leak in).
fn locbench(args: &[&str], vars: &[(&str, String)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_locbench"));
    for v in SCHEDULER_VARIABLES {
        cmd.env_remove(v);
    }
    cmd.args(args)
        .envs(vars.iter().map(|(k, v)| (*k, v.as_str())));
    cmd.output().expect("runs the binary")
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn summary(dir: &Path) -> Summary {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    Summary::from_json(&text, "summary.json").unwrap()
}

fn meta(dir: &Path) -> Meta {
    serde_json::from_str(&std::fs::read_to_string(dir.join("meta.json")).unwrap()).unwrap()
}

fn run_part(file: &Path, out: &Path, vars: &[(&str, String)], count: Option<u32>) -> Output {
    let count = count.map(|n| n.to_string());
    let mut args = vec![
        "run",
        "-q",
        "-j",
        "1",
        "--no-series",
        "--seed",
        "3",
        "--partition",
        "env",
        "--out",
        out.to_str().unwrap(),
        file.to_str().unwrap(),
    ];
    if let Some(n) = &count {
        args.extend(["--partition-count", n.as_str()]);
    }
    locbench(&args, vars)
}

/// The variables of part `m` (1-based) of 2 for each scheduler, and whether it needs
/// `--partition-count`.
fn scheduler_vars(scheme: &str, m: u32) -> (Vec<(&'static str, String)>, Option<u32>) {
    let s = |v: u32| v.to_string();
    match scheme {
        // --array=0-1: Slurm numbers from MIN.
        "slurm" => (
            vec![
                ("SLURM_ARRAY_TASK_ID", s(m - 1)),
                ("SLURM_ARRAY_TASK_MIN", s(0)),
                ("SLURM_ARRAY_TASK_MAX", s(1)),
                ("SLURM_ARRAY_TASK_COUNT", s(2)),
            ],
            None,
        ),
        "kubernetes" => (vec![("JOB_COMPLETION_INDEX", s(m - 1))], Some(2)),
        "aws_batch" => (vec![("AWS_BATCH_JOB_ARRAY_INDEX", s(m - 1))], Some(2)),
        _ => (vec![("CI_NODE_INDEX", s(m)), ("CI_NODE_TOTAL", s(2))], None),
    }
}

#[test]
fn every_scheduler_runs_two_parts_that_merge_into_the_whole_run() {
    let dir = tmp("schedulers");
    let file = dir.join("env_short.yaml");
    std::fs::write(&file, SCENARIO).unwrap();
    let whole_dir = dir.join("whole");
    ok(&locbench(
        &[
            "run",
            "-q",
            "-j",
            "1",
            "--no-series",
            "--seed",
            "3",
            "--out",
            whole_dir.to_str().unwrap(),
            file.to_str().unwrap(),
        ],
        &[],
    ));
    let whole = summary(&whole_dir);
    assert_eq!(whole.runs.len(), 6);
    let fingerprint = meta(&whole_dir).config_fingerprint;
    let mut first_parts: Option<Vec<Summary>> = None;
    for scheme in ["slurm", "kubernetes", "aws_batch", "gitlab"] {
        let job = dir.join(scheme);
        let mut parts = Vec::new();
        for m in 1..=2 {
            let (vars, count) = scheduler_vars(scheme, m);
            let out = job.join(format!("part{m}"));
            ok(&run_part(&file, &out, &vars, count));
            let mt = meta(&out);
            assert_eq!(
                mt.partition.as_deref(),
                Some(format!("hash:{m}/2").as_str())
            );
            let source = mt.partition_source.expect("source recorded");
            assert_eq!(source.scheme, scheme);
            for (k, v) in &vars {
                assert_eq!(source.variables.get(*k), Some(v), "{scheme}: {k}");
            }
            assert_eq!(
                mt.config_fingerprint, fingerprint,
                "{scheme}: one job, one fingerprint"
            );
            parts.push(summary(&out));
        }
        assert!(
            parts.iter().all(|p| !p.runs.is_empty()),
            "both parts hold runs: {:?}",
            parts.iter().map(|p| p.runs.len()).collect::<Vec<_>>()
        );
        // Every scheduler's part m is the same share of the runs.
        let views: Vec<Summary> = parts.iter().map(Summary::without_timing).collect();
        match &first_parts {
            None => first_parts = Some(views),
            Some(first) => assert_eq!(first, &views, "{scheme}"),
        }
        // Merged from the directory holding the parts.
        let merged = dir.join(format!("{scheme}-merged"));
        ok(&locbench(
            &[
                "merge",
                "--out",
                merged.to_str().unwrap(),
                job.to_str().unwrap(),
            ],
            &[],
        ));
        assert_eq!(
            summary(&merged).without_timing(),
            whole.without_timing(),
            "{scheme}"
        );
        let mm = meta(&merged);
        assert_eq!(mm.merged_from_parts, Some(2));
        assert_eq!(mm.partition, None);
        assert_eq!(mm.config_fingerprint, fingerprint);
        assert!(merged.join("runs/env_short/0/mcl/result.json").is_file());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Variables and their values.
type Vars<'a> = &'a [(&'a str, &'a str)];

#[test]
fn bad_scheduler_variables_are_refused_and_write_nothing() {
    let dir = tmp("refused");
    let file = dir.join("env_short.yaml");
    std::fs::write(&file, SCENARIO).unwrap();
    let out = dir.join("out");
    let cases: [(Vars, Option<u32>, &str); 5] = [
        (
            &[("SLURM_ARRAY_TASK_ID", "1"), ("CI_NODE_INDEX", "1")],
            None,
            "both SLURM_ARRAY_TASK_ID=1 and CI_NODE_INDEX=1 are set",
        ),
        (
            &[("JOB_COMPLETION_INDEX", "2")],
            Some(2),
            "JOB_COMPLETION_INDEX=2 is out of range for 2 parts (0..=1)",
        ),
        (
            &[("JOB_COMPLETION_INDEX", "0")],
            None,
            "pass --partition-count N",
        ),
        (
            &[("CI_NODE_INDEX", "one"), ("CI_NODE_TOTAL", "2")],
            None,
            "CI_NODE_INDEX=\"one\" is not a non-negative integer",
        ),
        (&[], None, "no scheduler's array index is set"),
    ];
    for (vars, count, expected) in cases {
        let vars: Vec<(&str, String)> = vars.iter().map(|(k, v)| (*k, v.to_string())).collect();
        let o = run_part(&file, &out, &vars, count);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{expected}: {err}");
        assert!(err.contains(expected), "{expected}: {err}");
        assert!(!out.exists(), "{expected}: nothing written");
    }
    let o = locbench(
        &[
            "run",
            "-q",
            "--partition",
            "hash:1/2",
            "--partition-count",
            "2",
            file.to_str().unwrap(),
        ],
        &[],
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("only goes with --partition env"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn merge_refuses_incomplete_or_foreign_parts_and_writes_nothing() {
    let dir = tmp("merge");
    let file = dir.join("env_short.yaml");
    std::fs::write(&file, SCENARIO).unwrap();
    let part = |m: u32, n: u32, seed: &str| {
        let out = dir.join(format!("s{seed}-p{m}of{n}"));
        let p = format!("hash:{m}/{n}");
        ok(&locbench(
            &[
                "run",
                "-q",
                "-j",
                "1",
                "--no-series",
                "--seed",
                seed,
                "--partition",
                &p,
                "--out",
                out.to_str().unwrap(),
                file.to_str().unwrap(),
            ],
            &[],
        ));
        out
    };
    let (p1, p2, p2_other_seed, p3of3) = (
        part(1, 2, "3"),
        part(2, 2, "3"),
        part(2, 2, "4"),
        part(3, 3, "3"),
    );
    let merged = dir.join("merged");
    let merge = |parts: &[&PathBuf], out: &Path| {
        let mut args = vec!["merge", "--out", out.to_str().unwrap()];
        args.extend(parts.iter().map(|p| p.to_str().unwrap()));
        let o = locbench(&args, &[]);
        assert_eq!(o.status.code(), Some(2));
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let e = merge(&[&p1], &merged);
    assert!(e.contains("missing part 2 of 2 (given: 1)"), "{e}");
    let e = merge(&[&p1, &p2_other_seed], &merged);
    assert!(
        e.contains(&format!(
            "{} has master seed 4, but {} has 3",
            p2_other_seed.display(),
            p1.display()
        )),
        "{e}"
    );
    let e = merge(&[&p1, &p2, &p3of3], &merged);
    assert!(e.contains("has the part count 3 (hash:3/3), but"), "{e}");
    assert!(!merged.exists(), "a refused merge writes nothing");
    let e = merge(&[&p1, &p2], &p1.join("all"));
    assert!(e.contains("is inside"), "{e}");
    assert!(!p1.join("all").exists());
    // Summary of p1 untouched by all this: still its own part.
    assert_eq!(summary(&p1).partition.as_deref(), Some("hash:1/2"));
    std::fs::remove_dir_all(&dir).unwrap();
}
