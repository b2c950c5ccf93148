//! Slurm's job array variables read as part M of N: `SLURM_ARRAY_TASK_ID` counted from
//! `SLURM_ARRAY_TASK_MIN` in steps of `SLURM_ARRAY_TASK_STEP`, the count from
//! `SLURM_ARRAY_TASK_COUNT` or the span to `SLURM_ARRAY_TASK_MAX` (see
//! [`super::partition_env`] for the sources).

use super::partition_env::{Reader, agree, part};
use super::partition_env_error::PartitionEnvError;
use crate::results::Partition;

/// Part M of N of a Slurm array task; arrays that are not an evenly spaced range are refused.
pub(super) fn slurm(r: &mut Reader, given: Option<u32>) -> Result<Partition, PartitionEnvError> {
    const ID: &str = "SLURM_ARRAY_TASK_ID";
    let id = r.get(ID)?.unwrap_or_default();
    let min = r
        .get("SLURM_ARRAY_TASK_MIN")?
        .ok_or(PartitionEnvError::Missing {
            scheme: "slurm",
            index: ID,
            missing: "SLURM_ARRAY_TASK_MIN",
            hint: " (the array may start at 0 or 1, so the index cannot be read without it)",
        })?;
    let max = r.get("SLURM_ARRAY_TASK_MAX")?;
    let step = r.count("SLURM_ARRAY_TASK_STEP")?.map_or(1, u64::from);
    let exported = r.count("SLURM_ARRAY_TASK_COUNT")?;
    if let Some(max) = max
        && max < min
    {
        return Err(PartitionEnvError::SlurmNotARange {
            detail: format!("SLURM_ARRAY_TASK_MAX={max} < SLURM_ARRAY_TASK_MIN={min}"),
        });
    }
    // The count a MIN-MAX:STEP range implies; it must be evenly spaced.
    let spanned = match max {
        Some(max) if (max - min) % step != 0 => {
            return Err(PartitionEnvError::SlurmNotARange {
                detail: format!(
                    "SLURM_ARRAY_TASK_MAX={max} - SLURM_ARRAY_TASK_MIN={min} is not a multiple of SLURM_ARRAY_TASK_STEP={step}"
                ),
            });
        }
        Some(max) => u32::try_from((max - min) / step + 1).ok(),
        None => None,
    };
    if let (Some(c), Some(s), Some(max)) = (exported, spanned, max)
        && c != s
    {
        return Err(PartitionEnvError::SlurmNotARange {
            detail: format!(
                "SLURM_ARRAY_TASK_COUNT={c}, but MIN={min}..MAX={max} step {step} spans {s} indices"
            ),
        });
    }
    let from_env = exported
        .map(|c| ("SLURM_ARRAY_TASK_COUNT", c))
        .or(spanned.map(|s| ("SLURM_ARRAY_TASK_MAX", s)));
    let count = agree(from_env, given)?.ok_or(PartitionEnvError::Missing {
        scheme: "slurm",
        index: ID,
        missing: "SLURM_ARRAY_TASK_COUNT (or SLURM_ARRAY_TASK_MAX)",
        hint: ": pass --partition-count N",
    })?;
    let last = min + (u64::from(count) - 1) * step;
    let range = if step == 1 {
        format!("{min}..={last}")
    } else {
        format!("{min}..={last} step {step}")
    };
    if id < min || (id - min) % step != 0 {
        return Err(PartitionEnvError::OutOfRange {
            variable: ID.into(),
            value: id,
            count,
            range,
        });
    }
    part(ID, id, (id - min) / step, count, range)
}
