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

/// A file longer than this many lines (its test module aside) is split by concept.
const MAX_FILE_LINES: usize = 400;
/// A function longer than this many lines is split into named steps.
const MAX_FN_LINES: usize = 80;

/// Product files over [`MAX_FILE_LINES`] not yet split, with their length when they were
/// listed. The list only shrinks: a listed file may not grow, and one that fits is refused
/// here until its entry goes.
const LARGE_FILES: &[(&str, usize)] = &[];

/// Functions over [`MAX_FN_LINES`] not yet split: (file, function, length when listed). The
/// same ratchet as [`LARGE_FILES`].
const LONG_FUNCTIONS: &[(&str, &str, usize)] = &[
    // Numeric kernels: one loop nest each over the grid or the particle set.
    ("localizers/src/grid/initial.rs", "set_gaussian", 81),
    ("localizers/src/grid/belief.rs", "correct", 113),
    ("localizers/src/grid/estimate.rs", "dominant_mode", 97),
    ("localizers/src/grid/motion.rs", "predict", 135),
    ("localizers/src/pf/cluster.rs", "dominant_cluster", 104),
];

/// The product source files: every crate's `src/` (not its tests, benches or examples), and
/// the CLI's.
fn product_files() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in [
        "src",
        "localizers/src",
        "world/src",
        "robots/src",
        "scenarios/src",
    ] {
        out.extend(
            rust_files(&root().join(dir))
                .into_iter()
                .filter(|f| !is_test_file(f)),
        );
    }
    out
}

/// A file that holds only a test module (`tests.rs`, `*_tests.rs`).
fn is_test_file(f: &Path) -> bool {
    let name = f.file_name().unwrap().to_string_lossy();
    name == "tests.rs" || name.ends_with("_tests.rs")
}

/// The lines of a file before its `#[cfg(test)]` module.
fn product_lines(text: &str) -> Vec<&str> {
    let lines: Vec<&str> = text.lines().collect();
    let end = lines
        .windows(2)
        .position(|w| w[0].trim() == "#[cfg(test)]" && w[1].trim_start().starts_with("mod "))
        .unwrap_or(lines.len());
    lines[..end].to_vec()
}

/// The name of the function a line declares, if it does.
fn declared_fn(line: &str) -> Option<&str> {
    let mut rest = code(line).trim_start();
    for q in [
        "pub(crate) ",
        "pub(super) ",
        "pub ",
        "const ",
        "unsafe ",
        "async ",
    ] {
        rest = rest.strip_prefix(q).unwrap_or(rest);
    }
    let rest = rest.strip_prefix("fn ")?;
    let end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))?;
    Some(&rest[..end])
}

/// `(name, first line, length in lines)` of every function with a body: from its `fn` line
/// to its closing brace. Braces are counted on code without comments; the format strings of
/// this tree balance theirs.
fn functions(lines: &[&str]) -> Vec<(String, usize, usize)> {
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(name) = declared_fn(line) else {
            continue;
        };
        let (mut depth, mut opened) = (0i64, false);
        for (j, l) in lines.iter().enumerate().skip(i) {
            for c in code(l).chars() {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    ';' if !opened && depth == 0 => break,
                    _ => {}
                }
            }
            if !opened && code(l).trim_end().ends_with(';') {
                break; // a declaration without a body (a trait's)
            }
            if opened && depth <= 0 {
                out.push((name.to_string(), i + 1, j - i + 1));
                break;
            }
        }
    }
    out
}

fn relative(f: &Path) -> String {
    f.strip_prefix(root()).unwrap().display().to_string()
}

/// Guards the size limits: before they were checked, files grew past 500 lines and
/// `simulate` to 294 lines doing a dozen jobs. New code must fit; the listed exceptions may
/// not grow and leave the list when split.
#[test]
fn files_and_functions_stay_small() {
    let mut bad = Vec::new();
    let mut seen_files = Vec::new();
    let mut seen_fns = Vec::new();
    for f in product_files() {
        let text = std::fs::read_to_string(&f).unwrap();
        let lines = product_lines(&text);
        let rel = relative(&f);
        let known = LARGE_FILES.iter().find(|(p, _)| *p == rel);
        match known {
            Some(&(_, was)) if lines.len() > was => bad.push(format!(
                "{rel}: {} lines, more than the {was} it was listed with",
                lines.len()
            )),
            Some(_) if lines.len() <= MAX_FILE_LINES => bad.push(format!(
                "{rel}: {} lines now fits; remove it from LARGE_FILES",
                lines.len()
            )),
            None if lines.len() > MAX_FILE_LINES => bad.push(format!(
                "{rel}: {} lines (limit {MAX_FILE_LINES}): split it by concept",
                lines.len()
            )),
            _ => {}
        }
        if known.is_some() {
            seen_files.push(rel.clone());
        }
        for (name, at, len) in functions(&lines) {
            let known = LONG_FUNCTIONS
                .iter()
                .find(|(p, n, _)| *p == rel && *n == name);
            match known {
                Some(&(_, _, was)) if len > was => bad.push(format!(
                    "{rel}:{at}: fn {name}: {len} lines, more than the {was} it was listed with"
                )),
                Some(_) if len <= MAX_FN_LINES => bad.push(format!(
                    "{rel}:{at}: fn {name}: {len} lines now fits; remove it from LONG_FUNCTIONS"
                )),
                None if len > MAX_FN_LINES => bad.push(format!(
                    "{rel}:{at}: fn {name}: {len} lines (limit {MAX_FN_LINES}): split it into \
                     named steps"
                )),
                _ => {}
            }
            if known.is_some() {
                seen_fns.push((rel.clone(), name));
            }
        }
    }
    for (p, _) in LARGE_FILES {
        if !seen_files.iter().any(|s| s == p) {
            bad.push(format!(
                "LARGE_FILES names {p}, which is gone: remove the entry"
            ));
        }
    }
    for (p, n, _) in LONG_FUNCTIONS {
        if !seen_fns.iter().any(|(sp, sn)| sp == p && sn == n) {
            bad.push(format!("LONG_FUNCTIONS names {p}: fn {n}, which is gone"));
        }
    }
    assert_none("size limits", bad);
}

/// The function counter itself, on a known text: a trait declaration has no body, a body's
/// format-string braces balance, and the length runs from `fn` to the closing brace.
#[test]
fn the_function_counter_counts_what_it_should() {
    let text = "trait T {\n    fn decl(&self);\n}\nfn f() {\n    let s = format!(\"{x}\");\n    if a {\n        b();\n    }\n}\n";
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(functions(&lines), vec![("f".to_string(), 4, 6)]);
    let with_tests = "fn a() {}\n#[cfg(test)]\nmod tests {\n    fn b() {}\n}\n";
    assert_eq!(product_lines(with_tests).len(), 1);
}
