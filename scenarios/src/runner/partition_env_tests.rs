//! Each scheduler's variables mapped to `hash:M/N`, and the refusals.

use super::*;

fn env(vars: &[(&str, &str)]) -> BTreeMap<String, String> {
    vars.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn resolve(vars: &[(&str, &str)], count: Option<u32>) -> Result<String, PartitionEnvError> {
    from_env(&env(vars), count).map(|(p, _)| p.to_string())
}

fn err(vars: &[(&str, &str)], count: Option<u32>) -> String {
    from_env(&env(vars), count).unwrap_err().to_string()
}

#[test]
fn slurm_reads_the_index_relative_to_min() {
    // --array=1-4: the first task is part 1, the last part 4.
    let one = |id: &str| {
        resolve(
            &[
                ("SLURM_ARRAY_TASK_ID", id),
                ("SLURM_ARRAY_TASK_MIN", "1"),
                ("SLURM_ARRAY_TASK_MAX", "4"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            None,
        )
    };
    assert_eq!(one("1").unwrap(), "hash:1/4");
    assert_eq!(one("4").unwrap(), "hash:4/4");
    // --array=0-3: the same four parts.
    let zero = |id: &str| {
        resolve(
            &[
                ("SLURM_ARRAY_TASK_ID", id),
                ("SLURM_ARRAY_TASK_MIN", "0"),
                ("SLURM_ARRAY_TASK_MAX", "3"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            None,
        )
    };
    assert_eq!(zero("0").unwrap(), "hash:1/4");
    assert_eq!(zero("3").unwrap(), "hash:4/4");
    // The count from MAX - MIN + 1 when COUNT is absent; a step of 2 (--array=1-7:2).
    assert_eq!(
        resolve(
            &[
                ("SLURM_ARRAY_TASK_ID", "7"),
                ("SLURM_ARRAY_TASK_MIN", "3"),
                ("SLURM_ARRAY_TASK_MAX", "8"),
            ],
            None
        )
        .unwrap(),
        "hash:5/6"
    );
    assert_eq!(
        resolve(
            &[
                ("SLURM_ARRAY_TASK_ID", "5"),
                ("SLURM_ARRAY_TASK_MIN", "1"),
                ("SLURM_ARRAY_TASK_MAX", "7"),
                ("SLURM_ARRAY_TASK_STEP", "2"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            None
        )
        .unwrap(),
        "hash:3/4"
    );
}

#[test]
fn slurm_records_the_variables_it_read() {
    let vars = [
        ("SLURM_ARRAY_TASK_ID", "2"),
        ("SLURM_ARRAY_TASK_MIN", "1"),
        ("SLURM_ARRAY_TASK_COUNT", "3"),
        ("SLURM_JOB_ID", "77"),
    ];
    let (p, source) = from_env(&env(&vars), None).unwrap();
    assert_eq!(p, Partition { index: 2, count: 3 });
    assert_eq!(source.scheme, "slurm");
    assert_eq!(
        source.variables,
        env(&vars[..3]),
        "the three it read, not SLURM_JOB_ID"
    );
}

#[test]
fn slurm_refusals_name_the_variable_and_value() {
    let e = err(
        &[
            ("SLURM_ARRAY_TASK_ID", "5"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ],
        None,
    );
    assert!(
        e.contains("SLURM_ARRAY_TASK_ID=5 is out of range for 4 parts (1..=4)"),
        "{e}"
    );
    let e = err(&[("SLURM_ARRAY_TASK_ID", "1")], None);
    assert!(e.contains("SLURM_ARRAY_TASK_MIN is not set"), "{e}");
    let e = err(
        &[("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_MIN", "1")],
        None,
    );
    assert!(e.contains("SLURM_ARRAY_TASK_COUNT"), "{e}");
    assert!(e.contains("--partition-count"), "{e}");
    // --array=1,2,9: three tasks spread over 1..9.
    let e = err(
        &[
            ("SLURM_ARRAY_TASK_ID", "9"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_MAX", "9"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ],
        None,
    );
    assert!(e.contains("SLURM_ARRAY_TASK_COUNT=3"), "{e}");
    assert!(e.contains("spans 9"), "{e}");
    let e = err(
        &[("SLURM_ARRAY_TASK_ID", "x1"), ("SLURM_ARRAY_TASK_MIN", "1")],
        None,
    );
    assert!(
        e.contains("SLURM_ARRAY_TASK_ID=\"x1\" is not a non-negative integer"),
        "{e}"
    );
    let e = err(
        &[
            ("SLURM_ARRAY_TASK_ID", "2"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ],
        Some(3),
    );
    assert!(
        e.contains("SLURM_ARRAY_TASK_COUNT=4 but --partition-count 3"),
        "{e}"
    );
}

#[test]
fn kubernetes_is_zero_based_and_needs_the_count() {
    let k = |i: &str, n| resolve(&[("JOB_COMPLETION_INDEX", i)], n);
    assert_eq!(k("0", Some(3)).unwrap(), "hash:1/3");
    assert_eq!(k("2", Some(3)).unwrap(), "hash:3/3");
    let e = k("3", Some(3)).unwrap_err().to_string();
    assert!(
        e.contains("JOB_COMPLETION_INDEX=3 is out of range for 3 parts (0..=2)"),
        "{e}"
    );
    let e = k("0", None).unwrap_err().to_string();
    assert!(e.contains("JOB_COMPLETION_INDEX"), "{e}");
    assert!(e.contains("--partition-count N"), "{e}");
    let e = k("0", Some(0)).unwrap_err().to_string();
    assert!(e.contains("--partition-count=0"), "{e}");
    let (_, source) = from_env(&env(&[("JOB_COMPLETION_INDEX", "1")]), Some(2)).unwrap();
    assert_eq!(source.scheme, "kubernetes");
    assert_eq!(
        source.variables,
        env(&[("JOB_COMPLETION_INDEX", "1"), ("--partition-count", "2")])
    );
}

#[test]
fn aws_batch_is_zero_based_with_its_size_or_the_count() {
    let a = |vars: &[(&str, &str)], n| resolve(vars, n);
    assert_eq!(
        a(&[("AWS_BATCH_JOB_ARRAY_INDEX", "1")], Some(2)).unwrap(),
        "hash:2/2"
    );
    assert_eq!(
        a(
            &[
                ("AWS_BATCH_JOB_ARRAY_INDEX", "0"),
                ("AWS_BATCH_JOB_ARRAY_SIZE", "5")
            ],
            None
        )
        .unwrap(),
        "hash:1/5"
    );
    let e = err(&[("AWS_BATCH_JOB_ARRAY_INDEX", "0")], None);
    assert!(e.contains("AWS_BATCH_JOB_ARRAY_SIZE is absent"), "{e}");
    let e = err(&[("AWS_BATCH_JOB_ARRAY_INDEX", "4")], Some(4));
    assert!(
        e.contains("AWS_BATCH_JOB_ARRAY_INDEX=4 is out of range for 4 parts (0..=3)"),
        "{e}"
    );
}

#[test]
fn gitlab_is_one_based() {
    let g = |i: &str, t: &str| resolve(&[("CI_NODE_INDEX", i), ("CI_NODE_TOTAL", t)], None);
    assert_eq!(g("1", "2").unwrap(), "hash:1/2");
    assert_eq!(g("2", "2").unwrap(), "hash:2/2");
    for bad in ["0", "3"] {
        let e = g(bad, "2").unwrap_err().to_string();
        assert!(
            e.contains(&format!(
                "CI_NODE_INDEX={bad} is out of range for 2 parts (1..=2)"
            )),
            "{e}"
        );
    }
    let e = err(&[("CI_NODE_INDEX", "1")], None);
    assert!(e.contains("CI_NODE_TOTAL is not set"), "{e}");
    let e = err(&[("CI_NODE_INDEX", "1"), ("CI_NODE_TOTAL", "0")], None);
    assert!(e.contains("CI_NODE_TOTAL=0"), "{e}");
}

#[test]
fn no_scheduler_or_two_are_refused() {
    // CI_NODE_TOTAL alone is what every GitLab job has: not a parallel job.
    let e = err(&[("CI_NODE_TOTAL", "1"), ("HOME", "/root")], None);
    assert!(e.contains("no scheduler's array index is set"), "{e}");
    let e = err(
        &[
            ("SLURM_ARRAY_TASK_ID", "1"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("CI_NODE_INDEX", "2"),
        ],
        None,
    );
    assert!(
        e.contains("both SLURM_ARRAY_TASK_ID=1 and CI_NODE_INDEX=2 are set"),
        "{e}"
    );
}
