//! The scorecard's list of trials whose world could not be simulated.

use std::fmt::Write as _;

use crate::results::Summary;

/// The trials whose world could not be simulated, one line each, or nothing.
pub fn simulation_failures(s: &Summary) -> String {
    let failed = s.simulation_failures();
    if failed.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "SIMULATION FAILURES ({} trials; the harness's, not the localizers': left out of every figure)\n",
        failed.len()
    );
    for (scenario, trial, why) in failed {
        let _ = writeln!(
            out,
            "  {scenario} trial {trial} (master seed {}): {why}",
            s.master_seed
        );
    }
    out.push('\n');
    out
}
