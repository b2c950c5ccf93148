//! Running a set of prepared scenarios: rayon over (scenario, trial) simulations and, inside
//! each, over its localizers replaying the one shared log. Results do not depend on the thread
//! count or the order rayon picks: every stream is seeded from the run's key, and the summary
//! sorts runs by key.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use super::dispatch::replay_entry;
use super::events::{Reporter, RunnerEvent, TrialOutcome, TrialRun};
use super::fingerprint::config_fingerprint;
use super::prepare::Prepared;
use super::simulate::simulate;
use crate::report::files::{git_revision, timeseries_csv, tum, write_atomic};
use crate::results::Partition;
use crate::results::{Meta, PartitionSource};
use crate::results::{RunKey, RunResult};
use crate::results::{SCHEMA_VERSION, Summary};
use crate::scoring::StepRecord;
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
    /// Results directory; `None` keeps everything in memory.
    pub out_dir: Option<PathBuf>,
    /// Reuse finished runs found in `out_dir` whose configuration digest matches.
    pub resume: bool,
    /// Write per-run CSV time series and TUM trajectories (with `out_dir`).
    pub write_series: bool,
    /// Git revision to record; `None` asks git.
    pub git_revision: Option<String>,
    /// Also write each sensor log as `logs/<scenario>/<trial>.json` (with `out_dir`).
    pub write_logs: bool,
    /// Also write each trial as a ROS 2 bag, `runs/<scenario>/<trial>/bag/` (with `out_dir`).
    pub write_mcap: bool,
    /// Record every localizer's track (estimate, covariance, at most this many particles per
    /// tick) and hand it to reporters in [`RunnerEvent::TrialFinished`] (replay pages).
    /// A bag (`write_mcap`) records tracks whatever this says.
    pub record_particles: Option<usize>,
}

impl RunOptions {
    /// The particle cap of the tracks recorded this run, if any are.
    fn recording(&self) -> Option<usize> {
        let bag = (self.write_mcap && self.out_dir.is_some())
            .then_some(crate::rosbag::MAX_PUBLISHED_PARTICLES);
        match (bag, self.record_particles) {
            (Some(a), Some(b)) => Some(a.max(b)),
            (a, b) => a.or(b),
        }
    }
}

