//! The identity of a run: (scenario variant, trial, localizer).

use serde::{Deserialize, Serialize};

use crate::seed::stable_hash;

/// The identity of a run. Its string form `scenario/trial/localizer` names its directory.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct RunKey {
    /// Scenario variant name (a sweep adds `[key=value,...]`).
    pub scenario: String,
    /// Trial index (0-based).
    pub trial: u32,
    /// Localizer label (a sweep adds `[key=value,...]`).
    pub localizer: String,
}

impl RunKey {
    /// `scenario/trial/localizer`.
    pub fn path(&self) -> String {
        format!("{}/{}/{}", self.scenario, self.trial, self.localizer)
    }

    /// The simulation this run replays: every localizer of a (scenario, trial) shares it,
    /// so partitions are cut along simulations (see [`super::Partition`]).
    pub fn simulation_hash(&self) -> u64 {
        stable_hash(&[&self.scenario, &self.trial.to_string()])
    }
}
