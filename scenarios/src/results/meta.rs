//! `meta.json`: the provenance of a results directory (schema, version, seed, revision,
//! partition and the configuration fingerprint its parts share).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// Where a run's partition came from, recorded in `meta.json` (`partition_source`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PartitionSource {
    /// `slurm`, `kubernetes`, `aws_batch`, `gitlab`, or `argument` for `--partition hash:M/N`.
    pub scheme: String,
    /// The variables it was read from, with their values (and `--partition-count` when
    /// given), so a part can be traced back to its array task.
    pub variables: BTreeMap<String, String>,
}

impl PartitionSource {
    /// The source of a partition given explicitly as `hash:M/N`.
    pub fn argument() -> PartitionSource {
        PartitionSource {
            scheme: "argument".into(),
            variables: BTreeMap::new(),
        }
    }
}

/// The metadata file of a results directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Meta {
    /// Schema version of the directory's JSON files.
    pub schema_version: u32,
    /// locbench version.
    pub locbench_version: String,
    /// The master seed.
    pub master_seed: u64,
    /// Git revision or "unknown".
    pub git_revision: String,
    /// Partition, if any.
    pub partition: Option<String>,
    /// Where the partition came from: a scheduler's variables or the argument.
    #[serde(default)]
    pub partition_source: Option<PartitionSource>,
    /// Hash of the effective configuration of every scenario of the whole run (not only this
    /// part's), shared by all parts of one job; empty when written by an older locbench.
    #[serde(default)]
    pub config_fingerprint: String,
    /// For a directory written by `locbench merge`: how many parts it was merged from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub merged_from_parts: Option<u32>,
}

/// The git revision locbench was built from (`-dirty` when tracked files differed from it),
/// or "unknown" when it was built outside a git checkout; recorded by the build script.
pub fn git_revision() -> String {
    env!("LOCBENCH_GIT_REVISION").to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_revision_is_the_commit_built_from() {
        // Built from this checkout: a 40-hex-digit commit, dirty or not. (It used to be read
        // from the current directory at run time: "unknown", or another repository's.)
        let r = git_revision();
        let hash = r.strip_suffix("-dirty").unwrap_or(&r);
        assert!(
            r == "unknown" || (hash.len() == 40 && hash.chars().all(|c| c.is_ascii_hexdigit())),
            "{r}"
        );
    }
}
