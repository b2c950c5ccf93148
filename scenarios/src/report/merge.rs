//! `locbench merge`: joins the summaries of the parts of a partitioned run into the summary
//! one whole run would have produced (the same runs, sorted and aggregated the same way).

use std::collections::BTreeMap;

use crate::results::RunResult;
use crate::results::Summary;

/// Why part summaries cannot be joined.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum RunsMergeError {
    /// Nothing to merge.
    #[error("merge: no summaries given")]
    NoParts,
    /// A part of another job (another master seed).
    #[error("merge: part {part} has master seed {seed}, part 1 has {first}")]
    MasterSeed {
        /// The part's position among the inputs, from 1.
        part: usize,
        /// Its master seed.
        seed: u64,
        /// The first part's.
        first: u64,
    },
    /// A run present in two parts with different results.
    #[error("merge: run {key} differs between parts")]
    RunDiffers {
        /// The run's key path.
        key: String,
    },
}

/// Merges part summaries. They must share the master seed; a run present in two parts must be
/// identical in both (up to wall-clock figures).
pub fn merge(parts: &[Summary]) -> Result<Summary, RunsMergeError> {
    let first = parts.first().ok_or(RunsMergeError::NoParts)?;
    let mut runs: BTreeMap<String, RunResult> = BTreeMap::new();
    for (i, p) in parts.iter().enumerate() {
        if p.master_seed != first.master_seed {
            return Err(RunsMergeError::MasterSeed {
                part: i + 1,
                seed: p.master_seed,
                first: first.master_seed,
            });
        }
        for r in &p.runs {
            let k = r.key.path();
            if let Some(prev) = runs.get(&k) {
                if prev.without_timing() != r.without_timing() {
                    return Err(RunsMergeError::RunDiffers { key: k });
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scoring::StepRecord;
    use localizers::Pose2;

    fn run(trial: u32, err: f64) -> RunResult {
        let steps: Vec<StepRecord> = (0..30)
            .map(|i| StepRecord {
                t: i as f64 * 0.1,
                true_pose: Pose2::new(0.0, 0.0, 0.0),
                estimate: Some(Pose2::new(err, 0.0, 0.0)),
                mass: 1.0,
                p_inject: None,
                lost_signal: false,
                update_ms: 1.0,
                corrected: true,
                particle_count: 10,
                region_mass: None,
                telemetry: Default::default(),
            })
            .collect();
        RunResult::tracking_for_test(trial, &steps)
    }

    fn summary(runs: Vec<RunResult>, seed: u64) -> Summary {
        Summary::from_runs(runs, seed, "g".into(), Some("hash:1/2".into()))
    }

    #[test]
    fn merge_equals_the_whole_and_refuses_mismatches() {
        let whole = Summary::from_runs(vec![run(0, 0.1), run(1, 0.5)], 7, "g".into(), None);
        let parts = [summary(vec![run(1, 0.5)], 7), summary(vec![run(0, 0.1)], 7)];
        assert_eq!(merge(&parts).unwrap(), whole);
        let agg = whole.aggregate("s", "l").unwrap();
        // One run localized throughout (0.1 m), one never (0.5 m): 1 of 2.
        assert_eq!((agg.success.successes, agg.success.trials), (1, 2));
        assert_eq!(
            merge(&[summary(vec![run(0, 0.1)], 7), summary(vec![run(1, 0.5)], 8)]),
            Err(RunsMergeError::MasterSeed {
                part: 2,
                seed: 8,
                first: 7
            })
        );
        let e = merge(&[summary(vec![run(0, 0.1)], 7), summary(vec![run(0, 0.2)], 7)]).unwrap_err();
        assert!(e.to_string().contains("s/0/l differs"), "{e}");
        assert_eq!(merge(&[]), Err(RunsMergeError::NoParts));
    }
}
