//! Running a set of prepared scenarios: rayon over (scenario, trial) simulations and, inside
//! each, over its localizers replaying the one shared log. Results do not depend on the thread
//! count or the order rayon picks: every stream is seeded from the run's key, and the summary
//! sorts runs by key. The runner writes nothing: it emits events (see [`crate::events`]) and
//! returns the summary; reporters write files and draw progress.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use super::dispatch::replay_entry;
use super::fingerprint::config_fingerprint;
use super::plan::{Job, Plan};
use super::prepare::Prepared;
use super::simulation::simulate;
use crate::events::{Reporter, RunnerEvent, TrialOutcome, TrialRun};
use crate::log::SensorLog;
use crate::results::{
    Meta, Partition, PartitionSource, RunKey, RunResult, SCHEMA_VERSION, SimulationFailure,
    Summary, git_revision,
};
use crate::seed::{derive_seed, stable_hash};
use crate::spec::LocalizerEntry;

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// The master seed every stream derives from.
    pub master_seed: u64,
    /// Only this share of the simulations (`--partition hash:M/N`).
    pub partition: Option<Partition>,
    /// Where `partition` came from (recorded in `meta.json`).
    pub partition_source: Option<PartitionSource>,
    /// Set (by a signal handler) to stop starting simulations: the ones in flight finish,
    /// and the summary of what finished is marked `interrupted`.
    pub cancel: Option<Arc<AtomicBool>>,
    /// Runs an earlier, interrupted run finished (`--resume`, read back by the results
    /// directory): each is reused when its key and configuration digest match a planned run.
    pub finished: Vec<RunResult>,
    /// Git revision to record; `None` records the one locbench was built from.
    pub git_revision: Option<String>,
    /// Record every localizer's track (estimate, covariance, at most this many particles per
    /// tick) and hand it to reporters in [`RunnerEvent::TrialFinished`] (replay pages, bags).
    pub record_particles: Option<usize>,
}

impl RunOptions {
    /// Records tracks with at least `particles` particles per tick (a bag's cap, a replay
    /// page's), keeping a larger cap already asked for.
    pub fn record_at_least(&mut self, particles: usize) {
        self.record_particles = Some(
            self.record_particles
                .map_or(particles, |p| p.max(particles)),
        );
    }
}

/// Hash of everything a run's result depends on: the scenario variant, the localizer and the
/// master seed (and the schema), one per entry of `p.scenario.localizers()`, in its order.
pub fn config_digests(p: &Prepared, master_seed: u64) -> Vec<String> {
    let (seed, schema) = (master_seed.to_string(), SCHEMA_VERSION.to_string());
    p.config_json
        .localizers
        .iter()
        .map(|loc| {
            format!(
                "{:016x}",
                stable_hash(&[&p.config_json.scenario, loc, &seed, &schema])
            )
        })
        .collect()
}

/// Runs every trial of every prepared scenario in this partition, on the current rayon pool,
/// telling `reporter` what happens, and returns the summary of every run.
pub fn run(prepared: &[Prepared], opts: &RunOptions, reporter: &dyn Reporter) -> Summary {
    let git = opts.git_revision.clone().unwrap_or_else(git_revision);
    let plan = Plan::new(prepared, opts);
    reporter.on_event(&planned(prepared, opts, &plan, &git));
    for r in plan.reused_runs() {
        reporter.on_event(&RunnerEvent::RunFinished {
            result: Box::new(r.clone()),
            reused: true,
        });
    }
    let cancelled = || {
        opts.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::SeqCst))
    };
    let interrupted = AtomicBool::new(false);
    let fresh: Vec<Vec<RunResult>> = plan
        .todo
        .par_iter()
        .map(|job| {
            // Checked before each simulation: those in flight finish, no new one starts.
            if cancelled() {
                interrupted.store(true, Ordering::SeqCst);
                return job.done.clone();
            }
            let digests = &plan.digests[job.scenario];
            run_simulation(&prepared[job.scenario], job, digests, opts, reporter)
        })
        .collect();
    let mut runs = plan.reused;
    runs.extend(fresh.into_iter().flatten());
    let successes = runs.iter().filter(|r| r.success()).count();
    let mut summary = Summary::from_runs(
        runs,
        opts.master_seed,
        git,
        opts.partition.map(|p| p.to_string()),
    );
    summary.interrupted = interrupted.into_inner();
    let summary = Arc::new(summary);
    reporter.on_event(&RunnerEvent::Finished {
        runs: summary.runs.len(),
        successes,
        summary: summary.clone(),
    });
    Arc::try_unwrap(summary).unwrap_or_else(|shared| (*shared).clone())
}

