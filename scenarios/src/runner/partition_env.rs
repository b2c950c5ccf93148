//! `--partition env`: the part a scheduler's array task should run, read from the variables
//! the scheduler exports, and mapped to `hash:M/N` (M 1-based).
//!
//! What each scheduler exports (checked against their documentation):
//! - Slurm job arrays (<https://slurm.schedmd.com/job_array.html>, `sbatch(1)` "OUTPUT
//!   ENVIRONMENT VARIABLES"): `SLURM_ARRAY_TASK_ID` is the task's array index, which starts
//!   wherever `--array` starts (`--array=0-3` or `--array=1-4`), so it is read relative to
//!   `SLURM_ARRAY_TASK_MIN`; `SLURM_ARRAY_TASK_COUNT` is the number of tasks, and
//!   `SLURM_ARRAY_TASK_MAX` and `SLURM_ARRAY_TASK_STEP` (`--array=1-7:2`) the highest index and
//!   the step. Index lists with gaps (`--array=1,2,9`) cannot be numbered 1..N and are refused.
//! - Kubernetes Indexed Jobs (`completionMode: Indexed`,
//!   <https://kubernetes.io/docs/tasks/job/indexed-parallel-processing-static/>):
//!   `JOB_COMPLETION_INDEX`, 0-based, from 0 to `spec.completions - 1`; the count is not
//!   exported, so `--partition-count N` must repeat `spec.completions`.
//! - AWS Batch array jobs (<https://docs.aws.amazon.com/batch/latest/userguide/job_env_vars.html>):
//!   `AWS_BATCH_JOB_ARRAY_INDEX`, 0-based; the guide also lists `AWS_BATCH_JOB_ARRAY_SIZE`, the
//!   parent array's size, which is used when present (else `--partition-count`).
//! - GitLab CI `parallel: N` (<https://docs.gitlab.com/ee/ci/yaml/#parallel>): `CI_NODE_INDEX`,
//!   1-based, and `CI_NODE_TOTAL`. GitLab sets `CI_NODE_TOTAL=1` in every job but
//!   `CI_NODE_INDEX` only in parallel ones, so only the index variables say which scheduler
//!   launched us.
//!
//! The environment comes in as a map: only the command line reads the real one, so tests can
//! hand in any scheduler's variables.

use std::collections::BTreeMap;

pub use super::partition_env_error::PartitionEnvError;
use crate::results::{Partition, PartitionSource};

/// The index variable of each scheme, in the order they are looked for.
const INDEX_VARIABLES: [(&str, &str); 4] = [
    ("slurm", "SLURM_ARRAY_TASK_ID"),
    ("kubernetes", "JOB_COMPLETION_INDEX"),
    ("aws_batch", "AWS_BATCH_JOB_ARRAY_INDEX"),
    ("gitlab", "CI_NODE_INDEX"),
];

/// Every variable [`from_env`] reads: tests remove them from a child's environment so the
/// machine's own scheduler cannot leak in.
pub const SCHEDULER_VARIABLES: [&str; 10] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_MIN",
    "SLURM_ARRAY_TASK_MAX",
    "SLURM_ARRAY_TASK_STEP",
    "SLURM_ARRAY_TASK_COUNT",
    "JOB_COMPLETION_INDEX",
    "AWS_BATCH_JOB_ARRAY_INDEX",
    "AWS_BATCH_JOB_ARRAY_SIZE",
    "CI_NODE_INDEX",
    "CI_NODE_TOTAL",
];

/// Reads the environment `env` and `--partition-count` (`count`) into the part to run and
/// where it came from.
pub fn from_env(
    env: &BTreeMap<String, String>,
    count: Option<u32>,
) -> Result<(Partition, PartitionSource), PartitionEnvError> {
    let set: Vec<(&str, &str)> = INDEX_VARIABLES
        .iter()
        .copied()
        .filter(|(_, v)| env.contains_key(*v))
        .collect();
    let (scheme, index_var) = match set.as_slice() {
        [] => return Err(PartitionEnvError::NoScheduler),
        [one] => *one,
        [a, b, ..] => {
            return Err(PartitionEnvError::Ambiguous {
                first: a.1.into(),
                first_value: env[a.1].clone(),
                second: b.1.into(),
                second_value: env[b.1].clone(),
            });
        }
    };
    let mut reader = Reader {
        env,
        used: BTreeMap::new(),
    };
    let partition = match scheme {
        "slurm" => super::partition_slurm::slurm(&mut reader, count)?,
        "kubernetes" => zero_based(&mut reader, index_var, None, count, scheme)?,
        "aws_batch" => zero_based(
            &mut reader,
            index_var,
            Some("AWS_BATCH_JOB_ARRAY_SIZE"),
            count,
            scheme,
        )?,
        _ => gitlab(&mut reader, count)?,
    };
    let mut variables = reader.used;
    if let Some(n) = count {
        variables.insert("--partition-count".into(), n.to_string());
    }
    Ok((
        partition,
        PartitionSource {
            scheme: scheme.into(),
            variables,
        },
    ))
}

