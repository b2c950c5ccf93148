//! Why `locbench merge` refused its parts: each error names the missing part numbers, or the
//! part directory that disagrees and both values.

use super::merge::RunsMergeError;
use crate::results::SummaryReadError;
use std::path::PathBuf;

/// Why parts cannot be merged.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// A file could not be read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A `meta.json` that is not one.
    #[error("{path}: not a locbench meta.json: {message}")]
    BadMeta {
        /// The file.
        path: PathBuf,
        /// What the parser said.
        message: String,
    },
    /// A `summary.json` that is not one (the message names the file).
    #[error(transparent)]
    BadSummary(#[from] SummaryReadError),
    /// A directory that is neither a part nor holds any.
    #[error(
        "{0}: no meta.json in it or in its subdirectories: not a part, nor a directory of parts"
    )]
    NoParts(PathBuf),
    /// A results directory of a run that was not partitioned.
    #[error("{0}: not a part of a partitioned run (meta.json has partition null)")]
    NotAPart(PathBuf),
    /// A part whose run was stopped before it finished.
    #[error(
        "{0}: this part was interrupted before it finished; complete it with `locbench run ... --resume` first"
    )]
    Interrupted(PathBuf),
    /// `meta.json` and `summary.json` of one part disagree.
    #[error("{dir}: meta.json says partition {meta:?}, summary.json says {summary:?}")]
    Inconsistent {
        /// The part.
        dir: PathBuf,
        /// meta.json's partition.
        meta: Option<String>,
        /// summary.json's partition.
        summary: Option<String>,
    },
    /// Two parts of one number.
    #[error("part {index} of {count} given twice: {first} and {second}")]
    Duplicate {
        /// Part number.
        index: u32,
        /// Part count.
        count: u32,
        /// The first directory.
        first: PathBuf,
        /// The second.
        second: PathBuf,
    },
    /// Parts missing from 1..N.
    #[error("missing part{} {} of {count} (given: {})", if missing.len() == 1 { "" } else { "s" }, list(missing), list(given))]
    Missing {
        /// The missing part numbers.
        missing: Vec<u32>,
        /// The part count.
        count: u32,
        /// The part numbers given.
        given: Vec<u32>,
    },
    /// A part that disagrees with the first one (boxed: the variant is large).
    #[error("{0}")]
    Mismatch(Box<Mismatch>),
    /// A part whose meta.json has no configuration fingerprint (an older locbench).
    #[error(
        "{0}: meta.json has no config_fingerprint (written by an older locbench): run the part again"
    )]
    NoFingerprint(PathBuf),
    /// `--out` would write into a part (or over an input).
    #[error(
        "--out {out} is {relation} {part}: merging must not write into a part; choose another directory"
    )]
    OutInsidePart {
        /// The output directory.
        out: PathBuf,
        /// `the part` or `inside the part`.
        relation: &'static str,
        /// The part or input directory.
        part: PathBuf,
    },
    /// The runs themselves disagree (the message says which).
    #[error(transparent)]
    Runs(#[from] RunsMergeError),
}

fn list(v: &[u32]) -> String {
    v.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
}

/// What a part disagrees with the first part about.
#[derive(Debug)]
pub struct Mismatch {
    /// What differs: `the part count`, `master seed`, `config fingerprint`, ...
    pub field: &'static str,
    /// The disagreeing part.
    pub dir: PathBuf,
    /// Its value.
    pub value: String,
    /// The first part.
    pub first_dir: PathBuf,
    /// The first part's value.
    pub first_value: String,
    /// What to do about it, if anything.
    pub hint: &'static str,
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} has {} {}, but {} has {}{}",
            self.dir.display(),
            self.field,
            self.value,
            self.first_dir.display(),
            self.first_value,
            self.hint
        )
    }
}
