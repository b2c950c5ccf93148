//! The validated scenario as the simulation uses it: plain values and enums, no locations.
//!
//! The scenario file's located parse ([`ScenarioSpec`], whose values are `Spanned` so that
//! errors name their line) stays here in `spec/`. Once a scenario has been validated,
//! [`Scenario::of`] turns it into this form: a route is [`Route::Waypoints`] or
//! [`Route::RandomTour`], an event is one [`EventKind`], defaults are applied, events are in
//! time order. The runner reads these, so it never unwraps an option validation guarantees.

use super::error::{At, SpecError, invalid};
use super::scenario::ScenarioSpec;
use super::types::{PersonSpec, PoseSpec, Seeding};
use super::validate::DEFAULT_MIN_KIDNAP_DISTANCE_M;
use crate::results::TaskKind;

/// What a trial simulates, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Physics step, s.
    pub dt_s: f64,
    /// The given start pose, if any (else the route decides).
    pub start: Option<PoseSpec>,
    /// What the robot drives.
    pub route: Route,
    /// Drive the route again from its first point when done.
    pub looped: bool,
    /// The route follower's limits.
    pub limits: RouteLimits,
    /// The events, in time order (file order among equal times).
    pub events: Vec<Event>,
    /// The kidnap of a kidnapped-robot task.
    pub kidnap: Option<Kidnap>,
    /// How a global task's initial belief is seeded.
    pub seeding: Seeding,
}

/// The route of a trial.
#[derive(Debug, Clone, PartialEq)]
pub enum Route {
    /// Waypoints `(x, y)`, metres, driven in order (at least two, or one after a given start).
    Waypoints(Vec<(f64, f64)>),
    /// A seeded random tour.
    RandomTour {
        /// Number of goals.
        goals: u32,
        /// Clearance of goals and paths from obstacles, m.
        clearance_m: f64,
    },
}

/// The route follower's limits from the scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RouteLimits {
    /// Speed, m/s.
    pub max_speed_mps: f64,
    /// Acceleration, m/s^2.
    pub max_accel_mps2: f64,
    /// Turn rate, rad/s.
    pub max_omega_radps: f64,
}

/// Something that happens at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// When, s since the start.
    pub at_s: f64,
    /// What happens.
    pub kind: EventKind,
}

/// What an event does (exactly one thing, as validation requires).
#[derive(Debug, Clone, PartialEq)]
pub enum EventKind {
    /// A door opens or closes.
    Door {
        /// The door's id.
        id: String,
        /// Open after the event.
        open: bool,
    },
    /// A person enters.
    PersonAppears(PersonSpec),
    /// A person, by name, leaves.
    PersonLeaves(String),
    /// Every scan in `[at_s, at_s + duration_s)` is garbage.
    LidarGlitch {
        /// How long, s.
        duration_s: f64,
    },
}

/// When and how far the robot is kidnapped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kidnap {
    /// When.
    pub time: KidnapTime,
    /// The target is at least this far from the robot, m.
    pub min_distance_m: f64,
}

/// A kidnap's time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KidnapTime {
    /// At this time, s.
    At(f64),
    /// At a seeded uniform time in `[a, b]`, s.
    Window(f64, f64),
}

impl Scenario {
    /// The plain form of a validated scenario (`file` names it in errors). A combination
    /// validation refuses (a route with neither waypoints nor a random tour, an event doing
    /// nothing, a kidnapped task without a time) is an error here too, never a panic.
    pub fn of(s: &ScenarioSpec, file: &str) -> Result<Scenario, SpecError> {
        let route = match (&s.route.waypoints, &s.route.random_tour) {
            (Some(w), None) => Route::Waypoints(w.value.iter().map(|p| (p[0], p[1])).collect()),
            (None, Some(t)) => Route::RandomTour {
                goals: t.goals,
                clearance_m: t.clearance_m,
            },
            (w, _) => {
                let found = if w.is_some() { "both" } else { "neither" };
                return Err(refuse(
                    file,
                    "route",
                    "exactly one of `waypoints` and `random_tour`",
                    found,
                ));
            }
        };
        let mut events = s
            .events
            .iter()
            .enumerate()
            .map(|(i, e)| event(e, i, file))
            .collect::<Result<Vec<_>, _>>()?;
        // Stable: file order among equal times.
        events.sort_by(|a, b| a.at_s.total_cmp(&b.at_s));
        let t = &s.task;
        let kidnap = match (t.kind, &t.kidnap_at_s, &t.kidnap_window_s) {
            (TaskKind::Kidnapped, Some(k), _) => Some(KidnapTime::At(k.value)),
            (TaskKind::Kidnapped, None, Some(w)) => {
                Some(KidnapTime::Window(w.value[0], w.value[1]))
            }
            (TaskKind::Kidnapped, None, None) => {
                return Err(refuse(
                    file,
                    "task",
                    "a kidnap_at_s or a kidnap_window_s",
                    "neither",
                ));
            }
            _ => None,
        }
        .map(|time| Kidnap {
            time,
            min_distance_m: t
                .min_distance_m
                .as_ref()
                .map_or(DEFAULT_MIN_KIDNAP_DISTANCE_M, |d| d.value),
        });
        Ok(Scenario {
            duration_s: s.duration_s.value,
            dt_s: s.physics.dt_s.value,
            start: s.start.as_ref().map(|p| p.value),
            route,
            looped: s.route.looped,
            limits: RouteLimits {
                max_speed_mps: s.route.max_speed_mps.value,
                max_accel_mps2: s.route.max_accel_mps2.value,
                max_omega_radps: s.route.max_omega_radps.value,
            },
            events,
            kidnap,
            seeding: t.seeding.as_ref().map(|s| s.value).unwrap_or_default(),
        })
    }
}

