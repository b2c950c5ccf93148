//! The scenario file: one YAML document per scenario, parsed with serde-saphyr so every error
//! carries its line, and with `serde_path_to_error` so it carries the field's dotted path.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};
use serde_saphyr::Spanned;

use super::drive::OdometrySpec;
use super::error::SpecError;
use super::lidar::LidarSpec;
use super::localizer_entry::LocalizerEntry;
use super::localizer_spec::{BufferedSpec, Located};
use super::parse_error::{bare_message, parse_error};
use super::robot::RobotSpec;
use super::types::{
    CrowdSpec, DoorState, EventSpec, FrictionZoneSpec, LocalizerMapSpec, MapSource, PhysicsSpec,
    PoseSpec, RegionSpec, RouteSpec, TaskSpec,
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
    /// The physics step (`{dt_s: 0.01}`; default 0.02 s).
    #[serde(default)]
    pub physics: PhysicsSpec,
    /// The LiDAR (the world crate's spec: beams, angle_min/max in rad, range_min/max in m,
    /// rate_hz, noise {sigma_hit, p_rand, p_max}).
    #[serde(default)]
    pub lidar: LidarSpec,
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

impl ScenarioSpec {
    /// Overrides the trial count (`--trials`): the value keeps its place in the file, so a
    /// later error about it still names its line.
    pub fn set_trials(&mut self, n: u32) {
        self.trials.value = n;
    }

    /// Parses one scenario from YAML `text`; `file` names it in errors, and a localizer's
    /// relative `nav2_params` resolves against the current directory. Only the format is
    /// checked here; see [`crate::spec::validate`] for values.
    pub fn from_yaml_str(text: &str, file: &str) -> Result<ScenarioSpec, SpecError> {
        Self::from_yaml_str_in(text, file, None).map(|(s, _)| s)
    }

    /// [`ScenarioSpec::from_yaml_str`] with relative `nav2_params` resolved against `base`;
    /// also returns the notes of the Nav2 parameter files read.
    pub fn from_yaml_str_in(
        text: &str,
        file: &str,
        base: Option<&Path>,
    ) -> Result<(ScenarioSpec, Vec<String>), SpecError> {
        let path = RefCell::new(String::new());
        let r = serde_saphyr::with_deserializer_from_str(text, |de| {
            serde_path_to_error::deserialize(de).map_err(|e| {
                *path.borrow_mut() = e.path().to_string();
                e.into_inner()
            })
        });
        let mut spec: ScenarioSpec = r.map_err(|e| {
            let loc = e.location();
            let at = (loc.map_or(0, |l| l.line()), loc.map_or(0, |l| l.column()));
            parse_error(text, file, &path.borrow(), at, &bare_message(&e), None)
        })?;
        let notes = spec.resolve_localizers(base).map_err(|(i, b, l)| {
            let at = b.first_location();
            parse_error(
                text,
                file,
                &format!("localizers[{i}].spec"),
                (at.line(), at.column()),
                &l.message,
                l.detail,
            )
        })?;
        Ok((spec, notes))
    }

    /// Reads every localizer spec still pending (see [`LocalizerEntry::pending`]), relative
    /// `nav2_params` against `base`; returns the Nav2 files' notes, or the first entry that
    /// does not read: its index, its mapping and where it went wrong.
    pub fn resolve_localizers(
        &mut self,
        base: Option<&Path>,
    ) -> Result<Vec<String>, (usize, BufferedSpec, Located)> {
        let mut notes = Vec::new();
        for (i, e) in self.localizers.iter_mut().flatten().enumerate() {
            if let Some(b) = e.pending.take() {
                match b.resolve(base) {
                    Ok((spec, n)) => {
                        e.spec = Some(spec);
                        notes.extend(n);
                    }
                    Err(l) => return Err((i, b, l)),
                }
            }
        }
        Ok(notes)
    }

    /// Reads and parses a scenario file; a localizer's relative `nav2_params` resolves
    /// against the file's directory, as [`crate::spec::load_file`] does.
    pub fn from_yaml_file(path: &Path) -> Result<ScenarioSpec, SpecError> {
        let text = std::fs::read_to_string(path).map_err(|error| SpecError::Io {
            file: path.to_path_buf(),
            error,
        })?;
        Self::from_yaml_str_in(&text, &path.display().to_string(), path.parent()).map(|(s, _)| s)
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

    /// Two localizers, the second's `spec` with `lines` (each a `key: value` at 6 spaces),
    /// after MINIMAL's six lines: the `spec:` key is on line 11, its first entry on line 12.
    fn two_localizers(lines: &[&str]) -> String {
        let mut t = format!(
            "{MINIMAL}localizers:\n  - name: a\n    spec: {{type: mcl}}\n  - name: b\n    spec:\n"
        );
        for l in lines {
            t.push_str(&format!("      {l}\n"));
        }
        t
    }

    #[test]
    fn wrong_type_in_a_localizer_spec_names_its_own_line_and_field() {
        let text = two_localizers(&["type: amcl", "min_particles: 100", "max_particles: lots"]);
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        let msg = e.to_string();
        assert_eq!(e.field(), Some("localizers[1].spec.max_particles"), "{msg}");
        assert_eq!(e.line(), Some(14), "{msg}");
        assert_eq!(
            msg,
            "l.yaml:14:22: field `localizers[1].spec.max_particles`: \
             expected an unsigned integer (u64), found `lots`"
        );
    }

    #[test]
    fn wrong_type_in_a_nested_localizer_block_names_the_nested_field() {
        let text = two_localizers(&[
            "type: amcl",
            "from_sensor:",
            "  z_hit: 0.9",
            "  max_beams: -3",
        ]);
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        assert_eq!(
            e.field(),
            Some("localizers[1].spec.from_sensor.max_beams"),
            "{e}"
        );
        assert_eq!(e.line(), Some(15), "{e}");
        assert!(e.to_string().contains("found `-3`"), "{e}");
    }

    #[test]
    fn wrong_enum_value_and_unknown_kind_name_their_lines() {
        let text = two_localizers(&["type: amcl", "injector: from_laser"]);
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        assert_eq!(e.field(), Some("localizers[1].spec.injector"), "{e}");
        assert_eq!(e.line(), Some(13), "{e}");
        assert!(
            e.to_string().contains("unknown variant `from_laser`"),
            "{e}"
        );

        let text = two_localizers(&["type: amcll", "max_particles: 5"]);
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        assert_eq!(e.field(), Some("localizers[1].spec.type"), "{e}");
        assert_eq!(e.line(), Some(12), "{e}");
        assert!(e.to_string().contains("unknown variant `amcll`"), "{e}");
    }

    #[test]
    fn type_not_first_still_locates_a_bad_value() {
        // The buffered path: `type` last.
        let text = two_localizers(&["max_particles: 100", "alpha1: high", "type: mcl"]);
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        assert_eq!(e.field(), Some("localizers[1].spec.alpha1"), "{e}");
        assert_eq!(e.line(), Some(13), "{e}");
        assert!(e.to_string().ends_with("expected f64"), "{e}");
        // Unknown key in the buffered path.
        let text = two_localizers(&["max_particles: 100", "alpha9: 0.1", "type: mcl"]);
        let e = ScenarioSpec::from_yaml_str(&text, "l.yaml").unwrap_err();
        assert_eq!(e.field(), Some("localizers[1].spec.alpha9"), "{e}");
        assert_eq!(e.line(), Some(13), "{e}");
        // And a good one parses to the same spec as with `type` first.
        let a = ScenarioSpec::from_yaml_str(
            &two_localizers(&["max_particles: 100", "type: mcl"]),
            "l.yaml",
        )
        .unwrap();
        let b = ScenarioSpec::from_yaml_str(
            &two_localizers(&["type: mcl", "max_particles: 100"]),
            "l.yaml",
        )
        .unwrap();
        assert_eq!(a.localizers, b.localizers);
    }
}
