//! `--partition hash:M/N`: run a stable share of the simulations, as cargo-nextest does.
//! A simulation (scenario variant, trial) belongs to part `M` (1-based) of `N` when
//! `stable_hash(scenario, trial) % N == M - 1`; all its localizers run in the same part, so
//! each log is simulated once. The parts of a sweep are disjoint and cover it.

use super::key::RunKey;

/// A `--partition` value that is not `hash:M/N` with 1 <= M <= N.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("--partition {given:?}: expected hash:M/N with 1 <= M <= N (e.g. hash:1/4), or env")]
pub struct PartitionParseError {
    /// The value given.
    pub given: String,
}

/// One share of a partitioned run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Partition {
    /// Part number, 1-based.
    pub index: u32,
    /// Number of parts.
    pub count: u32,
}

impl Partition {
    /// Parses `hash:M/N` with 1 <= M <= N.
    pub fn parse(s: &str) -> Result<Partition, PartitionParseError> {
        let bad = || PartitionParseError {
            given: s.to_string(),
        };
        let rest = s.strip_prefix("hash:").ok_or_else(bad)?;
        let (m, n) = rest.split_once('/').ok_or_else(bad)?;
        let index: u32 = m.trim().parse().map_err(|_| bad())?;
        let count: u32 = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Partition { index, count })
    }

    /// Whether simulation `(scenario, trial)` is in this part.
    pub fn contains(&self, scenario: &str, trial: u32) -> bool {
        let key = RunKey {
            scenario: scenario.to_string(),
            trial,
            localizer: String::new(),
        };
        key.simulation_hash() % u64::from(self.count) == u64::from(self.index - 1)
    }
}

impl std::fmt::Display for Partition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "hash:{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_refuses() {
        assert_eq!(
            Partition::parse("hash:2/3"),
            Ok(Partition { index: 2, count: 3 })
        );
        for bad in ["hash:0/3", "hash:4/3", "count:1/2", "hash:1", "hash:a/b"] {
            assert!(Partition::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(
            Partition::parse("hash:1/4").unwrap().to_string(),
            "hash:1/4"
        );
    }

    #[test]
    fn parts_are_disjoint_and_cover_everything() {
        let parts: Vec<_> = (1..=3).map(|m| Partition { index: m, count: 3 }).collect();
        let mut sizes = [0; 3];
        for s in ["tracking", "global", "kidnapped", "crowd[crowd.people=5]"] {
            for t in 0..25 {
                let owners: Vec<_> = parts.iter().filter(|p| p.contains(s, t)).collect();
                assert_eq!(owners.len(), 1, "{s}/{t}");
                sizes[(owners[0].index - 1) as usize] += 1;
            }
        }
        // 100 simulations over 3 parts: a stable hash spreads them (each part gets some).
        assert!(sizes.iter().all(|&n| n > 15), "{sizes:?}");
    }
}
