//! `--partition`: a share given as `hash:M/N`, or `env`, read from the variables the
//! scheduler running this process exported. This is the one place that reads the real
//! environment; the library takes it as a map.

use std::collections::BTreeMap;

use anyhow::{Result, bail};
use scenarios::results::{Partition, PartitionSource};
use scenarios::runner::from_env;

/// The partition to run and where it came from; `None` for the whole run.
pub(crate) fn resolve(
    partition: Option<&str>,
    count: Option<u32>,
) -> Result<Option<(Partition, PartitionSource)>> {
    match (partition, count) {
        (None, None) => Ok(None),
        (Some("env"), count) => {
            // Lossy, so a garbled value is refused as "not an integer" instead of looking unset.
            let env: BTreeMap<String, String> = std::env::vars_os()
                .map(|(k, v)| {
                    (
                        k.to_string_lossy().into_owned(),
                        v.to_string_lossy().into_owned(),
                    )
                })
                .collect();
            Ok(Some(from_env(&env, count)?))
        }
        (_, Some(n)) => {
            bail!(
                "--partition-count {n} only goes with --partition env (hash:M/N carries its own count)"
            )
        }
        (Some(s), None) => {
            let p = Partition::parse(s).map_err(anyhow::Error::msg)?;
            Ok(Some((p, PartitionSource::argument())))
        }
    }
}
