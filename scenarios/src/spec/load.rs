//! Loading a scenario file: parse, resolve relative paths against the file's directory,
//! check that named files exist, fill the default localizers, validate the values.

use std::path::{Path, PathBuf};

use super::error::{At, SpecError, invalid};
use super::localizer_entry::LocalizerEntry;
use super::locate::locate;
use super::scenario::ScenarioSpec;
use super::types::MapSource;
use super::validate::validate_values;

/// The suite's standard localizers, used by every scenario that names none.
const DEFAULT_LOCALIZERS: &str = include_str!("../../scenarios/localizers.yaml");

/// A scenario ready for the runner: values valid, paths absolute, localizers filled in.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LoadedScenario {
    /// Where it came from (a path, or `<builtin:name>`), for error messages.
    pub source: String,
    /// The name seeds are derived from: the scenario's own name, shared by all its sweep
    /// variants so that variants replay the same world streams (paired across the sweep).
    pub seed_name: String,
    /// The scenario; `localizers` is always `Some`.
    pub spec: ScenarioSpec,
    /// The file's text, when it came from one: later checks (`prepare`) locate their errors
    /// in it ([`LoadedScenario::locate_error`]).
    #[serde(skip)]
    pub text: Option<std::sync::Arc<str>>,
}

impl LoadedScenario {
    /// The localizers (never empty after loading).
    pub fn localizers(&self) -> &[LocalizerEntry] {
        self.spec.localizers.as_deref().unwrap_or(&[])
    }

    /// Points an error of a later check that names its field but not its line at the
    /// field's value in the scenario's text (unchanged when there is no text or no such
    /// field).
    pub fn locate_error(&self, e: SpecError) -> SpecError {
        match &self.text {
            Some(t) => located(e, t),
            None => e,
        }
    }

    /// Checks its values again (after `--set`, `--nav2-params` or another change made after
    /// loading). A sweep variant's name carries its label (`crowd[crowd.people=5]`), which
    /// run keys allow and a file's `name` does not: the check reads the scenario's own name.
    pub fn validate(&self) -> Result<(), SpecError> {
        let mut check = self.spec.clone();
        check.name = self.seed_name.clone();
        validate_values(&check, &self.source).map_err(|e| self.locate_error(e))
    }

    /// What its built-in localizers' legitimate but surprising values mean, one line each
    /// (`recovery_alpha_fast == recovery_alpha_slow`: a blind detector), for the CLI to print.
    pub fn localizer_notes(&self) -> Vec<String> {
        self.localizers()
            .iter()
            .filter_map(|l| l.spec.as_ref().map(|s| (l, s.notes())))
            .flat_map(|(l, notes)| {
                notes
                    .into_iter()
                    .map(move |n| format!("{}: localizer {}: {n}", self.spec.name, l.name))
            })
            .collect()
    }
}

/// The standard localizer set.
pub fn default_localizers() -> Vec<LocalizerEntry> {
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct File {
        localizers: Vec<LocalizerEntry>,
    }
    // The embedded file is part of the build; a test pins that it parses.
    let Ok(mut f) = serde_saphyr::from_str::<File>(DEFAULT_LOCALIZERS) else {
        return Vec::new();
    };
    for e in &mut f.localizers {
        if let Some(b) = e.pending.take() {
            let Ok((spec, _)) = b.resolve(None) else {
                return Vec::new();
            };
            e.spec = Some(spec);
        }
    }
    f.localizers
}

fn resolve(base: Option<&Path>, p: &Path) -> PathBuf {
    match base {
        Some(b) if p.is_relative() => b.join(p),
        _ => p.to_path_buf(),
    }
}

/// Finishes a parsed scenario: relative paths resolved against `base` (the file's directory),
/// missing files refused, default localizers filled in, values validated.
pub fn finish(
    mut spec: ScenarioSpec,
    source: &str,
    base: Option<&Path>,
) -> Result<LoadedScenario, SpecError> {
    let missing = |field: &str, p: &Path| {
        invalid(
            source,
            At::default(),
            field,
            "an existing file",
            format!("{} (no such file)", p.display()),
        )
    };
    match &mut spec.map {
        MapSource::Apartment => {}
        MapSource::File(p) | MapSource::Ros(p) => {
            *p = resolve(base, p);
            if !p.is_file() {
                return Err(missing("map", p));
            }
        }
    }
    if let Some(u) = &mut spec.robot.urdf {
        *u = resolve(base, u);
        if !u.is_file() {
            return Err(missing("robot.urdf", u));
        }
    }
    if spec.localizers.is_none() {
        spec.localizers = Some(default_localizers());
    }
    // A spec deserialized by the caller may hold localizer specs still to be read; those the
    // parse of a file read already are gone from `pending`, so this reads nothing twice.
    spec.resolve_localizers(base).map_err(|(i, _, l)| {
        let at = l.detail.as_ref().map_or(At::default(), |d| At::from(d.at));
        let inner = l
            .detail
            .map(|d| format!(".{}", d.inner_path))
            .unwrap_or_default();
        invalid(
            source,
            at,
            &format!("localizers[{i}].spec{inner}"),
            "a localizer spec that reads",
            l.message,
        )
    })?;
    validate_values(&spec, source)?;
    for (i, l) in spec.localizers.iter_mut().flatten().enumerate() {
        if let Some(x) = &mut l.external {
            // A process runs in the scenario file's directory unless told otherwise, so a
            // command like `[python3, my_loc.py]` finds the script beside the scenario.
            x.cwd = match (&x.cwd, base) {
                (Some(d), _) => Some(resolve(base, d)),
                (None, Some(b)) if !b.as_os_str().is_empty() => Some(b.to_path_buf()),
                (None, _) => None,
            };
            if let Err(why) = x.resolve_program() {
                return Err(invalid(
                    source,
                    At::default(),
                    &format!("localizers[{i}].external.command"),
                    "a program that exists",
                    why.to_string(),
                ));
            }
        }
    }
    Ok(LoadedScenario {
        source: source.to_string(),
        seed_name: spec.name.clone(),
        spec,
        text: None,
    })
}

