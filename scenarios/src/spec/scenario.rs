//! The scenario file: one YAML document per scenario, parsed with serde-saphyr so every error
//! carries its line, and with `serde_path_to_error` so it carries the field's dotted path.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};
use serde_saphyr::Spanned;

use super::error::SpecError;
use super::types::{
    CrowdSpec, DoorState, EventSpec, FrictionZoneSpec, LocalizerEntry, LocalizerMapSpec, MapSource,
    OdometrySpec, PoseSpec, RegionSpec, RobotSpec, RouteSpec, TaskSpec,
};
use crate::scoring::LocalizedCriterion;

fn one_trial() -> Spanned<u32> {
    Spanned::new(
        1,
        serde_saphyr::Location::UNKNOWN,
        serde_saphyr::Location::UNKNOWN,
    )
}

/// A scenario: the world, the robot and its route, the task, what happens, and which
/// localizers to compare on it. See `scenarios/scenarios/*.yaml` for the built-in ones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// Unique name (letters, digits, `_`, `-`): the key of its runs and seeds.
    pub name: String,
    /// One line for reports.
    #[serde(default)]
    pub description: String,
    /// Number of seeded trials (each a different world stream, route and kidnap).
    #[serde(default = "one_trial")]
    pub trials: Spanned<u32>,
    /// Simulated duration, seconds.
    pub duration_s: Spanned<f64>,
    /// The world.
    #[serde(default)]
    pub map: MapSource,
    /// The robot.
    #[serde(default)]
    pub robot: RobotSpec,
    /// Odometry calibration error.
    #[serde(default)]
    pub odometry: OdometrySpec,
    /// The LiDAR (the world crate's spec: beams, angle_min/max in rad, range_min/max in m,
    /// rate_hz, noise {sigma_hit, p_rand, p_max}).
    #[serde(default)]
    pub lidar: world::LidarSpec,
    /// Start pose; `None` starts at the route's first waypoint (facing the second), or at a
    /// seeded random free pose for a random tour.
    #[serde(default)]
    pub start: Option<Spanned<PoseSpec>>,
    /// The route.
    pub route: RouteSpec,
    /// The task.
    pub task: TaskSpec,
    /// Timed events: doors, people appearing and leaving.
    #[serde(default)]
    pub events: Vec<EventSpec>,
    /// The crowd.
    #[serde(default)]
    pub crowd: CrowdSpec,
    /// Friction zones added to the map's own.
    #[serde(default)]
    pub friction_zones: Vec<FrictionZoneSpec>,
    /// Initial door states of the world (doors not named keep the map file's state).
    #[serde(default)]
    pub doors: BTreeMap<String, DoorState>,
    /// The localizers' map.
    #[serde(default)]
    pub localizer_map: LocalizerMapSpec,
    /// Regions for mode analysis (twin rooms); when non-empty, particles are requested.
    #[serde(default)]
    pub regions: Vec<RegionSpec>,
    /// The definition of "localized".
    #[serde(default)]
    pub criterion: LocalizedCriterion,
    /// Parameter sweep: dotted key -> values; each combination becomes a variant (the same
    /// mechanism as `--set`). Keys starting with a localizer's name set that localizer's
    /// parameter; other keys set a scenario field.
    #[serde(default)]
    pub sweep: BTreeMap<String, Vec<serde_json::Value>>,
    /// The localizers; `None` is the suite's standard set.
    #[serde(default)]
    pub localizers: Option<Vec<LocalizerEntry>>,
}

/// The path rendered the way a user reads it: `task.kidnap_at_s`, `localizers[0].spec`,
/// without serde-saphyr's internal `.value` of a `Spanned` field.
fn clean_path(p: &str) -> String {
    let s = p
        .strip_suffix(".value")
        .unwrap_or(p)
        .replace(".value.", ".");
    if s.is_empty() { ".".into() } else { s }
}

/// serde-saphyr's message without its "line L column C: " prefix (we print our own).
fn bare_message(e: &serde_saphyr::Error) -> String {
    let m = e.without_snippet().to_string();
    if let Some(rest) = m.strip_prefix("line ")
        && let Some(idx) = rest.find(": ")
    {
        let head = &rest[..idx];
        if head
            .split(" column ")
            .all(|n| n.chars().all(|c| c.is_ascii_digit()))
        {
            return rest[idx + 2..].to_string();
        }
    }
    m
}

/// The key of an "unknown field `key`" message.
fn unknown_key(message: &str) -> Option<&str> {
    let rest = message.strip_prefix("unknown field `")?;
    rest.split('`').next()
}

/// The first `key:` at or after line `from` (1-based), as (line, column).
fn find_key(text: &str, key: &str, from: u64) -> Option<(u64, u64)> {
    text.lines()
        .enumerate()
        .skip(from.saturating_sub(1) as usize)
        .find_map(|(i, l)| {
            let pat = format!("{key}:");
            l.find(&pat)
                .filter(|&c| {
                    c == 0
                        || !l.as_bytes()[c - 1].is_ascii_alphanumeric()
                            && l.as_bytes()[c - 1] != b'_'
                })
                .map(|c| (i as u64 + 1, c as u64 + 1))
        })
}

