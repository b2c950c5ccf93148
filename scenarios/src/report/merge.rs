//! `locbench merge`: joins the summaries of the parts of a partitioned run into the summary
//! one whole run would have produced (the same runs, sorted and aggregated the same way).

use std::collections::BTreeMap;

use super::summary::Summary;
use crate::runner::result::RunResult;

/// Merges part summaries. They must share the master seed; a run present in two parts must be
/// identical in both (up to wall-clock figures).
pub fn merge(parts: &[Summary]) -> Result<Summary, String> {
    let first = parts.first().ok_or("merge: no summaries given")?;
    let mut runs: BTreeMap<String, RunResult> = BTreeMap::new();
    for (i, p) in parts.iter().enumerate() {
        if p.master_seed != first.master_seed {
            return Err(format!(
                "merge: part {} has master seed {}, part 1 has {}",
                i + 1,
                p.master_seed,
                first.master_seed
            ));
        }
        for r in &p.runs {
            let k = r.key.path();
            if let Some(prev) = runs.get(&k) {
                if prev.without_timing() != r.without_timing() {
                    return Err(format!("merge: run {k} differs between parts"));
                }
            } else {
                runs.insert(k, r.clone());
            }
        }
    }
    let git = if parts.iter().all(|p| p.git_revision == first.git_revision) {
        first.git_revision.clone()
    } else {
        "mixed".into()
    };
    Ok(Summary::from_runs(
        runs.into_values().collect(),
        first.master_seed,
        git,
        None,
    ))
}
