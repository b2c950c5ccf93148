//! The built-in suite on the Apartment, embedded in the binary (`scenarios/scenarios/*.yaml`).

use super::error::SpecError;
use super::load::{LoadedScenario, load_str};
use super::sweep::expand_file_sweeps;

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

/// One built-in scenario by name (its file sweeps not yet expanded).
pub fn builtin(name: &str) -> Option<Result<LoadedScenario, SpecError>> {
    BUILTIN
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(n, text)| load_str(text, &format!("<builtin:{n}>"), None))
}

/// Every built-in scenario with its sweeps expanded: the suite `locbench` runs.
pub fn builtin_suite() -> Result<Vec<LoadedScenario>, String> {
    let mut out = Vec::new();
    for (n, text) in BUILTIN {
        let sc = load_str(text, &format!("<builtin:{n}>"), None).map_err(|e| e.to_string())?;
        out.extend(expand_file_sweeps(sc)?);
    }
    Ok(out)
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
        let suite = builtin_suite().unwrap();
        // crowd expands to four variants.
        assert_eq!(suite.len(), BUILTIN.len() + 3);
        assert!(
            suite
                .iter()
                .any(|s| s.spec.name == "crowd[crowd.people=20]")
        );
    }
}
