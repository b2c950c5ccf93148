//! Events: kidnaps, doors, people appearing and leaving, in time order.

use crate::spec::error::{SpecError, invalid};
use crate::spec::scenario::ScenarioSpec;
use crate::spec::types::{EventSpec, PersonSpec};

use super::common::{at, positive};

/// Events must fall inside the run, and a person may only leave after appearing.
pub(super) fn validate_events(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let dur = s.duration_s.value;
    let mut people: Vec<&str> = Vec::new();
    let mut order: Vec<usize> = (0..s.events.len()).collect();
    order.sort_by(|&a, &b| s.events[a].at_s.value.total_cmp(&s.events[b].at_s.value));
    for i in order {
        let e = &s.events[i];
        let f = |name: &str| format!("events[{i}].{name}");
        validate_shape(e, i, dur, file)?;
        if let Some(p) = &e.person_appears {
            validate_appearance(e, p, &people, &f, file)?;
            people.push(&p.name);
        }
        if let Some(g) = &e.lidar_glitch {
            positive(
                file,
                at(&e.at_s),
                &f("lidar_glitch.duration_s"),
                g.duration_s,
            )?;
        }
        if let Some(n) = &e.person_leaves {
            let Some(pos) = people.iter().position(|p| p == n) else {
                return Err(invalid(
                    file,
                    at(&e.at_s),
                    &f("person_leaves"),
                    "the name of a person who appeared earlier",
                    n.clone(),
                ));
            };
            people.remove(pos);
        }
    }
    Ok(())
}

/// Event `i` falls inside the run, does exactly one thing, and a door event has its state.
fn validate_shape(e: &EventSpec, i: usize, dur: f64, file: &str) -> Result<(), SpecError> {
    if !(e.at_s.value.is_finite() && e.at_s.value >= 0.0 && e.at_s.value <= dur) {
        return Err(invalid(
            file,
            at(&e.at_s),
            &format!("events[{i}].at_s"),
            format!("a time 0 <= t <= duration_s = {dur}"),
            e.at_s.value.to_string(),
        ));
    }
    let actions = [
        e.door.is_some(),
        e.person_appears.is_some(),
        e.person_leaves.is_some(),
        e.lidar_glitch.is_some(),
    ];
    let count = actions.iter().filter(|&&a| a).count();
    if count != 1 {
        return Err(invalid(
            file,
            at(&e.at_s),
            &format!("events[{i}]"),
            "exactly one of `door`, `person_appears`, `person_leaves`, `lidar_glitch`",
            format!("{count} of them"),
        ));
    }
    if e.door.is_some() != e.state.is_some() {
        return Err(invalid(
            file,
            at(&e.at_s),
            &format!("events[{i}].state"),
            "`door` together with `state`",
            "only one of them",
        ));
    }
    Ok(())
}

/// A person appearing has a route, a positive speed and a name nobody present has.
fn validate_appearance(
    e: &EventSpec,
    p: &PersonSpec,
    present: &[&str],
    f: &dyn Fn(&str) -> String,
    file: &str,
) -> Result<(), SpecError> {
    if p.route.is_empty() {
        return Err(invalid(
            file,
            at(&e.at_s),
            &f("person_appears.route"),
            "at least one waypoint",
            "[]",
        ));
    }
    positive(
        file,
        at(&e.at_s),
        &f("person_appears.speed_mps"),
        p.speed_mps,
    )?;
    if present.contains(&p.name.as_str()) {
        return Err(invalid(
            file,
            at(&e.at_s),
            &f("person_appears.name"),
            "a name not already present",
            p.name.clone(),
        ));
    }
    Ok(())
}