/// Why a run could not proceed (a localizer failing is never one of these: it is scored).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Writing the results directory failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// Writing a trial's ROS 2 bag failed.
    #[error(transparent)]
    Rosbag(#[from] crate::rosbag::RosbagError),
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> RunError + '_ {
    move |source| RunError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Hash of everything a run's result depends on: the scenario variant, the localizer and the
/// master seed (and the schema).
pub fn config_digest(p: &Prepared, entry: &LocalizerEntry, master_seed: u64) -> String {
    let sc = serde_json::to_string(&p.scenario).unwrap_or_default();
    let loc = serde_json::to_string(entry).unwrap_or_default();
    let h = stable_hash(&[
        &sc,
        &loc,
        &master_seed.to_string(),
        &SCHEMA_VERSION.to_string(),
    ]);
    format!("{h:016x}")
}

/// The directory of one run's files.
pub fn run_dir(out: &Path, key: &RunKey) -> PathBuf {
    out.join("runs")
        .join(&key.scenario)
        .join(key.trial.to_string())
        .join(&key.localizer)
}

fn reuse(out: &Path, key: &RunKey, digest: &str) -> Option<RunResult> {
    let text = std::fs::read_to_string(run_dir(out, key).join("result.json")).ok()?;
    let r: RunResult = serde_json::from_str(&text).ok()?;
    (r.config_digest == digest && &r.key == key).then_some(r)
}

fn write_run(
    out: &Path,
    r: &RunResult,
    steps: &[StepRecord],
    events: &[String],
    p: &Prepared,
    series: bool,
) -> Result<(), RunError> {
    let dir = run_dir(out, &r.key);
    if series {
        let c = &p.scenario.spec.criterion;
        let csv = dir.join("timeseries.csv");
        write_atomic(&csv, timeseries_csv(steps, c, events).as_bytes()).map_err(io(&csv))?;
        let (truth, est) = tum(steps);
        let t = dir.join("truth.tum");
        write_atomic(&t, truth.as_bytes()).map_err(io(&t))?;
        let e = dir.join("estimate.tum");
        write_atomic(&e, est.as_bytes()).map_err(io(&e))?;
    }
    // result.json last: its presence marks the run finished for resume.
    let path = dir.join("result.json");
    let json = serde_json::to_vec_pretty(r).unwrap_or_default();
    write_atomic(&path, &json).map_err(io(&path))
}

/// Runs every trial of every prepared scenario in this partition, on the current rayon pool.
pub fn run(
    prepared: &[Prepared],
    opts: &RunOptions,
    reporter: &dyn Reporter,
) -> Result<Summary, RunError> {
    let git = opts.git_revision.clone().unwrap_or_else(git_revision);
    let jobs: Vec<(usize, u32)> = prepared
        .iter()
        .enumerate()
        .flat_map(|(i, p)| (0..p.scenario.spec.trial_count()).map(move |t| (i, t)))
        .filter(|&(i, t)| {
            opts.partition
                .is_none_or(|part| part.contains(&prepared[i].scenario.spec.name, t))
        })
        .collect();
    // Resume: which runs are already done?
    let mut reused = Vec::new();
    let mut todo = Vec::new();
    let mut total_runs = 0;
    for &(i, t) in &jobs {
        let p = &prepared[i];
        let mut done = Vec::new();
        for e in p.scenario.localizers() {
            total_runs += 1;
            let key = RunKey {
                scenario: p.scenario.spec.name.clone(),
                trial: t,
                localizer: e.name.clone(),
            };
            if opts.resume
                && let Some(out) = &opts.out_dir
                && let Some(r) = reuse(out, &key, &config_digest(p, e, opts.master_seed))
            {
                done.push(r);
            }
        }
        if done.len() == p.scenario.localizers().len() {
            reused.extend(done);
        } else {
            todo.push((i, t, done));
        }
    }
    let n_reused = reused.len() + todo.iter().map(|(_, _, d)| d.len()).sum::<usize>();
    reporter.on_event(&RunnerEvent::Planned {
        simulations: todo.len(),
        runs: total_runs,
        reused: n_reused,
    });
    for r in reused
        .iter()
        .chain(todo.iter().flat_map(|(_, _, d)| d.iter()))
    {
        reporter.on_event(&RunnerEvent::RunFinished {
            result: Box::new(r.clone()),
            reused: true,
        });
    }
    if let Some(out) = &opts.out_dir {
        let meta = Meta {
            schema_version: SCHEMA_VERSION,
            locbench_version: env!("CARGO_PKG_VERSION").into(),
            master_seed: opts.master_seed,
            git_revision: git.clone(),
            partition: opts.partition.map(|p| p.to_string()),
            partition_source: opts.partition_source.clone(),
            config_fingerprint: config_fingerprint(prepared, opts.master_seed),
            merged_from_parts: None,
        };
        let path = out.join("meta.json");
        write_atomic(&path, &serde_json::to_vec_pretty(&meta).unwrap_or_default())
            .map_err(io(&path))?;
        let scenarios: Vec<_> = prepared.iter().map(|p| &p.scenario).collect();
        let config = serde_json::json!({"master_seed": opts.master_seed, "partition": meta.partition, "scenarios": scenarios});
        let path = out.join("config.json");
        write_atomic(
            &path,
            &serde_json::to_vec_pretty(&config).unwrap_or_default(),
        )
        .map_err(io(&path))?;
    }
    let cancelled = || {
        opts.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::SeqCst))
    };
    let interrupted = AtomicBool::new(false);
    let fresh: Vec<Result<Vec<RunResult>, RunError>> = todo
        .par_iter()
        .map(|(i, t, done)| {
            // Checked before each simulation: those in flight finish, no new one starts.
            if cancelled() {
                interrupted.store(true, Ordering::SeqCst);
                return Ok(done.clone());
            }
            run_simulation(&prepared[*i], *t, done, opts, reporter)
        })
        .collect();
    let mut runs = reused;
    for f in fresh {
        runs.extend(f?);
    }
    let successes = runs.iter().filter(|r| r.success()).count();
    reporter.on_event(&RunnerEvent::Finished {
        runs: runs.len(),
        successes,
    });
    let mut summary = Summary::from_runs(
        runs,
        opts.master_seed,
        git,
        opts.partition.map(|p| p.to_string()),
    );
    summary.interrupted = interrupted.into_inner();
    if let Some(out) = &opts.out_dir {
        let path = out.join("summary.json");
        write_atomic(
            &path,
            &serde_json::to_vec_pretty(&summary).unwrap_or_default(),
        )
        .map_err(io(&path))?;
    }
    Ok(summary)
}

