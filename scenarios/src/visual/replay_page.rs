//! A replay page: the template `replay.html` (canvas, controls, error plot, the
//! `window.locbench` test hook) with one trial's data filled in. The page is one file that
//! loads nothing: no network, no fonts beyond the browser's generic families.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use super::replay_data::{ReplayData, replay_data};
use crate::events::{Reporter, RunnerEvent, TrialOutcome};
use crate::log::SensorLog;
use crate::report::files::write_atomic;
use crate::report::trial_dir;

/// The page template; the two placeholders below are each in it exactly once.
const TEMPLATE: &str = include_str!("replay.html");
const META_SLOT: &str = "/*LOCBENCH_META*/null";
const BLOB_SLOT: &str = "LOCBENCH_BLOB";

/// The file name of a trial's replay page inside its trial directory.
pub const REPLAY_FILE: &str = "replay.html";

/// Default particles per localizer per frame on a replay page.
pub const DEFAULT_REPLAY_PARTICLES: usize = 200;

/// The page for `data`.
pub fn replay_html(data: &ReplayData) -> String {
    // Inside a <script> element, `<` must never start a tag: `</script>` or `<!--` in an
    // event text would end or break the element. JSON allows the escape anywhere.
    let meta = serde_json::to_string(&data.meta)
        .unwrap_or_else(|_| "null".into())
        .replace('<', "\\u003c");
    // The blob first: base64 never contains the meta slot, while the meta (a localizer or a
    // person named like the blob slot) may contain the blob's.
    TEMPLATE
        .replacen(BLOB_SLOT, &data.blob.encode(), 1)
        .replacen(META_SLOT, &meta, 1)
}

/// Which trials get a replay page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ReplayMode {
    /// None.
    None,
    /// Trials where at least one localizer's run did not succeed (the default: the runs a
    /// regression hunt opens first).
    #[default]
    Failed,
    /// Every trial.
    All,
}

/// A `--replay` value that is none of `none`, `failed`, `all`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected none, failed or all, found {0:?}")]
pub struct ReplayModeError(pub String);

impl std::str::FromStr for ReplayMode {
    type Err = ReplayModeError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "none" => Ok(ReplayMode::None),
            "failed" => Ok(ReplayMode::Failed),
            "all" => Ok(ReplayMode::All),
            other => Err(ReplayModeError(other.to_string())),
        }
    }
}

/// A reporter that writes `runs/<scenario>/<trial>/replay.html` for the trials `mode` picks,
/// as each trial finishes. Write errors are kept and returned by [`ReplayWriter::finish`].
pub struct ReplayWriter {
    out: PathBuf,
    mode: ReplayMode,
    particles: usize,
    written: Mutex<Vec<PathBuf>>,
    errors: Mutex<Vec<String>>,
}

impl ReplayWriter {
    /// Writes into the results directory `out`.
    pub fn new(out: &Path, mode: ReplayMode, particles: usize) -> ReplayWriter {
        ReplayWriter {
            out: out.to_path_buf(),
            mode,
            particles,
            written: Mutex::new(Vec::new()),
            errors: Mutex::new(Vec::new()),
        }
    }

    /// Does `trial` get a page?
    pub fn wants(&self, trial: &TrialOutcome) -> bool {
        match self.mode {
            ReplayMode::None => false,
            ReplayMode::All => true,
            ReplayMode::Failed => {
                trial.runs.iter().any(|r| !r.result.success())
                    || trial.reused.iter().any(|r| !r.success())
            }
        }
    }

    /// Writes the page of one trial; returns its path.
    pub fn write(&self, trial: &TrialOutcome, log: &SensorLog) -> std::io::Result<PathBuf> {
        let dir = trial_dir(&self.out, &trial.scenario.name, trial.trial);
        let path = dir.join(REPLAY_FILE);
        let page = replay_html(&replay_data(trial, log, self.particles));
        write_atomic(&path, page.as_bytes())?;
        Ok(path)
    }

    /// The pages written (sorted) and the errors met, in the order they happened.
    pub fn finish(&self) -> (Vec<PathBuf>, Vec<String>) {
        let mut w = self.written.lock().map(|w| w.clone()).unwrap_or_default();
        w.sort();
        let e = self.errors.lock().map(|e| e.clone()).unwrap_or_default();
        (w, e)
    }
}

impl Reporter for ReplayWriter {
    fn on_event(&self, event: &RunnerEvent) {
        let RunnerEvent::TrialFinished { trial } = event else {
            return;
        };
        let dir = trial_dir(&self.out, &trial.scenario.name, trial.trial);
        let (true, Ok(log)) = (self.wants(trial), &trial.log) else {
            // A page left by an earlier run into this directory (another seed, another
            // configuration) must not be linked beside these scores.
            let _ = std::fs::remove_file(dir.join(REPLAY_FILE));
            return;
        };
        match self.write(trial, log) {
            Ok(p) => {
                if let Ok(mut w) = self.written.lock() {
                    w.push(p);
                }
            }
            Err(e) => {
                if let Ok(mut errs) = self.errors.lock() {
                    errs.push(format!("{}: {e}", dir.join(REPLAY_FILE).display()));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::visual::blob::Blob;

    /// A name that looks like the blob's slot, or that would close the script element, must
    /// not move the data or break the page: the meta is filled last and escaped.
    #[test]
    fn hostile_names_neither_take_the_data_slot_nor_close_the_script() {
        let mut blob = Blob::new();
        blob.u8("x", &[1, 2, 3]);
        let data = ReplayData {
            meta: serde_json::json!({"localizers": [{"name": "LOCBENCH_BLOB</script><!--"}]}),
            blob,
        };
        let page = replay_html(&data);
        let scripts = TEMPLATE.matches("</script>").count();
        assert_eq!(
            page.matches("</script>").count(),
            scripts,
            "no element closed early"
        );
        assert!(
            page.contains(&format!(">{}<", data.blob.encode())),
            "the data is in its slot"
        );
        assert!(
            page.contains("LOCBENCH_BLOB\\u003c/script>\\u003c!--"),
            "the name, escaped"
        );
        assert!(!page.contains("/*LOCBENCH_META*/null"));
    }
}
