//! Finding and checking the parts of a partitioned run.

use super::*;
use crate::results::RunResult;
use crate::scoring::StepRecord;
use localizers::Pose2;

fn run(trial: u32) -> RunResult {
    let steps: Vec<StepRecord> = (0..10)
        .map(|i| StepRecord::without_estimate(i as f64 * 0.1, Pose2::new(0.0, 0.0, 0.0)))
        .collect();
    RunResult::tracking_for_test(trial, &steps)
}

/// Part `m` of `n` holding trial `m` (so the parts hold distinct runs).
fn part(m: u32, n: u32) -> Part {
    let partition = Some(format!("hash:{m}/{n}"));
    Part {
        dir: PathBuf::from(format!("parts/p{m}")),
        meta: Meta {
            schema_version: 1,
            locbench_version: "0.1.0".into(),
            master_seed: 7,
            git_revision: "abc".into(),
            partition: partition.clone(),
            partition_source: None,
            config_fingerprint: "f00d".into(),
            merged_from_parts: None,
        },
        summary: Summary::from_runs(vec![run(m)], 7, "abc".into(), partition),
    }
}

fn parts(n: u32) -> Vec<Part> {
    (1..=n).map(|m| part(m, n)).collect()
}

fn refusal(ps: &[Part], allow_mixed: bool) -> String {
    merge_parts(ps, allow_mixed).unwrap_err().to_string()
}

#[test]
fn complete_parts_merge_into_one_summary_and_meta() {
    let (summary, meta) = merge_parts(&parts(3), false).unwrap();
    let trials: Vec<u32> = summary.runs.iter().map(|r| r.key.trial).collect();
    assert_eq!(trials, [1, 2, 3]);
    assert_eq!(summary.partition, None);
    assert_eq!(meta.merged_from_parts, Some(3));
    assert_eq!(meta.partition, None);
    assert_eq!(meta.config_fingerprint, "f00d");
    assert_eq!(meta.git_revision, "abc");
}

#[test]
fn missing_and_duplicate_parts_are_named() {
    let mut ps = parts(4);
    ps.remove(2);
    ps.remove(0);
    assert_eq!(refusal(&ps, false), "missing parts 1, 3 of 4 (given: 2, 4)");
    let mut ps = parts(2);
    ps.push(part(2, 2));
    ps[2].dir = PathBuf::from("again/p2");
    assert_eq!(
        refusal(&ps, false),
        "part 2 of 2 given twice: parts/p2 and again/p2"
    );
    let mut ps = parts(2);
    ps[1] = part(2, 3);
    assert_eq!(
        refusal(&ps, false),
        "parts/p2 has the part count 3 (hash:2/3), but parts/p1 has 2 (hash:1/2)"
    );
}

#[test]
fn mismatches_name_the_part_and_both_values() {
    let mut ps = parts(2);
    ps[1].meta.config_fingerprint = "beef".into();
    let e = refusal(&ps, false);
    assert!(
        e.starts_with("parts/p2 has config fingerprint beef, but parts/p1 has f00d"),
        "{e}"
    );
    let mut ps = parts(2);
    ps[1].meta.locbench_version = "0.2.0".into();
    assert_eq!(
        refusal(&ps, false),
        "parts/p2 has locbench version 0.2.0, but parts/p1 has 0.1.0"
    );
    let mut ps = parts(2);
    ps[0].meta.master_seed = 8;
    assert_eq!(
        refusal(&ps, false),
        "parts/p2 has master seed 7, but parts/p1 has 8"
    );
}

#[test]
fn mixed_revisions_need_allow_mixed() {
    let mut ps = parts(2);
    ps[1].meta.git_revision = "def".into();
    ps[1].summary.git_revision = "def".into();
    let e = refusal(&ps, false);
    assert!(
        e.contains("parts/p2 has git revision def, but parts/p1 has abc"),
        "{e}"
    );
    assert!(e.contains("--allow-mixed"), "{e}");
    let (summary, meta) = merge_parts(&ps, true).unwrap();
    assert_eq!(summary.git_revision, "mixed");
    assert_eq!(meta.git_revision, "mixed");
}

#[test]
fn unfinished_or_foreign_directories_are_refused() {
    let mut ps = parts(2);
    ps[1].summary.interrupted = true;
    assert!(refusal(&ps, false).starts_with("parts/p2: this part was interrupted"));
    let mut ps = parts(2);
    ps[0].meta.partition = None;
    assert!(refusal(&ps, false).starts_with("parts/p1: not a part"));
    let mut ps = parts(2);
    ps[0].meta.config_fingerprint.clear();
    assert!(refusal(&ps, false).contains("no config_fingerprint"));
    let mut ps = parts(2);
    ps[0].summary.partition = Some("hash:2/2".into());
    assert!(refusal(&ps, false).contains("summary.json says Some(\"hash:2/2\")"));
}

#[test]
fn finds_parts_in_a_directory_and_refuses_out_inside_one() {
    let root = std::env::temp_dir().join(format!("locbench-parts-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    for name in ["b", "a"] {
        std::fs::create_dir_all(root.join("job").join(name)).unwrap();
        std::fs::write(root.join("job").join(name).join("meta.json"), "{}").unwrap();
    }
    std::fs::create_dir_all(root.join("job/not_a_part")).unwrap();
    std::fs::create_dir_all(root.join("empty")).unwrap();
    let job = root.join("job");
    let found = find_parts(std::slice::from_ref(&job)).unwrap();
    assert_eq!(found, [job.join("a"), job.join("b")], "sorted, parts only");
    // A part named directly, and through its summary.json.
    let direct = find_parts(&[job.join("b"), job.join("a/summary.json")]);
    assert!(
        direct.is_err(),
        "a/summary.json does not exist, so `a/summary.json` is no file"
    );
    std::fs::write(job.join("a/summary.json"), "{}").unwrap();
    let direct = find_parts(&[job.join("b"), job.join("a/summary.json")]).unwrap();
    assert_eq!(direct, [job.join("b"), job.join("a")]);
    let e = find_parts(&[root.join("empty")]).unwrap_err().to_string();
    assert!(e.contains("not a part, nor a directory of parts"), "{e}");
    // --out checks: inside a part, equal to one, equal to the directory of parts.
    let inputs = [job.clone()];
    let e = check_out(&job.join("a/merged"), &inputs, &found).unwrap_err();
    assert!(e.to_string().contains("is inside"), "{e}");
    let e = check_out(&job.join("b/."), &inputs, &found).unwrap_err();
    assert!(e.to_string().contains("is the same as"), "{e}");
    assert!(check_out(&job, &inputs, &found).is_err());
    check_out(&root.join("merged"), &inputs, &found).unwrap();
    check_out(&job.join("ab"), &inputs, &found).unwrap();
    std::fs::remove_dir_all(&root).unwrap();
}
