//! The crate's stages depend one way only: physics knows nothing of the LiDAR, the people,
//! navigation or the facade; the LiDAR nothing of the people, navigation or the facade;
//! navigation nothing of the people, the physics, the LiDAR or the facade; the people
//! nothing of the facade. Checked on the source text, test code included, so a cycle cannot
//! creep back in through a convenience import.

use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`.
fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The identifiers of a line of code.
fn words(code: &str) -> impl Iterator<Item = &str> {
    code.split(|c: char| !c.is_alphanumeric() && c != '_')
        .filter(|w| !w.is_empty())
}

/// The identifier `code` starts with (empty when it starts with something else).
fn first_word(code: &str) -> &str {
    let end = code
        .find(|c: char| !c.is_alphanumeric() && c != '_')
        .unwrap_or(code.len());
    &code[..end]
}

/// The lines of the module `module` (a folder of `src/`) that name one of `forbidden`'s
/// modules, through a `crate::` path or in a `use` line.
fn offending(module: &str, forbidden: &[&str]) -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src")
        .join(module);
    let files = sources(&dir);
    assert!(!files.is_empty(), "no sources under {}", dir.display());
    let mut bad = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (i, line) in text.lines().enumerate() {
            let code = line.trim_start();
            if code.starts_with("//") {
                continue;
            }
            let is_use = code.starts_with("use ") || code.starts_with("pub use ");
            let hit = forbidden.iter().any(|m| {
                code.match_indices("crate::")
                    .any(|(at, _)| first_word(&code[at + "crate::".len()..]) == *m)
                    || (is_use && words(code).any(|w| w == *m))
            });
            if hit {
                bad.push(format!("{}:{}: {line}", f.display(), i + 1));
            }
        }
    }
    bad
}

#[test]
fn physics_imports_no_lidar_people_nav_or_facade() {
    let bad = offending("physics", &["lidar", "people", "nav", "facade", "World"]);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn lidar_imports_no_people_nav_or_facade() {
    let bad = offending("lidar", &["people", "nav", "facade", "World"]);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn nav_imports_no_people_physics_lidar_or_facade() {
    let bad = offending("nav", &["people", "physics", "lidar", "facade", "World"]);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn people_import_no_facade() {
    let bad = offending("people", &["facade", "World"]);
    assert!(bad.is_empty(), "{bad:#?}");
}
