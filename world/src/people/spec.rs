//! What a scenario says about people.

use serde::{Deserialize, Serialize};

use crate::error::WorldError;

fn default_radius() -> f64 {
    0.22
}
fn default_speed() -> f64 {
    1.0
}
fn default_pause() -> [f64; 2] {
    [0.5, 3.0]
}

/// A person's identity within one world (never reused after removal).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct PersonId(pub u64);

/// Where a person goes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Behaviour {
    /// Walk `waypoints` in order, then start again from the first (a loop). Each leg is planned
    /// through free space, so waypoints in different rooms are fine.
    Route {
        /// `[x, y]` goals, metres; at least one.
        waypoints: Vec<[f64; 2]>,
    },
    /// Walk to uniformly drawn reachable free goals, one after another, forever.
    RandomTour,
}

/// One person.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonSpec {
    /// Body radius, metres (default 0.22).
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Preferred walking speed, m/s (default 1.0; pedsim's `vmax` is 1.3 times this).
    #[serde(default = "default_speed")]
    pub speed: f64,
    /// Pause at each goal, uniformly drawn from `[min, max]` seconds (default [0.5, 3.0]).
    #[serde(default = "default_pause")]
    pub pause: [f64; 2],
    /// Start position `[x, y]`; when absent: the first waypoint of a route, or a random free
    /// position for a tour.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<[f64; 2]>,
    /// Route or random tour.
    pub behaviour: Behaviour,
}

impl PersonSpec {
    /// A random-tour walker with default radius, speed and pauses.
    pub fn random_tour() -> Self {
        PersonSpec {
            radius: default_radius(),
            speed: default_speed(),
            pause: default_pause(),
            start: None,
            behaviour: Behaviour::RandomTour,
        }
    }

    /// A walker looping over `waypoints`, starting at the first.
    pub fn route(waypoints: Vec<[f64; 2]>) -> Self {
        PersonSpec {
            behaviour: Behaviour::Route { waypoints },
            ..PersonSpec::random_tour()
        }
    }

    /// Checks the numbers; `source` names the spec in errors.
    pub fn validate(&self, source: &str) -> Result<(), WorldError> {
        let bad = |item: &str, expected: &str, found: String| {
            Err(WorldError::invalid(source, item, expected, found))
        };
        if !(self.radius.is_finite() && self.radius > 0.0 && self.radius < 1.0) {
            return bad(
                "radius",
                "a radius in (0, 1) metres",
                self.radius.to_string(),
            );
        }
        if !(self.speed.is_finite() && self.speed > 0.0 && self.speed <= 3.0) {
            return bad(
                "speed",
                "a walking speed in (0, 3] m/s",
                self.speed.to_string(),
            );
        }
        let [a, b] = self.pause;
        if !(a.is_finite() && b.is_finite() && a >= 0.0 && b >= a) {
            return bad(
                "pause",
                "[min, max] seconds with 0 <= min <= max",
                format!("{:?}", self.pause),
            );
        }
        if let Some(s) = self.start
            && !(s[0].is_finite() && s[1].is_finite())
        {
            return bad("start", "a finite [x, y]", format!("{s:?}"));
        }
        if let Behaviour::Route { waypoints } = &self.behaviour {
            if waypoints.is_empty() {
                return bad(
                    "behaviour.waypoints",
                    "at least one waypoint",
                    "an empty list".into(),
                );
            }
            if let Some(p) = waypoints
                .iter()
                .find(|p| !(p[0].is_finite() && p[1].is_finite()))
            {
                return bad(
                    "behaviour.waypoints",
                    "finite [x, y] points",
                    format!("{p:?}"),
                );
            }
        }
        Ok(())
    }
}

/// A crowd of random-tour walkers placed at random free positions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrowdSpec {
    /// Number of people.
    pub count: usize,
    /// Body radius, metres.
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Preferred speed, m/s.
    #[serde(default = "default_speed")]
    pub speed: f64,
    /// Pause range at each goal, seconds.
    #[serde(default = "default_pause")]
    pub pause: [f64; 2],
    /// Discs `[x, y, r]` no one may start inside (e.g. the robot's start pose with a margin).
    #[serde(default)]
    pub keep_clear: Vec<[f64; 3]>,
}

