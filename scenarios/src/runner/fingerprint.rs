//! The configuration fingerprint of a whole (possibly partitioned) run, recorded in
//! `meta.json` as `config_fingerprint`.
//!
//! It hashes the effective configuration of every scenario of the run, not only the runs of
//! one part, so every part of one job carries the same fingerprint and `locbench merge` can
//! tell parts of one job from parts of two. It leaves out what does not change a result:
//! the partition itself, the scenario files' paths (array tasks may see the same file under
//! different mount points) and the order the files were named in.

use super::prepare::Prepared;
use crate::results::SCHEMA_VERSION;
use crate::seed::stable_hash;

/// `stable_hash` of the schema version, the master seed and, sorted, each scenario variant's
/// seed name and effective specification (as JSON), as 16 hex digits.
pub fn config_fingerprint(prepared: &[Prepared], master_seed: u64) -> String {
    let mut scenarios: Vec<String> = prepared
        .iter()
        .map(|p| format!("{}\u{1f}{}", p.scenario.seed_name, p.config_json.spec))
        .collect();
    scenarios.sort();
    let head = [SCHEMA_VERSION.to_string(), master_seed.to_string()];
    let parts: Vec<&str> = head
        .iter()
        .chain(scenarios.iter())
        .map(String::as_str)
        .collect();
    format!("{:016x}", stable_hash(&parts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner::prepare;
    use crate::spec::load_str;

    const A: &str = r#"
name: a
trials: 2
duration_s: 4
route: {waypoints: [[2.0, 3.0], [3.75, 3.2]]}
task: {type: tracking}
localizers: [{name: mcl, spec: {type: mcl, max_particles: 100}}]
"#;

    fn prep(text: &str, source: &str) -> Prepared {
        prepare(&load_str(text, source, None).expect("valid")).expect("prepares")
    }

    #[test]
    fn depends_on_the_configuration_not_on_paths_or_order() {
        let a = prep(A, "/scratch/1/a.yaml");
        let b = prep(&A.replace("name: a", "name: b"), "b.yaml");
        let base = config_fingerprint(&[a.clone(), b.clone()], 1);
        assert_eq!(base.len(), 16);
        // The same files seen under another path, named in the other order.
        let a_elsewhere = prep(A, "/mnt/other/a.yaml");
        assert_eq!(config_fingerprint(&[b.clone(), a_elsewhere], 1), base);
        // Another seed, another parameter, another scenario set: another fingerprint.
        assert_ne!(config_fingerprint(&[a.clone(), b.clone()], 2), base);
        let a200 = prep(
            &A.replace("max_particles: 100", "max_particles: 200"),
            "a.yaml",
        );
        assert_ne!(config_fingerprint(&[a200, b.clone()], 1), base);
        assert_ne!(config_fingerprint(&[a], 1), base);
    }
}
