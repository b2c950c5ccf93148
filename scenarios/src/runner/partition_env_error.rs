//! Why `--partition env` refused the environment: each error names the variable and its
//! value, and what would fix it.

/// Why `--partition env` could not tell which part to run.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PartitionEnvError {
    /// None of the schedulers' index variables is set.
    #[error(
        "--partition env: no scheduler's array index is set (looked for SLURM_ARRAY_TASK_ID, \
         JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX, CI_NODE_INDEX)"
    )]
    NoScheduler,
    /// Index variables of two schedulers are set: which one launched us is ambiguous.
    #[error(
        "--partition env: both {first}={first_value} and {second}={second_value} are set; unset the one that does not belong to this job"
    )]
    Ambiguous {
        /// The first variable found.
        first: String,
        /// Its value.
        first_value: String,
        /// The second variable found.
        second: String,
        /// Its value.
        second_value: String,
    },
    /// A variable is not a non-negative integer.
    #[error("--partition env: {variable}={value:?} is not a non-negative integer")]
    NotAnInteger {
        /// The variable.
        variable: String,
        /// Its value.
        value: String,
    },
    /// A variable the scheme needs is not set.
    #[error("--partition env: {scheme} sets {index}, but {missing} is not set{hint}")]
    Missing {
        /// The scheme.
        scheme: &'static str,
        /// The index variable that is set.
        index: &'static str,
        /// What is missing.
        missing: &'static str,
        /// How to supply it, if the user can.
        hint: &'static str,
    },
    /// The index lies outside `0..count` (or `1..=count`).
    #[error("--partition env: {variable}={value} is out of range for {count} parts ({range})")]
    OutOfRange {
        /// The index variable.
        variable: String,
        /// Its value.
        value: u64,
        /// The part count.
        count: u32,
        /// The valid range, as the scheduler numbers it.
        range: String,
    },
    /// The scheduler's count and `--partition-count` disagree.
    #[error("--partition env: {variable}={value} but --partition-count {given}")]
    CountMismatch {
        /// The count variable.
        variable: String,
        /// Its value.
        value: u32,
        /// `--partition-count`.
        given: u32,
    },
    /// A count of zero.
    #[error("--partition env: {variable}=0: the part count must be at least 1")]
    ZeroCount {
        /// The count variable (or `--partition-count`).
        variable: String,
    },
    /// A Slurm array whose indices are not an evenly spaced range.
    #[error(
        "--partition env: the Slurm array is not an evenly spaced range ({detail}); \
         submit it as --array=MIN-MAX or MIN-MAX:STEP"
    )]
    SlurmNotARange {
        /// The variables that disagree.
        detail: String,
    },
}
