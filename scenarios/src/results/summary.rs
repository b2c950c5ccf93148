//! `summary.json`: every run's scores plus the per-(scenario, localizer) aggregates across
//! seeds. The schema is versioned (`schema_version`); a reader refuses a version it does not
//! know. Field units are in the names (`_s`, `_m`, `_deg`, `_ms`).
//!
//! Schema 3 (2 stored a run's `failure` and `simulation_failure` as bare text, read as their
//! `unclassified` kinds; 1 counted scans as steps and is refused):
//! - `schema_version` (3), `locbench_version`, `master_seed`, `git_revision` ("unknown" when
//!   not in a git checkout), `partition` (e.g. `hash:1/4`, or null for a whole run),
//!   `interrupted` (only present, as `true`, when a signal stopped the run early);
//! - `runs`: [`RunResult`]s sorted by key;
//! - `aggregates`: [`Aggregate`]s sorted by (scenario, localizer order of first appearance).

use super::read_error::SummaryReadError;
use serde::{Deserialize, Serialize};

use super::aggregate::{Aggregate, aggregate};
use super::run::RunResult;

/// The schema version this build writes.
pub const SCHEMA_VERSION: u32 = 3;

/// The schema versions this build reads: its own, and 2 (whose runs' failures are text).
pub const READABLE_SCHEMA_VERSIONS: [u32; 2] = [2, SCHEMA_VERSION];

/// The whole `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Schema version ([`SCHEMA_VERSION`]).
    pub schema_version: u32,
    /// Version of locbench that wrote it.
    pub locbench_version: String,
    /// The master seed every stream is derived from.
    pub master_seed: u64,
    /// `git rev-parse HEAD` of the checkout, or "unknown".
    pub git_revision: String,
    /// The partition this summary covers (`hash:M/N`), `None` for a whole or merged run.
    pub partition: Option<String>,
    /// True when the run was stopped (SIGTERM, SIGINT) before every simulation ran: the
    /// summary holds only the runs that finished, and `--resume` completes it. Absent (false)
    /// in a complete summary.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub interrupted: bool,
    /// Every run, sorted by key.
    pub runs: Vec<RunResult>,
    /// Aggregates across seeds.
    pub aggregates: Vec<Aggregate>,
}

impl Summary {
    /// Builds a summary from runs in any order: runs are sorted by key and aggregated per
    /// (scenario, localizer), so the same set of runs always gives the same summary.
    pub fn from_runs(
        mut runs: Vec<RunResult>,
        master_seed: u64,
        git_revision: String,
        partition: Option<String>,
    ) -> Summary {
        runs.sort_by(|a, b| a.key.cmp(&b.key));
        let mut groups: Vec<(String, String)> = runs
            .iter()
            .map(|r| (r.key.scenario.clone(), r.key.localizer.clone()))
            .collect();
        groups.sort();
        groups.dedup();
        let aggregates = groups
            .iter()
            .map(|(s, l)| {
                let rs: Vec<&RunResult> = runs
                    .iter()
                    .filter(|r| &r.key.scenario == s && &r.key.localizer == l)
                    .collect();
                aggregate(&rs)
            })
            .collect();
        Summary {
            schema_version: SCHEMA_VERSION,
            locbench_version: env!("CARGO_PKG_VERSION").to_string(),
            master_seed,
            git_revision,
            partition,
            interrupted: false,
            runs,
            aggregates,
        }
    }

    /// The summary with every wall-clock figure cleared: two runs of the same configuration
    /// compare equal on this view whatever the machine, thread count or partitioning.
    pub fn without_timing(&self) -> Summary {
        let runs = self.runs.iter().map(RunResult::without_timing).collect();
        let mut s = Summary::from_runs(runs, self.master_seed, self.git_revision.clone(), None);
        s.locbench_version = self.locbench_version.clone();
        s
    }

    /// The `schema_version` of a `summary.json`'s text, without reading the rest.
    pub fn schema_version_of(text: &str) -> Result<u32, serde_json::Error> {
        #[derive(Deserialize)]
        struct Version {
            schema_version: u32,
        }
        serde_json::from_str::<Version>(text).map(|v| v.schema_version)
    }

    /// Parses a `summary.json` of this build's schema ([`SCHEMA_VERSION`]; `file` names it in
    /// errors), refusing other versions: what `merge`, `report` and `--resume` need, since
    /// they write the result back.
    pub fn from_json(text: &str, file: &str) -> Result<Summary, SummaryReadError> {
        Self::from_json_of(text, file, &[SCHEMA_VERSION])
    }

    /// Parses a `summary.json` of any schema in [`READABLE_SCHEMA_VERSIONS`], for readers that
    /// only compare (a baseline written by an older build).
    pub fn from_json_readable(text: &str, file: &str) -> Result<Summary, SummaryReadError> {
        Self::from_json_of(text, file, &READABLE_SCHEMA_VERSIONS)
    }

    fn from_json_of(text: &str, file: &str, versions: &[u32]) -> Result<Summary, SummaryReadError> {
        let version =
            Summary::schema_version_of(text).map_err(|e| SummaryReadError::NotASummary {
                file: file.into(),
                reason: e.to_string(),
            })?;
        if !versions.contains(&version) {
            return Err(SummaryReadError::Version {
                file: file.into(),
                found: version,
                expected: SCHEMA_VERSION,
            });
        }
        serde_json::from_str(text).map_err(|e| SummaryReadError::Malformed {
            file: file.into(),
            reason: e.to_string(),
        })
    }

    /// The trials whose world could not be simulated, once each, in run order:
    /// (scenario, trial, why).
    pub fn simulation_failures(&self) -> Vec<(&str, u32, &str)> {
        let mut out: Vec<(&str, u32, &str)> = Vec::new();
        for r in &self.runs {
            if let Some(why) = &r.simulation_failure
                && !out
                    .iter()
                    .any(|(sc, t, _)| *sc == r.key.scenario && *t == r.key.trial)
            {
                out.push((&r.key.scenario, r.key.trial, &why.message));
            }
        }
        out
    }

    /// The aggregate of `(scenario, localizer)`, if present.
    pub fn aggregate(&self, scenario: &str, localizer: &str) -> Option<&Aggregate> {
        self.aggregates
            .iter()
            .find(|a| a.scenario == scenario && a.localizer == localizer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `merge`, `report` and `--resume` write what they read back, so they read only this
    /// schema; `compare` also reads schema 2 (whose failures are text). When schema 2 became
    /// readable for `compare`, `merge` took schema 2 parts too and wrote a mixed directory.
    #[test]
    fn only_compare_reads_an_older_schema() {
        let s = Summary::from_runs(Vec::new(), 1, "r".into(), None);
        let mut v = serde_json::to_value(&s).unwrap();
        v["schema_version"] = serde_json::json!(2);
        let old = v.to_string();
        assert!(matches!(
            Summary::from_json(&old, "old.json"),
            Err(SummaryReadError::Version { found: 2, .. })
        ));
        assert_eq!(
            Summary::from_json_readable(&old, "old.json")
                .unwrap()
                .schema_version,
            2
        );
        v["schema_version"] = serde_json::json!(1);
        assert!(Summary::from_json_readable(&v.to_string(), "older.json").is_err());
    }
}
