//! SIGTERM and SIGINT during `run` and `suite`: the first one stops the runner from starting
//! new simulations (those in flight finish and are written, and so is the summary of what
//! finished, marked `interrupted`), and the process exits 128 + the signal number, as a shell
//! reports a process killed by it (143 for SIGTERM, 130 for SIGINT). Schedulers send SIGTERM
//! before they kill a job at its time limit or on preemption, and `--resume` continues it.
//! A second signal exits at once, for a user who does not want to wait.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::{Context, Result};
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::flag;

/// The flags the signal handlers set.
pub(crate) struct Stop {
    /// Set by either signal; the runner checks it before each simulation.
    pub cancel: Arc<AtomicBool>,
    /// Set by SIGTERM only, to tell the two apart for the exit code.
    term: Arc<AtomicBool>,
}

impl Stop {
    /// Installs the handlers for the rest of the process.
    pub(crate) fn install() -> Result<Stop> {
        let cancel = Arc::new(AtomicBool::new(false));
        let term = Arc::new(AtomicBool::new(false));
        for (sig, code) in [(SIGTERM, 128 + SIGTERM), (SIGINT, 128 + SIGINT)] {
            // Registered before the flag is set, so it only fires on the second signal.
            flag::register_conditional_shutdown(sig, code, Arc::clone(&cancel))
                .context("installing the signal handlers")?;
            flag::register(sig, Arc::clone(&cancel)).context("installing the signal handlers")?;
        }
        flag::register(SIGTERM, Arc::clone(&term)).context("installing the signal handlers")?;
        Ok(Stop { cancel, term })
    }

    /// The error that ends an interrupted run with `finished` runs written to `out`.
    pub(crate) fn interrupted(&self, finished: usize, out: Option<PathBuf>) -> Interrupted {
        let term = self.term.load(Ordering::SeqCst);
        Interrupted {
            signal: if term { "SIGTERM" } else { "SIGINT" },
            code: (128 + if term { SIGTERM } else { SIGINT }) as u8,
            finished,
            out,
        }
    }
}

/// A run stopped by a signal; `main` prints it and exits with `code`.
#[derive(Debug)]
pub(crate) struct Interrupted {
    /// Which signal.
    pub signal: &'static str,
    /// The exit code: 128 + the signal number.
    pub code: u8,
    /// Runs finished (and written).
    pub finished: usize,
    /// The results directory, unless `--no-write`.
    pub out: Option<PathBuf>,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "interrupted by {}: stopped after the runs in flight; {} runs finished",
            self.signal, self.finished
        )?;
        match &self.out {
            Some(out) => write!(
                f,
                " and are in {} (summary.json marked interrupted); the same command with --resume runs the rest",
                out.display()
            ),
            None => write!(f, " (--no-write: nothing was kept)"),
        }
    }
}

impl std::error::Error for Interrupted {}