impl ScenarioSpec {
    /// Parses one scenario from YAML `text`; `file` names it in errors. Only the format is
    /// checked here; see [`crate::spec::validate`] for values.
    pub fn from_yaml_str(text: &str, file: &str) -> Result<ScenarioSpec, SpecError> {
        let path = RefCell::new(String::new());
        let r = serde_saphyr::with_deserializer_from_str(text, |de| {
            serde_path_to_error::deserialize(de).map_err(|e| {
                *path.borrow_mut() = e.path().to_string();
                e.into_inner()
            })
        });
        r.map_err(|e| {
            let loc = e.location();
            let message = bare_message(&e);
            let mut line = loc.map_or(0, |l| l.line());
            let mut column = loc.map_or(0, |l| l.column());
            let mut field = clean_path(&path.borrow());
            // Inside an internally tagged enum (a localizer's `spec: {type: ...}`) serde
            // buffers the mapping and the location falls back to the mapping's start; an
            // unknown key can still be found by name on the following lines.
            if let Some(key) = unknown_key(&message)
                && !field.ends_with(key)
                && let Some((l, c)) = find_key(text, key, line)
            {
                line = l;
                column = c;
                field = format!("{field}.{key}");
            }
            SpecError::Parse {
                file: file.to_string(),
                line,
                column,
                field,
                message,
            }
        })
    }

    /// Reads and parses a scenario file.
    pub fn from_yaml_file(path: &Path) -> Result<ScenarioSpec, SpecError> {
        let text = std::fs::read_to_string(path).map_err(|error| SpecError::Io {
            file: path.to_path_buf(),
            error,
        })?;
        Self::from_yaml_str(&text, &path.display().to_string())
    }

    /// Number of trials.
    pub fn trial_count(&self) -> u32 {
        self.trials.value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str =
        "name: t\nduration_s: 10\nroute:\n  waypoints: [[1, 1], [2, 1]]\ntask:\n  type: tracking\n";

    #[test]
    fn minimal_file_parses_with_defaults() {
        let s = ScenarioSpec::from_yaml_str(MINIMAL, "t.yaml").unwrap();
        assert_eq!(s.name, "t");
        assert_eq!(s.trial_count(), 1);
        assert_eq!(s.duration_s.value, 10.0);
        assert_eq!(s.duration_s.referenced.line(), 2);
        assert_eq!(s.lidar.beams, 360);
        assert_eq!(s.map, MapSource::Apartment);
        assert!(s.localizers.is_none());
        assert_eq!(s.route.waypoints.as_ref().unwrap().value.len(), 2);
    }

    #[test]
    fn unknown_key_names_file_line_and_field() {
        let text = format!("{MINIMAL}bogus_key: 3\n");
        let e = ScenarioSpec::from_yaml_str(&text, "t.yaml").unwrap_err();
        let msg = e.to_string();
        assert_eq!(e.line(), Some(7), "{msg}");
        assert_eq!(e.field(), Some("bogus_key"), "{msg}");
        assert!(msg.starts_with("t.yaml:7:1:"), "{msg}");
        assert!(msg.contains("unknown field `bogus_key`"), "{msg}");
    }

    #[test]
    fn wrong_type_names_nested_field() {
        let text = MINIMAL.replace("type: tracking", "type: tracking\n  kidnap_at_s: soon");
        let e = ScenarioSpec::from_yaml_str(&text, "k.yaml").unwrap_err();
        assert_eq!(e.field(), Some("task.kidnap_at_s"), "{e}");
        assert_eq!(e.line(), Some(7), "{e}");
    }

    #[test]
    fn unknown_task_type_is_refused() {
        let text = MINIMAL.replace("type: tracking", "type: trackin");
        let e = ScenarioSpec::from_yaml_str(&text, "k.yaml").unwrap_err();
        assert_eq!(e.field(), Some("task.type"), "{e}");
        assert!(e.to_string().contains("unknown variant `trackin`"), "{e}");
    }

    #[test]
    fn unknown_localizer_parameter_is_found_on_its_line() {
        let text = format!(
            "{MINIMAL}localizers:\n  - name: a\n    spec:\n      type: amcl\n      max_particle: 5\n"
        );
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        assert_eq!(e.line(), Some(11), "{e}");
        assert_eq!(e.field(), Some("localizers[0].spec.max_particle"), "{e}");
    }

    #[test]
    fn clean_path_drops_spanned_value() {
        assert_eq!(clean_path("duration_s.value"), "duration_s");
        assert_eq!(clean_path("route.waypoints.value.0"), "route.waypoints.0");
        assert_eq!(clean_path(""), ".");
    }
}