/// Event `i` as one [`EventKind`].
fn event(e: &super::types::EventSpec, i: usize, file: &str) -> Result<Event, SpecError> {
    let kind = match (
        &e.door,
        e.state,
        &e.person_appears,
        &e.person_leaves,
        &e.lidar_glitch,
    ) {
        (Some(id), Some(st), None, None, None) => EventKind::Door {
            id: id.clone(),
            open: st.is_open(),
        },
        (None, None, Some(p), None, None) => EventKind::PersonAppears(p.clone()),
        (None, None, None, Some(n), None) => EventKind::PersonLeaves(n.clone()),
        (None, None, None, None, Some(g)) => EventKind::LidarGlitch {
            duration_s: g.duration_s,
        },
        _ => {
            return Err(refuse(
                file,
                &format!("events[{i}]"),
                "exactly one of `door` (with `state`), `person_appears`, `person_leaves`, \
                 `lidar_glitch`",
                "none or several",
            ));
        }
    };
    Ok(Event {
        at_s: e.at_s.value,
        kind,
    })
}

fn refuse(file: &str, field: &str, expected: &str, found: &str) -> SpecError {
    invalid(file, At::default(), field, expected, found)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plain(text: &str) -> Result<Scenario, SpecError> {
        Scenario::of(
            &ScenarioSpec::from_yaml_str(text, "p.yaml").unwrap(),
            "p.yaml",
        )
    }

    #[test]
    fn events_in_time_order_with_one_kind_each_and_the_kidnap_defaults() {
        let s = plain(
            "name: p\nduration_s: 20\nroute:\n  random_tour: {goals: 3}\n  max_speed_mps: 0.7\n\
             task: {type: kidnapped, kidnap_window_s: [5, 9]}\nevents:\n\
             \x20 - {at_s: 8, person_leaves: bob}\n\
             \x20 - {at_s: 2, door: room_b, state: closed}\n\
             \x20 - {at_s: 8, lidar_glitch: {duration_s: 0.3}}\n",
        )
        .unwrap();
        assert_eq!(
            s.route,
            Route::RandomTour {
                goals: 3,
                clearance_m: 0.3
            }
        );
        assert_eq!(s.limits.max_speed_mps, 0.7);
        // Sorted by time; the two at 8 s keep their file order.
        let kinds: Vec<_> = s.events.iter().map(|e| (e.at_s, e.kind.clone())).collect();
        assert_eq!(
            kinds,
            vec![
                (
                    2.0,
                    EventKind::Door {
                        id: "room_b".into(),
                        open: false
                    }
                ),
                (8.0, EventKind::PersonLeaves("bob".into())),
                (8.0, EventKind::LidarGlitch { duration_s: 0.3 }),
            ]
        );
        assert_eq!(
            s.kidnap,
            Some(Kidnap {
                time: KidnapTime::Window(5.0, 9.0),
                min_distance_m: DEFAULT_MIN_KIDNAP_DISTANCE_M
            })
        );
    }

    #[test]
    fn combinations_validation_refuses_are_errors_not_panics() {
        // Unvalidated specs: a route with both parts, an event doing two things.
        let both = plain(
            "name: p\nduration_s: 5\nroute:\n  waypoints: [[1, 1], [2, 1]]\n  random_tour: \
             {goals: 2}\ntask: {type: tracking}\n",
        )
        .unwrap_err();
        assert!(both.to_string().contains("route"), "{both}");
        let two = plain(
            "name: p\nduration_s: 5\nroute:\n  waypoints: [[1, 1], [2, 1]]\ntask: {type: \
             tracking}\nevents:\n  - {at_s: 1, door: room_b, state: open, person_leaves: x}\n",
        )
        .unwrap_err();
        assert!(two.to_string().contains("events[0]"), "{two}");
    }
}
