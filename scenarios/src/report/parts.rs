//! The parts of a partitioned run, as `locbench merge` finds and checks them before joining
//! their summaries: every part 1..N present exactly once, all of one job (one N, one master
//! seed, one configuration fingerprint, one locbench version, one git revision unless mixed
//! revisions are allowed), none interrupted. A refusal names the missing part numbers, or the
//! part directory that disagrees with the first one and both values.

use super::merge::RunsMergeError;
use std::path::{Path, PathBuf};

use super::merge::merge;
pub use super::merge_error::{MergeError, Mismatch};
use crate::results::Summary;
use crate::results::{Meta, Partition};

/// One part's results directory, read.
#[derive(Debug, Clone)]
pub struct Part {
    /// The directory.
    pub dir: PathBuf,
    /// Its `meta.json`.
    pub meta: Meta,
    /// Its `summary.json`.
    pub summary: Summary,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> MergeError + '_ {
    move |source| MergeError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// The part directories named by `paths`: each is a part (it holds `meta.json`), a part's
/// `summary.json`, or a directory whose subdirectories are the parts (sorted by name).
pub fn find_parts(paths: &[PathBuf]) -> Result<Vec<PathBuf>, MergeError> {
    let mut dirs = Vec::new();
    for p in paths {
        if p.is_file() {
            dirs.push(
                p.parent()
                    .map_or_else(|| PathBuf::from("."), Path::to_path_buf),
            );
        } else if p.join("meta.json").is_file() {
            dirs.push(p.clone());
        } else {
            let mut subs: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(io(p))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|d| d.join("meta.json").is_file())
                .collect();
            if subs.is_empty() {
                return Err(MergeError::NoParts(p.clone()));
            }
            subs.sort();
            dirs.extend(subs);
        }
    }
    Ok(dirs)
}

/// Reads a part's `meta.json` and `summary.json`.
pub fn read_part(dir: &Path) -> Result<Part, MergeError> {
    let path = dir.join("meta.json");
    let text = std::fs::read_to_string(&path).map_err(io(&path))?;
    let meta: Meta = serde_json::from_str(&text).map_err(|e| MergeError::BadMeta {
        path: path.clone(),
        message: e.to_string(),
    })?;
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(io(&path))?;
    let summary =
        Summary::from_json(&text, &path.display().to_string()).map_err(MergeError::BadSummary)?;
    Ok(Part {
        dir: dir.to_path_buf(),
        meta,
        summary,
    })
}

/// `path` made absolute with symlinks resolved, also when its last components do not exist
/// yet (an `--out` to be created).
fn resolved(path: &Path) -> PathBuf {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut existing = abs.as_path();
    let mut rest = Vec::new();
    while !existing.exists() {
        match (existing.parent(), existing.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_os_string());
                existing = parent;
            }
            _ => break,
        }
    }
    let mut out = existing
        .canonicalize()
        .unwrap_or_else(|_| existing.to_path_buf());
    out.extend(rest.iter().rev());
    out
}

/// Refuses an `--out` that is one of the `inputs` or lies inside one of the `parts`.
pub fn check_out(out: &Path, inputs: &[PathBuf], parts: &[PathBuf]) -> Result<(), MergeError> {
    let o = resolved(out);
    for p in inputs.iter().chain(parts) {
        let r = resolved(p);
        if o == r || (parts.contains(p) && o.starts_with(&r)) {
            return Err(MergeError::OutInsidePart {
                out: out.to_path_buf(),
                relation: if o == r { "the same as" } else { "inside" },
                part: p.clone(),
            });
        }
    }
    Ok(())
}

/// Checks that `parts` are the complete, consistent parts of one job, and merges them into
/// the whole run's summary and the merged directory's `meta.json`.
pub fn merge_parts(parts: &[Part], allow_mixed: bool) -> Result<(Summary, Meta), MergeError> {
    let numbered = numbered(parts)?;
    let count = check_coverage(&numbered)?;
    check_one_job(&numbered, allow_mixed)?;
    let m0 = &numbered[0].1.meta;
    let summaries: Vec<Summary> = parts.iter().map(|p| p.summary.clone()).collect();
    let summary = merge(&summaries).map_err(MergeError::Runs)?;
    let meta = Meta {
        schema_version: m0.schema_version,
        locbench_version: m0.locbench_version.clone(),
        master_seed: m0.master_seed,
        git_revision: summary.git_revision.clone(),
        partition: None,
        partition_source: None,
        config_fingerprint: m0.config_fingerprint.clone(),
        merged_from_parts: Some(count),
    };
    Ok((summary, meta))
}

