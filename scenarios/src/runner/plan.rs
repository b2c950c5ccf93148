//! The plan of a run: which (scenario, trial) simulations this part runs, and which of their
//! localizer runs an interrupted run already finished (reused when the key and the
//! configuration digest match).

use std::collections::BTreeMap;

use super::execute::{RunOptions, config_digests};
use super::prepare::Prepared;
use crate::results::{RunKey, RunResult};

/// One simulation to do: the prepared scenario's index, the trial, and the runs of it that
/// are reused (the others are replayed).
pub(super) struct Job {
    /// Index into the prepared scenarios.
    pub scenario: usize,
    /// Trial.
    pub trial: u32,
    /// Runs of this trial reused from an interrupted run.
    pub done: Vec<RunResult>,
}

/// What a run will do.
pub(super) struct Plan {
    /// Runs reused whole: every localizer of their trial finished before.
    pub reused: Vec<RunResult>,
    /// Simulations to do.
    pub todo: Vec<Job>,
    /// Localizer runs in total, reused ones included.
    pub total_runs: usize,
    /// Per prepared scenario, the config digest of each of its localizers (in the order of
    /// `LoadedScenario::localizers`): hashed once here, for the resume check and the runs.
    pub digests: Vec<Vec<String>>,
}

impl Plan {
    /// The simulations of `prepared` in `opts.partition`, with the runs `opts.finished`
    /// already holds.
    pub fn new(prepared: &[Prepared], opts: &RunOptions) -> Plan {
        let finished: BTreeMap<&RunKey, &RunResult> =
            opts.finished.iter().map(|r| (&r.key, r)).collect();
        let mut plan = Plan {
            reused: Vec::new(),
            todo: Vec::new(),
            total_runs: 0,
            digests: prepared
                .iter()
                .map(|p| config_digests(p, opts.master_seed))
                .collect(),
        };
        for (i, p) in prepared.iter().enumerate() {
            let digests = &plan.digests[i];
            for t in 0..p.scenario.spec.trial_count() {
                if opts
                    .partition
                    .is_some_and(|part| !part.contains(&p.scenario.spec.name, t))
                {
                    continue;
                }
                let mut done = Vec::new();
                for (e, digest) in p.scenario.localizers().iter().zip(digests) {
                    plan.total_runs += 1;
                    let key = RunKey {
                        scenario: p.scenario.spec.name.clone(),
                        trial: t,
                        localizer: e.name.clone(),
                    };
                    if let Some(r) = finished.get(&key)
                        && r.config_digest == *digest
                    {
                        done.push((*r).clone());
                    }
                }
                if done.len() == p.scenario.localizers().len() {
                    plan.reused.extend(done);
                } else {
                    plan.todo.push(Job {
                        scenario: i,
                        trial: t,
                        done,
                    });
                }
            }
        }
        plan
    }

    /// Runs reused, whole trials first, then those of trials partly done.
    pub fn reused_runs(&self) -> impl Iterator<Item = &RunResult> {
        self.reused
            .iter()
            .chain(self.todo.iter().flat_map(|j| j.done.iter()))
    }
}