/// The `Planned` event: the counts, and the provenance and configuration a results directory
/// records.
fn planned(prepared: &[Prepared], opts: &RunOptions, plan: &Plan, git: &str) -> RunnerEvent {
    let meta = Meta {
        schema_version: SCHEMA_VERSION,
        locbench_version: env!("CARGO_PKG_VERSION").into(),
        master_seed: opts.master_seed,
        git_revision: git.to_string(),
        partition: opts.partition.map(|p| p.to_string()),
        partition_source: opts.partition_source.clone(),
        config_fingerprint: config_fingerprint(prepared, opts.master_seed),
        merged_from_parts: None,
    };
    let scenarios: Vec<_> = prepared.iter().map(|p| &p.scenario).collect();
    let config = serde_json::json!({
        "master_seed": opts.master_seed,
        "partition": meta.partition,
        "scenarios": scenarios,
    });
    RunnerEvent::Planned {
        simulations: plan.todo.len(),
        runs: plan.total_runs,
        reused: plan.reused_runs().count(),
        meta: Box::new(meta),
        config: Arc::new(config),
    }
}

/// Simulates one (scenario, trial) and replays it into each localizer not already done.
fn run_simulation(
    p: &Prepared,
    job: &Job,
    digests: &[String],
    opts: &RunOptions,
    reporter: &dyn Reporter,
) -> Vec<RunResult> {
    let s = &p.scenario.spec;
    let trial = job.trial;
    let sim = simulate(p, opts.master_seed, trial).map_err(|e| e.failure());
    reporter.on_event(&match &sim {
        Ok(log) => RunnerEvent::Simulated {
            scenario: s.name.clone(),
            trial,
            ticks: log.ticks.len(),
        },
        Err(error) => RunnerEvent::SimulationFailed {
            scenario: s.name.clone(),
            trial,
            error: error.clone(),
        },
    });
    let entries: Vec<(&LocalizerEntry, &String)> = p
        .scenario
        .localizers()
        .iter()
        .zip(digests)
        .filter(|(e, _)| !job.done.iter().any(|d| d.key.localizer == e.name))
        .collect();
    let seed = derive_seed(opts.master_seed, &p.scenario.seed_name, trial, "localizer");
    let runs: Vec<TrialRun> = entries
        .par_iter()
        .map(|&(e, digest)| {
            let run = run_localizer(p, e, digest.clone(), trial, &sim, seed, opts);
            reporter.on_event(&RunnerEvent::RunFinished {
                result: Box::new(run.result.clone()),
                reused: false,
            });
            run
        })
        .collect();
    let mut results = job.done.clone();
    results.extend(runs.iter().map(|r| r.result.clone()));
    reporter.on_event(&RunnerEvent::TrialFinished {
        trial: Arc::new(TrialOutcome {
            scenario: s.clone(),
            trial,
            log: sim,
            runs,
            reused: job.done.clone(),
        }),
    });
    results
}

/// One localizer's run of a trial: its replay of the log, scored, or the simulation's
/// failure recorded against it.
fn run_localizer(
    p: &Prepared,
    e: &LocalizerEntry,
    digest: String,
    trial: u32,
    sim: &Result<SensorLog, SimulationFailure>,
    seed: u64,
    opts: &RunOptions,
) -> TrialRun {
    let s = &p.scenario.spec;
    let key = RunKey {
        scenario: s.name.clone(),
        trial,
        localizer: e.name.clone(),
    };
    match sim {
        Ok(log) => {
            let rep = replay_entry(log, e, &key, seed, &s.regions, opts.record_particles);
            let mut r = RunResult::score(
                key,
                s.task.kind,
                e.kind(),
                digest,
                &rep.steps,
                rep.failure,
                rep.memory_bytes,
                log.kidnap_t,
                &s.criterion,
            );
            r.stderr_tail = rep.stderr_tail;
            TrialRun {
                result: r,
                steps: rep.steps,
                track: rep.track,
            }
        }
        Err(err) => TrialRun {
            result: RunResult::simulation_failed(
                key,
                s.task.kind,
                e.kind(),
                digest,
                err.clone(),
                &s.criterion,
            ),
            steps: Vec::new(),
            track: Vec::new(),
        },
    }
}
