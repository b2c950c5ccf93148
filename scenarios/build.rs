//! Records the git revision this crate is built from as `LOCBENCH_GIT_REVISION` (with
//! `-dirty` when tracked files differ from it), so a results directory says which code
//! produced it wherever the binary runs, not which repository the current directory is in.

use std::path::{Path, PathBuf};
use std::process::Command;

fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .args(args)
        .current_dir(dir)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let crate_dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default());
    let rev = git(&crate_dir, &["rev-parse", "HEAD"]).filter(|s| !s.is_empty());
    let dirty = git(
        &crate_dir,
        &["status", "--porcelain", "--untracked-files=no"],
    )
    .is_some_and(|s| !s.is_empty());
    let value = match rev {
        Some(r) if dirty => format!("{r}-dirty"),
        Some(r) => r,
        None => "unknown".to_string(),
    };
    println!("cargo:rustc-env=LOCBENCH_GIT_REVISION={value}");
    // Run again when HEAD moves (a commit, a checkout) or a source file of the workspace
    // changes (the dirty flag); never on target/, which every build touches.
    if let Some(git_dir) = git(&crate_dir, &["rev-parse", "--absolute-git-dir"]) {
        let gd = PathBuf::from(git_dir);
        println!("cargo:rerun-if-changed={}", gd.join("HEAD").display());
        println!("cargo:rerun-if-changed={}", gd.join("index").display());
        if let Ok(head) = std::fs::read_to_string(gd.join("HEAD"))
            && let Some(r) = head.trim().strip_prefix("ref: ")
        {
            println!("cargo:rerun-if-changed={}", gd.join(r).display());
        }
    }
    let root = crate_dir.parent().unwrap_or(&crate_dir).to_path_buf();
    for d in [
        "src",
        "world/src",
        "robots/src",
        "localizers/src",
        "scenarios/src",
    ] {
        let p = root.join(d);
        if p.is_dir() {
            println!("cargo:rerun-if-changed={}", p.display());
        }
    }
}
