//! `locbench merge`: checks that the given parts are every part 1..N of one job, then writes
//! the merged results directory: the parts' per-run files, `config.json` (the first part's,
//! its partition cleared), `meta.json` (saying how many parts it was merged from), then
//! `summary.json` and, from the merged directory, its report page `index.html`. Nothing is written
//! before every check passed, and nothing into a part.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use scenarios::report::files::write_atomic;
use scenarios::report::{check_out, find_parts, merge_parts, read_part};

fn write(path: &Path, json: Vec<u8>) -> Result<()> {
    write_atomic(path, &json).with_context(|| format!("{}: cannot write", path.display()))
}

/// Merges the parts named by `inputs` into `out`.
pub(crate) fn merge_command(out: &Path, inputs: &[PathBuf], allow_mixed: bool) -> Result<()> {
    let dirs = find_parts(inputs)?;
    check_out(out, inputs, &dirs)?;
    let parts = dirs
        .iter()
        .map(|d| read_part(d))
        .collect::<Result<Vec<_>, _>>()?;
    let (summary, meta) = merge_parts(&parts, allow_mixed)?;
    for d in &dirs {
        for sub in ["runs", "logs"] {
            if d.join(sub).is_dir() {
                copy_dir(&d.join(sub), &out.join(sub))?;
            }
        }
    }
    let config = dirs[0].join("config.json");
    if config.is_file() {
        let text = std::fs::read_to_string(&config)
            .with_context(|| format!("{}: cannot read", config.display()))?;
        let mut value: serde_json::Value = serde_json::from_str(&text)
            .with_context(|| format!("{}: not JSON", config.display()))?;
        if let Some(obj) = value.as_object_mut() {
            obj.insert("partition".into(), serde_json::Value::Null);
            obj.insert("merged_from_parts".into(), dirs.len().into());
        }
        write(&out.join("config.json"), serde_json::to_vec_pretty(&value)?)?;
    }
    write(&out.join("meta.json"), serde_json::to_vec_pretty(&meta)?)?;
    let path = out.join("summary.json");
    write(&path, serde_json::to_vec_pretty(&summary)?)?;
    println!(
        "merged {} parts, {} runs into {}",
        dirs.len(),
        summary.runs.len(),
        path.display()
    );
    // The parts' replay pages came along with their runs; the report covers the whole job.
    let r = scenarios::visual::report::write_report(out, out, &Default::default())?;
    println!("report: {}", r.index.display());
    Ok(())
}

/// Copies the directory tree `from` into `to` (for `merge`: the parts' per-run files).
pub(crate) fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).with_context(|| format!("{}: cannot create", to.display()))?;
    for e in std::fs::read_dir(from).with_context(|| format!("{}: cannot read", from.display()))? {
        let e = e?;
        let dest = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_dir(&e.path(), &dest)?;
        } else {
            std::fs::copy(e.path(), &dest)
                .with_context(|| format!("{}: cannot copy", dest.display()))?;
        }
    }
    Ok(())
}