/// Reads integer variables, remembering each one it read for the record.
pub(super) struct Reader<'a> {
    env: &'a BTreeMap<String, String>,
    used: BTreeMap<String, String>,
}

impl Reader<'_> {
    pub(super) fn get(&mut self, var: &str) -> Result<Option<u64>, PartitionEnvError> {
        let Some(raw) = self.env.get(var) else {
            return Ok(None);
        };
        self.used.insert(var.into(), raw.clone());
        raw.trim()
            .parse::<u64>()
            .map(Some)
            .map_err(|_| PartitionEnvError::NotAnInteger {
                variable: var.into(),
                value: raw.clone(),
            })
    }

    /// A count variable: an integer that fits u32 and is at least 1.
    pub(super) fn count(&mut self, var: &str) -> Result<Option<u32>, PartitionEnvError> {
        match self.get(var)? {
            None => Ok(None),
            Some(0) => Err(PartitionEnvError::ZeroCount {
                variable: var.into(),
            }),
            Some(n) => u32::try_from(n)
                .map(Some)
                .map_err(|_| PartitionEnvError::NotAnInteger {
                    variable: var.into(),
                    value: n.to_string(),
                }),
        }
    }
}

/// The count from the scheduler's variable and/or `--partition-count`, which must agree.
pub(super) fn agree(
    from_env: Option<(&str, u32)>,
    given: Option<u32>,
) -> Result<Option<u32>, PartitionEnvError> {
    if given == Some(0) {
        return Err(PartitionEnvError::ZeroCount {
            variable: "--partition-count".into(),
        });
    }
    match (from_env, given) {
        (Some((var, n)), Some(g)) if n != g => Err(PartitionEnvError::CountMismatch {
            variable: var.into(),
            value: n,
            given: g,
        }),
        (Some((_, n)), _) => Ok(Some(n)),
        (None, g) => Ok(g),
    }
}

/// Part `position` (0-based) of `count`, or the out-of-range error in the scheduler's terms.
pub(super) fn part(
    var: &str,
    value: u64,
    position: u64,
    count: u32,
    range: String,
) -> Result<Partition, PartitionEnvError> {
    if position >= u64::from(count) {
        return Err(PartitionEnvError::OutOfRange {
            variable: var.into(),
            value,
            count,
            range,
        });
    }
    Ok(Partition {
        index: position as u32 + 1,
        count,
    })
}

fn zero_based(
    r: &mut Reader,
    index_var: &'static str,
    count_var: Option<&'static str>,
    given: Option<u32>,
    scheme: &'static str,
) -> Result<Partition, PartitionEnvError> {
    let index = r.get(index_var)?.unwrap_or_default();
    let exported = match count_var {
        Some(v) => r.count(v)?.map(|n| (v, n)),
        None => None,
    };
    let count = agree(exported, given)?.ok_or(PartitionEnvError::Missing {
        scheme,
        index: index_var,
        missing: "the part count",
        hint: if count_var.is_some() {
            " (AWS_BATCH_JOB_ARRAY_SIZE is absent): pass --partition-count N with the array size"
        } else {
            ": pass --partition-count N with the Job's spec.completions"
        },
    })?;
    part(index_var, index, index, count, format!("0..={}", count - 1))
}

fn gitlab(r: &mut Reader, given: Option<u32>) -> Result<Partition, PartitionEnvError> {
    let index = r.get("CI_NODE_INDEX")?.unwrap_or_default();
    let total = r.count("CI_NODE_TOTAL")?.map(|n| ("CI_NODE_TOTAL", n));
    let count = agree(total, given)?.ok_or(PartitionEnvError::Missing {
        scheme: "gitlab",
        index: "CI_NODE_INDEX",
        missing: "CI_NODE_TOTAL",
        hint: ": pass --partition-count N with the job's parallel: N",
    })?;
    let range = format!("1..={count}");
    if index == 0 {
        return Err(PartitionEnvError::OutOfRange {
            variable: "CI_NODE_INDEX".into(),
            value: 0,
            count,
            range,
        });
    }
    part("CI_NODE_INDEX", index, index - 1, count, range)
}

#[cfg(test)]
#[path = "partition_env_tests.rs"]
mod tests;