/// Loads a scenario file. Relative paths, a localizer's `nav2_params` among them, resolve
/// against the file's directory.
pub fn load_file(path: &Path) -> Result<LoadedScenario, SpecError> {
    load_file_noted(path).map(|(s, _)| s)
}

/// [`load_file`], also returning the notes of the Nav2 parameter files its localizers read
/// (parameters accepted without effect here, and why), for the caller to print.
pub fn load_file_noted(path: &Path) -> Result<(LoadedScenario, Vec<String>), SpecError> {
    let text = std::fs::read_to_string(path).map_err(|error| SpecError::Io {
        file: path.to_path_buf(),
        error,
    })?;
    let source = path.display().to_string();
    let (spec, notes) = ScenarioSpec::from_yaml_str_in(&text, &source, path.parent())?;
    let mut loaded = finish(spec, &source, path.parent()).map_err(|e| located(e, &text))?;
    loaded.text = Some(text.into());
    Ok((loaded, notes))
}

/// Loads a scenario from text (`source` names it; relative paths resolve against `base`).
pub fn load_str(
    text: &str,
    source: &str,
    base: Option<&Path>,
) -> Result<LoadedScenario, SpecError> {
    let (spec, _) = ScenarioSpec::from_yaml_str_in(text, source, base)?;
    let mut loaded = finish(spec, source, base).map_err(|e| located(e, text))?;
    loaded.text = Some(text.into());
    Ok(loaded)
}

/// Points a validation error that knows its field but not its line at the field's value in
/// `text` (validation runs on the parsed scenario, whose values lost their locations).
fn located(e: SpecError, text: &str) -> SpecError {
    match e {
        SpecError::Invalid {
            file,
            line: 0,
            field,
            expected,
            found,
            ..
        } => {
            // `z_hit + z_short + z_max + z_rand`: a sum of parameters, located at its first
            // term; the others may be defaults, so no note either way.
            let (path, sum) = match field.split_once(" + ") {
                Some((first, _)) => (first.to_string(), true),
                None => (field.clone(), false),
            };
            let l = locate(text, &path).map(|mut l| {
                l.exact |= sum;
                l
            });
            let at = l.map(|l| At::from(l.at)).unwrap_or_default();
            SpecError::Invalid {
                file,
                line: at.line,
                column: at.column,
                field,
                expected,
                found: match l {
                    Some(l) if !l.exact => format!(
                        "{found} (not in this file: a default or a value read from elsewhere)"
                    ),
                    _ => found,
                },
            }
        }
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_localizers_parse_and_are_distinct() {
        let l = default_localizers();
        assert!(l.len() >= 3, "{l:?}");
        let mut names: Vec<_> = l.iter().map(|e| e.name.clone()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), l.len());
    }

    /// A scenario deserialized by a caller (not parsed from a file) may hold a localizer spec
    /// still to be read; `finish` reads it and refuses a bad one by its field, where
    /// validation would otherwise only see an entry with no localizer.
    #[test]
    fn finish_reads_a_pending_localizer_spec() {
        let j = |max: serde_json::Value| {
            serde_json::json!({
                "name": "p", "duration_s": 5,
                "route": {"waypoints": [[1, 1], [2, 1]]}, "task": {"type": "tracking"},
                "localizers": [{"name": "m", "spec": {"max_particles": max, "type": "mcl"}}]
            })
        };
        let bad: ScenarioSpec = serde_json::from_value(j(serde_json::json!("lots"))).unwrap();
        assert!(bad.localizers.as_ref().unwrap()[0].pending.is_some());
        let e = finish(bad, "p.json", None).unwrap_err();
        assert_eq!(e.field(), Some("localizers[0].spec.max_particles"), "{e}");
        let good: ScenarioSpec = serde_json::from_value(j(serde_json::json!(300))).unwrap();
        let l = finish(good, "p.json", None).unwrap();
        assert_eq!(l.localizers()[0].kind(), "mcl");
    }

    #[test]
    fn missing_map_file_is_refused_by_name() {
        let text = "name: m\nduration_s: 5\nmap: {ros: no_such_map.yaml}\nroute:\n  waypoints: [[1, 1], [2, 1]]\ntask: {type: tracking}\n";
        let e = load_str(text, "m.yaml", Some(Path::new("/nonexistent-dir"))).unwrap_err();
        assert_eq!(e.field(), Some("map"));
        assert!(
            e.to_string().contains("/nonexistent-dir/no_such_map.yaml"),
            "{e}"
        );
    }
}
