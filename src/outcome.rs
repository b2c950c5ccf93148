//! How a command ended, and the one table of exit codes the command line answers with:
//!
//! | code | meaning |
//! |---|---|
//! | 0 | success |
//! | 1 | the command ran and found a failure: a regression (`compare`), or trials that could not be simulated (without `--allow-sim-failures`) |
//! | 2 | bad input or an error: nothing, or not all, could be done |
//! | 128 + n | a run stopped by signal n (130 SIGINT, 143 SIGTERM), what finished kept |
//!
//! Commands return an [`Outcome`] or an error; only [`exit_code`] turns them into a code.

use std::process::ExitCode;

use crate::signals::Interrupted;

/// A command that ran to its end.
pub(crate) enum Outcome {
    /// Everything asked for was done and nothing failed.
    Success,
    /// `compare` found regressions (printed with the comparison).
    Regressions,
    /// This many trials could not be simulated; their runs are in no score.
    SimulationFailures(usize),
}

/// An error the command has already printed in the form the user asked for (JSON on stderr
/// with `--json`): exit code 2, nothing printed again.
#[derive(Debug)]
pub(crate) struct Reported;

impl std::fmt::Display for Reported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the error was reported above")
    }
}

impl std::error::Error for Reported {}

/// The exit code of a command's result, after printing what the user needs on stderr.
pub(crate) fn exit_code(result: anyhow::Result<Outcome>) -> ExitCode {
    match result {
        Ok(Outcome::Success) => ExitCode::SUCCESS,
        // The comparison itself is printed by `compare`; its verdict is the code.
        Ok(Outcome::Regressions) => ExitCode::from(1),
        Ok(Outcome::SimulationFailures(n)) => {
            eprintln!(
                "error: {n} trials could not be simulated (listed above; their runs are left out \
                 of every score); pass --allow-sim-failures to accept that"
            );
            ExitCode::from(1)
        }
        Err(e) => {
            if e.downcast_ref::<Reported>().is_some() {
                return ExitCode::from(2);
            }
            if let Some(i) = e.downcast_ref::<Interrupted>() {
                eprintln!("{i}");
                return ExitCode::from(i.code);
            }
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
