//! Replaying a sensor log into an external localizer process: one process per run, scored by
//! the same loop as a built-in localizer, with the process's CPU time as its update cost.

use super::localizer::ExternalLocalizer;
use super::protocol::RunMsg;
use super::spec::ExternalSpec;
use crate::log::SensorLog;
use crate::results::{RunFailure, RunKey};
use crate::runner::evaluate::{Replay, failed_from_start, replay_into};
use crate::spec::RegionSpec;

/// Replays `log` into a fresh process of `spec` for the run `key`. Whatever the process does
/// (crash, hang, garbage, NaN, early exit), this returns a scored replay: the failure names
/// the phase and tick, and the process's last stderr lines come along.
pub fn replay_external(
    log: &SensorLog,
    spec: &ExternalSpec,
    key: &RunKey,
    seed: u64,
    regions: &[RegionSpec],
    record: Option<usize>,
) -> Replay {
    let run = RunMsg {
        scenario: key.scenario.clone(),
        trial: key.trial,
        localizer: key.localizer.clone(),
    };
    let stamps = log.ticks.iter().map(|t| t.t).collect();
    let mut loc = match ExternalLocalizer::spawn(spec, run, &log.map, stamps) {
        Ok(l) => l,
        Err(message) => return failed_from_start(log, RunFailure::External { message }),
    };
    if let Err(message) = loc.handshake(seed, &log.map, log.mount) {
        let mut r = failed_from_start(log, RunFailure::External { message });
        r.stderr_tail = loc.stderr_tail();
        loc.finish();
        return r;
    }
    let mut r = replay_into(log, &mut loc, regions, record);
    // The process's own figures replace the harness's wall-clock ones: CPU time per update
    // (the JSON exchange included, which is part of this localizer's cost) and peak RSS.
    for (step, ms) in r.steps.iter_mut().zip(loc.cpu_ms()) {
        step.update_ms = *ms;
    }
    r.memory_bytes = loc.peak_rss_bytes();
    if let Some(f) = loc.failure() {
        r.failure = Some(RunFailure::External {
            message: f.to_string(),
        });
    }
    if r.failure.is_some() {
        r.stderr_tail = loc.stderr_tail();
    }
    loc.finish();
    r
}
