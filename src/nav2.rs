//! `--nav2-params FILE`: an AMCL localizer named `nav2`, configured from a Nav2 parameter file,
//! added to every scenario; and printing the notes of the Nav2 files read (once each).

use std::path::Path;

use anyhow::{Result, bail};
use localizers::LocalizerSpec;
use scenarios::spec::{LoadedScenario, LocalizerEntry, read_nav2_params};

/// The name of the localizer `--nav2-params` adds.
pub(crate) const NAV2_LOCALIZER: &str = "nav2";

/// Prints each distinct note once, in order, to stderr (stdout carries the scorecard).
pub(crate) fn print_notes(notes: &[String]) {
    let mut seen = std::collections::HashSet::new();
    for n in notes {
        if seen.insert(n.as_str()) {
            eprintln!("note: {n}");
        }
    }
}

/// Reads `file` and appends the `nav2` localizer to every scenario; refuses a scenario that
/// already has a localizer of that name.
pub(crate) fn add_nav2_localizer(scenarios: &mut [LoadedScenario], file: &Path) -> Result<()> {
    let params = read_nav2_params(file)?;
    print_notes(&params.note_lines());
    for s in scenarios.iter_mut() {
        let list = s.spec.localizers.get_or_insert_with(Vec::new);
        if list.iter().any(|l| l.name == NAV2_LOCALIZER) {
            bail!(
                "{}: already has a localizer named `{NAV2_LOCALIZER}`; --nav2-params adds one of that name",
                s.source
            );
        }
        list.push(LocalizerEntry {
            name: NAV2_LOCALIZER.into(),
            spec: LocalizerSpec::Nav2Amcl(params.config.clone()),
        });
    }
    Ok(())
}
