//! Validation tests on a 10 x 10 m box with one wall and one door.

use super::geometry::*;
use super::values::*;
use crate::spec::error::SpecError;
use crate::spec::scenario::ScenarioSpec;
use crate::spec::types::Seeding;

/// A 10 x 10 m box with a wall at x = 5 from y = 0 to 6 and a door `d`.
struct Boxed;
impl FreeSpace for Boxed {
    fn is_free(&self, x: f64, y: f64, c: f64) -> bool {
        let inside = x - c > 0.0 && x + c < 10.0 && y - c > 0.0 && y + c < 10.0;
        let wall = (x - 5.0).abs() < 0.05 + c && y < 6.0 + c;
        inside && !wall
    }
    fn has_door(&self, id: &str) -> bool {
        id == "d"
    }
}

fn spec(extra: &str, task: &str) -> ScenarioSpec {
    let text = format!(
        "name: v\nduration_s: 30\nroute:\n  waypoints: [[1, 1], [4, 1], [4, 8]]\ntask:\n{task}\n{extra}"
    );
    ScenarioSpec::from_yaml_str(&text, "v.yaml").unwrap()
}

fn check(s: &ScenarioSpec) -> Result<(), SpecError> {
    validate_values(s, "v.yaml")?;
    validate_geometry(s, "v.yaml", &Boxed, 0.2)
}

#[test]
fn a_sane_scenario_passes() {
    check(&spec("", "  type: tracking")).unwrap();
    check(&spec(
        "",
        "  type: kidnapped\n  kidnap_at_s: 10\n  min_distance_m: 2",
    ))
    .unwrap();
}

#[test]
fn negative_duration_is_refused_with_its_line() {
    let mut s = spec("", "  type: tracking");
    s.duration_s.value = -5.0;
    let e = check(&s).unwrap_err();
    assert_eq!(e.field(), Some("duration_s"));
    assert_eq!(e.line(), Some(2));
}

#[test]
fn the_physics_step_is_refused_outside_its_range_with_its_line() {
    assert_eq!(spec("", "  type: tracking").physics.dt_s.value, 0.02);
    check(&spec("physics: {dt_s: 0.01}", "  type: tracking")).unwrap();
    for bad in ["0", "-0.01", "0.05", ".nan", "0.0001"] {
        let s = spec(&format!("physics: {{dt_s: {bad}}}"), "  type: tracking");
        let e = check(&s).unwrap_err();
        assert_eq!(e.field(), Some("physics.dt_s"), "{bad}: {e}");
        assert_eq!(e.line(), Some(7), "{bad}: {e}");
        assert!(e.to_string().contains("[0.001, 0.02] seconds"), "{e}");
    }
    let e = ScenarioSpec::from_yaml_str(
        "name: v\nduration_s: 30\nroute: {waypoints: [[1, 1], [4, 1]]}\ntask: {type: tracking}\nphysics: {dt: 0.01}\n",
        "v.yaml",
    )
    .unwrap_err();
    assert!(e.to_string().contains("unknown field `dt`"), "{e}");
}

#[test]
fn kidnap_after_the_end_is_refused() {
    let s = spec("", "  type: kidnapped\n  kidnap_at_s: 45");
    let e = check(&s).unwrap_err();
    assert_eq!(e.field(), Some("task.kidnap_at_s"), "{e}");
    assert_eq!(e.line(), Some(7), "{e}");
    assert!(e.to_string().contains("duration_s = 30"), "{e}");
    let s = spec("", "  type: kidnapped\n  kidnap_window_s: [20, 31]");
    assert_eq!(check(&s).unwrap_err().field(), Some("task.kidnap_window_s"));
}

#[test]
fn twin_seedings_parse_and_impossible_ones_are_refused_with_their_line() {
    let ok = spec(
        "",
        "  type: global\n  seeding: {translated_pairs: {dx: 8.0, particles: 100}}",
    );
    check(&ok).unwrap();
    assert_eq!(
        ok.task.seeding.unwrap().value,
        Seeding::TranslatedPairs {
            dx: 8.0,
            dy: 0.0,
            particles: 100
        }
    );
    let zero = spec(
        "",
        "  type: global\n  seeding: {translated_pairs: {dx: 0, dy: 0, particles: 100}}",
    );
    let e = check(&zero).unwrap_err();
    assert_eq!(e.field(), Some("task.seeding.translated_pairs"), "{e}");
    assert_eq!(e.line(), Some(7), "{e}");
    let one = spec(
        "",
        "  type: global\n  seeding:\n    mirrored_pairs: {axis_x: 6, particles: 1}",
    );
    let e = check(&one).unwrap_err();
    assert_eq!(
        e.field(),
        Some("task.seeding.mirrored_pairs.particles"),
        "{e}"
    );
    assert!(e.line().is_some_and(|l| (7..=8).contains(&l)), "{e}");
    let tracking = spec(
        "",
        "  type: tracking\n  seeding: {translated_pairs: {dx: 8, particles: 10}}",
    );
    assert_eq!(check(&tracking).unwrap_err().field(), Some("task.seeding"));
}

#[test]
fn kidnap_fields_on_a_tracking_task_are_refused() {
    let s = spec("", "  type: tracking\n  kidnap_at_s: 5");
    assert_eq!(check(&s).unwrap_err().field(), Some("task.kidnap_at_s"));
}

#[test]
fn route_through_a_wall_is_refused() {
    let mut s = spec("", "  type: tracking");
    s.route.waypoints.as_mut().unwrap().value = vec![[1.0, 1.0], [8.0, 1.0]];
    let e = check(&s).unwrap_err();
    assert_eq!(e.field(), Some("route.waypoints[1]"), "{e}");
    assert_eq!(e.line(), Some(4), "{e}");
    assert!(e.to_string().contains("near (4.7"), "{e}");
}

#[test]
fn start_inside_a_wall_is_refused() {
    let s = spec("start: {x: 5.0, y: 2.0}\n", "  type: tracking");
    let e = check(&s).unwrap_err();
    assert_eq!(e.field(), Some("start"), "{e}");
    assert_eq!(e.line(), Some(7), "{e}");
}

#[test]
fn unknown_door_and_orphan_person_leaves_are_refused() {
    let s = spec(
        "events:\n  - {at_s: 3, door: nope, state: closed}\n",
        "  type: tracking",
    );
    assert_eq!(check(&s).unwrap_err().field(), Some("events[0].door"));
    let s = spec(
        "events:\n  - {at_s: 3, person_leaves: bob}\n",
        "  type: tracking",
    );
    assert_eq!(
        check(&s).unwrap_err().field(),
        Some("events[0].person_leaves")
    );
    let s = spec(
        "events:\n  - {at_s: 31, door: d, state: open}\n",
        "  type: tracking",
    );
    assert_eq!(check(&s).unwrap_err().field(), Some("events[0].at_s"));
}
