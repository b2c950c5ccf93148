//! `--nav2-params FILE`: an AMCL localizer named `nav2`, configured from a Nav2 parameter file,
//! added to every scenario; and printing the notes of the Nav2 files read (once each).

use std::path::Path;

use anyhow::{Context, Result};
use localizers::LocalizerSpec;
use scenarios::spec::{LoadedScenario, LocalizerEntry, read_nav2_params};
use scenarios::suite::add_localizers;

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
    let entry = LocalizerEntry::builtin(
        NAV2_LOCALIZER,
        LocalizerSpec::Nav2Amcl(params.config.clone()),
    );
    for s in scenarios.iter_mut() {
        add_localizers(s, std::slice::from_ref(&entry), false).with_context(|| {
            format!(
                "{}: --nav2-params adds a localizer named `{NAV2_LOCALIZER}`",
                s.source
            )
        })?;
    }
    Ok(())
}
