//! The built-in suite on the Apartment, embedded in the binary (`scenarios/scenarios/*.yaml`).

use super::error::SpecError;
use super::load::{LoadedScenario, load_str};
use super::sweep::expand_file_sweeps;
use super::sweep_error::SweepError;

/// The built-in scenario files, in suite order.
pub const BUILTIN: &[(&str, &str)] = &[
    ("tracking", include_str!("../../scenarios/tracking.yaml")),
    ("global", include_str!("../../scenarios/global.yaml")),
    ("kidnapped", include_str!("../../scenarios/kidnapped.yaml")),
    (
        "twin_rooms",
        include_str!("../../scenarios/twin_rooms.yaml"),
    ),
    (
        "twin_rooms_mirrored",
        include_str!("../../scenarios/twin_rooms_mirrored.yaml"),
    ),
    (
        "twin_rooms_translated",
        include_str!("../../scenarios/twin_rooms_translated.yaml"),
    ),
    ("crowd", include_str!("../../scenarios/crowd.yaml")),
    (
        "door_closed_in_world",
        include_str!("../../scenarios/door_closed_in_world.yaml"),
    ),
    (
        "door_open_in_world",
        include_str!("../../scenarios/door_open_in_world.yaml"),
    ),
    ("events", include_str!("../../scenarios/events.yaml")),
    ("slip", include_str!("../../scenarios/slip.yaml")),
    ("long_run", include_str!("../../scenarios/long_run.yaml")),
    (
        "blind_detector",
        include_str!("../../scenarios/blind_detector.yaml"),
    ),
];

/// The `chapter` set: the reference chapter's measured claims under its conditions
/// (`locbench suite --only chapter`), not part of the default suite.
pub const CHAPTER: &[(&str, &str)] = &[
    (
        "chapter_kidnap",
        include_str!("../../scenarios/chapter_kidnap.yaml"),
    ),
    (
        "chapter_grid",
        include_str!("../../scenarios/chapter_grid.yaml"),
    ),
    (
        "chapter_twins",
        include_str!("../../scenarios/chapter_twins.yaml"),
    ),
];

/// One built-in scenario by name, of the suite or of a set (its file sweeps not yet
/// expanded).
pub fn builtin(name: &str) -> Option<Result<LoadedScenario, SpecError>> {
    BUILTIN
        .iter()
        .chain(CHAPTER)
        .find(|(n, _)| *n == name)
        .map(|(n, text)| load_str(text, &format!("<builtin:{n}>"), None))
}

fn expanded(files: &[(&str, &str)]) -> Result<Vec<LoadedScenario>, SweepError> {
    let mut out = Vec::new();
    for (n, text) in files {
        let sc =
            load_str(text, &format!("<builtin:{n}>"), None).map_err(|e| SweepError::Builtin {
                name: (*n).to_string(),
                source: Box::new(e),
            })?;
        out.extend(expand_file_sweeps(sc)?);
    }
    Ok(out)
}

/// Every built-in scenario of the default suite with its sweeps expanded: the suite
/// `locbench` runs.
pub fn builtin_suite() -> Result<Vec<LoadedScenario>, SweepError> {
    expanded(BUILTIN)
}

/// The default suite and the sets beside it (`chapter`), sweeps expanded: what `--only`
/// chooses from.
pub fn builtin_all() -> Result<Vec<LoadedScenario>, SweepError> {
    let mut all = expanded(BUILTIN)?;
    all.extend(expanded(CHAPTER)?);
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_parses_and_names_match_files() {
        for (n, _) in BUILTIN {
            let sc = builtin(n).unwrap().unwrap_or_else(|e| panic!("{n}: {e}"));
            assert_eq!(&sc.spec.name, n);
        }
        for (n, _) in CHAPTER {
            let sc = builtin(n).unwrap().unwrap_or_else(|e| panic!("{n}: {e}"));
            assert_eq!(&sc.spec.name, n);
        }
        let suite = builtin_suite().unwrap();
        // crowd expands to four variants.
        assert_eq!(suite.len(), BUILTIN.len() + 3);
        assert!(suite.iter().all(|s| !s.spec.name.starts_with("chapter")));
        // The chapter set: the kidnaps, the grid at four cell sizes, MCL at four tempering
        // exponents (localizer sweeps: one scenario, four labels).
        let chapter: Vec<LoadedScenario> = builtin_all()
            .unwrap()
            .into_iter()
            .filter(|s| s.spec.name.starts_with("chapter"))
            .collect();
        assert_eq!(chapter.len(), 3);
        // What the CLI checks again before running, sweep variants' labelled names included
        // (the check once refused `crowd[crowd.people=0]` and with it the default suite).
        for sc in builtin_all().unwrap() {
            sc.validate()
                .unwrap_or_else(|e| panic!("{}: {e}", sc.spec.name));
        }
        let labels = |i: usize| -> Vec<String> {
            chapter[i]
                .localizers()
                .iter()
                .map(|l| l.name.clone())
                .collect()
        };
        assert_eq!(labels(0), ["mcl", "amcl"]);
        assert_eq!(labels(1).len(), 4, "{:?}", labels(1));
        assert!(
            labels(2).contains(&"mcl[kappa=30]".to_string()),
            "{:?}",
            labels(2)
        );
    }
}