/// Each part with its partition, refusing a directory that is no finished, consistent part.
fn numbered(parts: &[Part]) -> Result<Vec<(Partition, &Part)>, MergeError> {
    let mut numbered = Vec::with_capacity(parts.len());
    for p in parts {
        let partition = p
            .meta
            .partition
            .as_deref()
            .ok_or(MergeError::NotAPart(p.dir.clone()))?;
        let partition = Partition::parse(partition).map_err(|e| MergeError::BadMeta {
            path: p.dir.join("meta.json"),
            message: e.to_string(),
        })?;
        if p.summary.interrupted {
            return Err(MergeError::Interrupted(p.dir.clone()));
        }
        if p.summary.partition != p.meta.partition {
            return Err(MergeError::Inconsistent {
                dir: p.dir.clone(),
                meta: p.meta.partition.clone(),
                summary: p.summary.partition.clone(),
            });
        }
        if p.meta.config_fingerprint.is_empty() {
            return Err(MergeError::NoFingerprint(p.dir.clone()));
        }
        numbered.push((partition, p));
    }
    if numbered.is_empty() {
        return Err(MergeError::Runs(RunsMergeError::NoParts));
    }
    Ok(numbered)
}

/// The parts cover 1..N of one N exactly once; returns N.
fn check_coverage(numbered: &[(Partition, &Part)]) -> Result<u32, MergeError> {
    let (first_partition, first) = numbered[0];
    let count = first_partition.count;
    let mut by_index: Vec<Option<&Path>> = vec![None; count as usize];
    for &(partition, p) in numbered {
        if partition.count != count {
            return Err(MergeError::Mismatch(Box::new(Mismatch {
                field: "the part count",
                dir: p.dir.clone(),
                value: format!("{} ({partition})", partition.count),
                first_dir: first.dir.clone(),
                first_value: format!("{count} ({first_partition})"),
                hint: "",
            })));
        }
        let slot = &mut by_index[partition.index as usize - 1];
        if let Some(prev) = slot {
            return Err(MergeError::Duplicate {
                index: partition.index,
                count,
                first: prev.to_path_buf(),
                second: p.dir.clone(),
            });
        }
        *slot = Some(&p.dir);
    }
    let missing: Vec<u32> = (1..=count)
        .filter(|&i| by_index[i as usize - 1].is_none())
        .collect();
    if !missing.is_empty() {
        let mut given: Vec<u32> = numbered.iter().map(|(q, _)| q.index).collect();
        given.sort_unstable();
        return Err(MergeError::Missing {
            missing,
            count,
            given,
        });
    }
    Ok(count)
}

/// Every part ran the same job as the first: master seed, configuration, version, schema
/// and (unless `allow_mixed`) git revision.
fn check_one_job(numbered: &[(Partition, &Part)], allow_mixed: bool) -> Result<(), MergeError> {
    let first = numbered[0].1;
    let m0 = &first.meta;
    let mixed_hint = " (pass --allow-mixed to merge parts of different revisions)";
    for &(_, p) in numbered {
        let m = &p.meta;
        let same = |field, value: String, first_value: String, hint| {
            if value == first_value {
                return Ok(());
            }
            Err(MergeError::Mismatch(Box::new(Mismatch {
                field,
                dir: p.dir.clone(),
                value,
                first_dir: first.dir.clone(),
                first_value,
                hint,
            })))
        };
        same(
            "master seed",
            m.master_seed.to_string(),
            m0.master_seed.to_string(),
            "",
        )?;
        same(
            "config fingerprint",
            m.config_fingerprint.clone(),
            m0.config_fingerprint.clone(),
            " (the parts ran different scenarios or parameters)",
        )?;
        same(
            "locbench version",
            m.locbench_version.clone(),
            m0.locbench_version.clone(),
            "",
        )?;
        same(
            "schema version",
            m.schema_version.to_string(),
            m0.schema_version.to_string(),
            "",
        )?;
        if !allow_mixed {
            same(
                "git revision",
                m.git_revision.clone(),
                m0.git_revision.clone(),
                mixed_hint,
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
#[path = "parts_tests.rs"]
mod tests;