/// Social-force parameters (pedsim's names; accelerations in m/s², lengths in metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SocialForceParams {
    /// Relaxation time towards the desired velocity, seconds (Helbing: 0.5 s).
    pub relaxation_time: f64,
    /// Scale of the desired-velocity term (pedsim `force_factor_desired`).
    pub force_factor_desired: f64,
    /// Strength of the repulsion from walls, furniture, doors and robots, m/s².
    pub force_factor_obstacle: f64,
    /// Range of the obstacle repulsion, metres.
    pub obstacle_sigma: f64,
    /// Strength of the repulsion between people, m/s² (pedsim `force_factor_social`).
    pub force_factor_social: f64,
    /// Range of the repulsion between people, metres.
    pub social_sigma: f64,
    /// Anisotropy: weight of people behind relative to people ahead (Helbing's lambda).
    pub lambda: f64,
    /// Neighbourhood searched for obstacles, metres.
    pub obstacle_range: f64,
    /// Strength of the repulsion from robots and other non-person bodies, m/s².
    pub force_factor_mover: f64,
    /// Range of the repulsion from robots, metres (longer than between people: a robot does
    /// not step aside).
    pub mover_sigma: f64,
    /// Neighbourhood searched for robots, metres.
    pub mover_range: f64,
    /// Sideways (pass-on-the-right) part of the repulsion from people and robots ahead, as a
    /// fraction of its size.
    pub side_bias: f64,
}

impl Default for SocialForceParams {
    fn default() -> Self {
        SocialForceParams {
            relaxation_time: 0.5,
            force_factor_desired: 1.0,
            force_factor_obstacle: 6.0,
            obstacle_sigma: 0.15,
            force_factor_social: 2.1,
            social_sigma: 0.3,
            lambda: 0.35,
            obstacle_range: 1.0,
            force_factor_mover: 3.0,
            mover_sigma: 0.5,
            mover_range: 3.0,
            side_bias: 1.0,
        }
    }
}

/// A person as seen from outside: where, how big, how fast.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PersonState {
    /// Id.
    pub id: PersonId,
    /// Position, metres.
    pub x: f64,
    /// Position, metres.
    pub y: f64,
    /// Radius, metres.
    pub radius: f64,
    /// Velocity, m/s.
    pub vx: f64,
    /// Velocity, m/s.
    pub vy: f64,
    /// The person's rapier body.
    pub body: rapier2d::prelude::RigidBodyHandle,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn person_and_crowd_specs_read_from_yaml_with_defaults() {
        let p: PersonSpec = serde_saphyr::from_str(
            "behaviour: {type: route, waypoints: [[1, 2], [3, 4]]}\nspeed: 1.2\n",
        )
        .unwrap();
        assert_eq!(
            p.behaviour,
            Behaviour::Route {
                waypoints: vec![[1.0, 2.0], [3.0, 4.0]]
            }
        );
        assert_eq!((p.radius, p.speed, p.pause), (0.22, 1.2, [0.5, 3.0]));
        let t: PersonSpec = serde_saphyr::from_str("behaviour: {type: random_tour}\n").unwrap();
        assert_eq!(t, PersonSpec::random_tour());
        let c: CrowdSpec = serde_saphyr::from_str("count: 5\nkeep_clear: [[1, 1, 0.5]]\n").unwrap();
        assert_eq!((c.count, c.radius), (5, 0.22));
        assert!(
            serde_saphyr::from_str::<PersonSpec>("behaviour: {type: random_tour}\nmood: happy\n")
                .is_err()
        );
        assert!(serde_saphyr::from_str::<PersonSpec>("behaviour: {type: teleport}\n").is_err());
        assert!(
            PersonSpec {
                pause: [2.0, 1.0],
                ..PersonSpec::random_tour()
            }
            .validate("t")
            .is_err()
        );
        assert!(PersonSpec::route(vec![]).validate("t").is_err());
    }
}