/// Simulates one (scenario, trial) and replays it into each localizer not already `done`.
fn run_simulation(
    p: &Prepared,
    trial: u32,
    done: &[RunResult],
    opts: &RunOptions,
    reporter: &dyn Reporter,
) -> Result<Vec<RunResult>, RunError> {
    let s = &p.scenario.spec;
    let sim = simulate(p, opts.master_seed, trial);
    reporter.on_event(&RunnerEvent::Simulated {
        scenario: s.name.clone(),
        trial,
        ticks: sim.as_ref().map_or(0, |l| l.ticks.len()),
        error: sim.as_ref().err().map(|e| e.to_string()),
    });
    super::trial_files::write_trial_files(p, trial, &sim, opts)?;
    let events = sim
        .as_ref()
        .map(|l| l.event_descriptions())
        .unwrap_or_default();
    if opts.write_logs
        && let (Some(out), Ok(log)) = (&opts.out_dir, &sim)
    {
        let path = out.join("logs").join(&s.name).join(format!("{trial}.json"));
        let json = serde_json::to_vec(&log.to_json()).unwrap_or_default();
        write_atomic(&path, &json).map_err(io(&path))?;
    }
    let entries: Vec<&LocalizerEntry> = p
        .scenario
        .localizers()
        .iter()
        .filter(|e| !done.iter().any(|d| d.key.localizer == e.name))
        .collect();
    let seed = derive_seed(opts.master_seed, &p.scenario.seed_name, trial, "localizer");
    let record = opts.recording();
    let results: Vec<Result<TrialRun, RunError>> = entries
        .par_iter()
        .map(|e| {
            let key = RunKey {
                scenario: s.name.clone(),
                trial,
                localizer: e.name.clone(),
            };
            let digest = config_digest(p, e, opts.master_seed);
            let (r, steps, track) = match &sim {
                Ok(log) => {
                    let rep = replay_entry(log, e, &key, seed, &s.regions, record);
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
                    (r, rep.steps, rep.track)
                }
                Err(err) => {
                    let r = RunResult::simulation_failed(
                        key,
                        s.task.kind,
                        e.kind(),
                        digest,
                        err.to_string(),
                        &s.criterion,
                    );
                    (r, Vec::new(), Vec::new())
                }
            };
            if let Some(out) = &opts.out_dir {
                write_run(out, &r, &steps, &events, p, opts.write_series)?;
            }
            reporter.on_event(&RunnerEvent::RunFinished {
                result: Box::new(r.clone()),
                reused: false,
            });
            Ok(TrialRun {
                result: r,
                steps,
                track,
            })
        })
        .collect();
    let mut runs = Vec::with_capacity(results.len());
    for r in results {
        runs.push(r?);
    }
    let mut out = done.to_vec();
    out.extend(runs.iter().map(|r| r.result.clone()));
    if let Ok(log) = sim {
        if opts.write_mcap
            && let Some(out) = &opts.out_dir
        {
            super::trial_files::write_bag(out, &log, &runs)?;
        }
        if record.is_some() {
            reporter.on_event(&RunnerEvent::TrialFinished {
                trial: Arc::new(TrialOutcome {
                    scenario: p.scenario.spec.clone(),
                    log,
                    runs,
                    reused: done.to_vec(),
                }),
            });
        }
    }
    Ok(out)
}
