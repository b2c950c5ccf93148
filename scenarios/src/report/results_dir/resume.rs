//! `--resume`: the runs a previous, interrupted run finished, read back from the directory.

use std::path::Path;

use super::layout::run_dir;
use crate::results::RunResult;

/// Every finished run of the results directory `out` (a `runs/**/result.json` that parses
/// and sits at its own key's place), sorted by key. The runner reuses those whose
/// configuration digest matches a planned run's; a file that does not parse is not a
/// finished run, so that run is done again.
pub fn finished_runs(out: &Path) -> Vec<RunResult> {
    let mut found = Vec::new();
    collect(&out.join("runs"), out, &mut found);
    found.sort_by(|a, b| a.key.cmp(&b.key));
    found
}

fn collect(dir: &Path, out: &Path, found: &mut Vec<RunResult>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let path = e.path();
        if e.file_type().is_ok_and(|t| t.is_dir()) {
            collect(&path, out, found);
        } else if e.file_name() == "result.json"
            && let Ok(text) = std::fs::read_to_string(&path)
            && let Ok(r) = serde_json::from_str::<RunResult>(&text)
            && run_dir(out, &r.key).join("result.json") == path
        {
            found.push(r);
        }
    }
}
