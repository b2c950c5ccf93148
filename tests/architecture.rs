//! The architecture, checked: which module may import which, and how large a file or a
//! function may grow. These rules are what keep the scores honest (a localizer never sees the
//! simulator; only one file converts between the two) and the house easy to change (the
//! runner only runs, reporters only consume, results need neither). A rule broken here names
//! the file and the line.
//!
//! The source is read as text: comments are dropped before matching, so a doc link may name
//! any module.

use std::path::{Path, PathBuf};

/// The workspace root.
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The code of a line without its `//` comment (a `//` inside a string literal is rare
/// enough in this tree to be ignored).
fn code(line: &str) -> &str {
    line.find("//").map_or(line, |i| &line[..i])
}

/// `(file, line number, line)` of every code line under `dir` (relative to the root) that
/// contains one of `needles`.
fn mentions(dir: &str, needles: &[&str]) -> Vec<String> {
    let mut found = Vec::new();
    for f in rust_files(&root().join(dir)) {
        let text = std::fs::read_to_string(&f).unwrap();
        for (i, line) in text.lines().enumerate() {
            let c = code(line);
            if let Some(n) = needles.iter().find(|n| c.contains(**n)) {
                let rel = f.strip_prefix(root()).unwrap().display().to_string();
                found.push(format!("{rel}:{}: names `{n}`: {}", i + 1, line.trim()));
            }
        }
    }
    found
}

fn assert_none(what: &str, found: Vec<String>) {
    assert!(found.is_empty(), "{what}:\n{}", found.join("\n"));
}

/// Guards the runner / reporter split: before, the runner wrote every file itself and the
/// runner and report modules imported each other.
#[test]
fn the_runner_and_the_reporters_do_not_import_each_other() {
    assert_none(
        "the runner names a reporter",
        mentions("scenarios/src/runner", &["crate::report", "crate::visual"]),
    );
    assert_none(
        "a reporter names the runner",
        mentions("scenarios/src/report", &["crate::runner"]),
    );
}

/// Guards the results types' independence: a tool reading results must not need the
/// simulator. Before, `RunResult` lived in the runner and `Summary` in the reports.
#[test]
fn results_need_neither_the_runner_nor_the_world() {
    assert_none(
        "results/ depends on more than scoring and seeds",
        mentions(
            "scenarios/src/results",
            &[
                "world::",
                "robots::",
                "rapier",
                "parry",
                "crate::runner",
                "crate::spec",
                "crate::report",
                "crate::visual",
                "crate::events",
                "crate::log",
                "crate::bridge",
            ],
        ),
    );
    assert_none(
        "scoring depends on the simulator or the harness",
        mentions(
            "scenarios/src/scoring",
            &[
                "world::",
                "robots::",
                "crate::runner",
                "crate::spec",
                "crate::report",
            ],
        ),
    );
}

/// Guards the honesty boundary: the localizers crate names no simulator type, and its manifest
/// depends on no crate of ours.
#[test]
fn localizers_see_no_simulator() {
    assert_none(
        "a localizer names the simulator",
        mentions(
            "localizers/src",
            &["world::", "robots::", "scenarios::", "rapier", "parry"],
        ),
    );
    let manifest = std::fs::read_to_string(root().join("localizers/Cargo.toml")).unwrap();
    for ours in ["world", "robots", "scenarios", "rapier2d", "parry2d"] {
        assert!(
            !manifest
                .lines()
                .any(|l| l.trim_start().starts_with(&format!("{ours}."))
                    || l.trim_start().starts_with(&format!("{ours} "))),
            "localizers/Cargo.toml depends on {ours}"
        );
    }
}

/// Guards the one bridge: outside `bridge.rs` no file of the harness converts between
/// simulator and localizer types (it names both crates). The scenario format (`spec/`) names
/// the localizers' configuration beside the world's, but converts no data. Before, the
/// conversions were spread over the simulation loop and `prepare`.
#[test]
fn only_the_bridge_names_both_the_simulator_and_the_localizers() {
    let mut both = Vec::new();
    for f in rust_files(&root().join("scenarios/src")) {
        let rel = f.strip_prefix(root().join("scenarios/src")).unwrap();
        if rel == Path::new("bridge.rs") || rel.starts_with("spec") {
            continue;
        }
        let text = std::fs::read_to_string(&f).unwrap();
        let names = |n: &str| text.lines().any(|l| code(l).contains(n));
        if names("localizers::") && (names("world::") || names("robots::")) {
            both.push(rel.display().to_string());
        }
    }
    assert_none("files naming both localizers:: and world::/robots::", both);
}
