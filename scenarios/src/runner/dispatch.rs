//! One run of one localizer entry on a log, whatever the localizer's source: a built-in spec,
//! an external process or a factory registered from Rust. Every path ends in the same replay
//! loop and the same scoring, so the scores of all three mean the same thing.

use std::panic::{AssertUnwindSafe, catch_unwind};

use super::evaluate::{Replay, failed_from_start, replay, replay_built};
use crate::external::replay_external;
use crate::log::SensorLog;
use crate::results::RunFailure;
use crate::results::RunKey;
use crate::spec::{LocalizerEntry, LocalizerSource, RegionSpec};
use crate::suite::LocalizerContext;

/// Replays `log` into the localizer `entry` describes, for the run `key`, seeded by `seed`;
/// `record: Some(cap)` keeps its track with at most `cap` particles per tick.
pub fn replay_entry(
    log: &SensorLog,
    entry: &LocalizerEntry,
    key: &RunKey,
    seed: u64,
    regions: &[RegionSpec],
    record: Option<usize>,
) -> Replay {
    match entry.source() {
        Some(LocalizerSource::Builtin(spec)) => replay(log, spec, seed, regions, record),
        Some(LocalizerSource::External(spec)) => {
            replay_external(log, spec, key, seed, regions, record)
        }
        Some(LocalizerSource::Custom(custom)) => {
            let ctx = LocalizerContext {
                map: log.map.clone(),
                mount: log.mount,
                seed,
                run: key.clone(),
            };
            let built = catch_unwind(AssertUnwindSafe(|| custom.build(&ctx)));
            replay_built(log, built, regions, record)
        }
        None => failed_from_start(
            log,
            RunFailure::BuildFailed {
                message: "the entry names no single localizer (exactly one of spec, external, \
                          custom)"
                    .into(),
            },
        ),
    }
}
