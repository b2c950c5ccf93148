//! The people part of `World`'s API: adding, removing and observing people.

use rand::RngExt;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::prelude::*;

use super::crowd::mix_seed;
use super::navgrid::NavGrid;
use super::person::Person;
use super::spec::{Behaviour, CrowdSpec, PersonId, PersonSpec, PersonState, SocialForceParams};
use crate::error::WorldError;
use crate::physics::{ColliderKind, World};

/// A person's mass, kg (density is derived from it and the radius).
const PERSON_MASS: f64 = 70.0;
/// Minimum gap between people placed at random, metres.
const PLACEMENT_GAP: f64 = 0.15;

impl World {
    /// The distance from `(x, y)` to the nearest collider attached to a rigid body (people,
    /// robots), at the bodies' current poses; infinity when there are none.
    fn distance_to_bodies(&self, x: f64, y: f64) -> f64 {
        let p = Vector::new(x as f32, y as f32);
        let mut best = f64::INFINITY;
        for (_, rb) in self.physics.bodies.iter() {
            for ch in rb.colliders() {
                if let Some(c) = self.physics.colliders.get(*ch) {
                    let local = c.position_wrt_parent().copied().unwrap_or(Pose::IDENTITY);
                    let d = c
                        .shape()
                        .distance_to_point(&(*rb.position() * local), p, true)
                        as f64;
                    best = best.min(d);
                }
            }
        }
        best
    }

    /// True when a disc of `radius` at `(x, y)` is clear of static solids, closed doors,
    /// people and robots, with `gap` to spare from bodies.
    fn clear_for_person(&self, x: f64, y: f64, radius: f64, gap: f64) -> bool {
        self.is_free(x, y, radius) && self.distance_to_bodies(x, y) > radius + gap
    }

    /// Adds a person; returns its id. The start must be free (walls, furniture, closed doors,
    /// other bodies); a random-tour walker without a start is placed at a random free spot.
    pub fn add_person(&mut self, spec: PersonSpec) -> Result<PersonId, WorldError> {
        let source = format!("<person {}>", self.crowd.next_id);
        spec.validate(&source)?;
        let start = match (&spec.start, &spec.behaviour) {
            (Some(s), _) => (s[0], s[1]),
            (None, Behaviour::Route { waypoints }) => (waypoints[0][0], waypoints[0][1]),
            (None, Behaviour::RandomTour) => self.random_free_spot(spec.radius, &[])?,
        };
        if !self.clear_for_person(start.0, start.1, spec.radius, 0.0) {
            return Err(WorldError::invalid(
                source,
                "start",
                "a position where the person's disc touches nothing",
                format!("{start:?}"),
            ));
        }
        let id = PersonId(self.crowd.next_id);
        self.crowd.next_id += 1;
        let r = spec.radius as f32;
        let body = RigidBodyBuilder::dynamic()
            .translation(Vector::new(start.0 as f32, start.1 as f32))
            .lock_rotations()
            .can_sleep(false);
        let collider = ColliderBuilder::ball(r)
            .density((PERSON_MASS / (std::f64::consts::PI * spec.radius * spec.radius)) as f32)
            .friction(0.0) // people slide along walls rather than sticking to them
            .restitution(0.0)
            .user_data(ColliderKind::Person(id.0).to_user_data());
        let (bh, ch) = self.physics.insert(body, collider);
        let rng = Xoshiro256PlusPlus::seed_from_u64(mix_seed(self.crowd.seed, id.0));
        self.crowd.people.push(Person::new(id, spec, bh, ch, rng));
        Ok(id)
    }

    /// Adds `crowd.count` random-tour walkers at random free spots (seeded by the world's seed),
    /// apart from each other, from bodies already present and from the `keep_clear` discs.
    pub fn add_crowd(&mut self, crowd: &CrowdSpec) -> Result<Vec<PersonId>, WorldError> {
        let keep: Vec<[f64; 3]> = crowd.keep_clear.clone();
        (0..crowd.count)
            .map(|_| {
                let start = self.random_free_spot(crowd.radius, &keep)?;
                self.add_person(PersonSpec {
                    radius: crowd.radius,
                    speed: crowd.speed,
                    pause: crowd.pause,
                    start: Some([start.0, start.1]),
                    behaviour: Behaviour::RandomTour,
                })
            })
            .collect()
    }

    fn random_free_spot(
        &mut self,
        radius: f64,
        keep_clear: &[[f64; 3]],
    ) -> Result<(f64, f64), WorldError> {
        let nav = self.nav_grid();
        let cells = nav.passable_cells(radius + 0.1);
        for _ in 0..1000 {
            if cells.is_empty() {
                break;
            }
            let (cx, cy) = cells[self.crowd.rng.random_range(0..cells.len())];
            let (x, y) = nav.center(cx, cy);
            if keep_clear
                .iter()
                .all(|k| (x - k[0]).hypot(y - k[1]) > k[2] + radius)
                && self.clear_for_person(x, y, radius, PLACEMENT_GAP)
            {
                return Ok((x, y));
            }
        }
        Err(WorldError::Unsatisfiable {
            what: "placing a person".into(),
            problem: format!("no free spot for a disc of radius {radius} m after 1000 tries"),
        })
    }

    /// Removes a person and its body.
    pub fn remove_person(&mut self, id: PersonId) -> Result<(), WorldError> {
        let i = self
            .crowd
            .people
            .iter()
            .position(|p| p.id == id)
            .ok_or(WorldError::UnknownPerson(id.0))?;
        let p = self.crowd.people.remove(i);
        self.physics.remove_body(p.body);
        Ok(())
    }

    /// Everyone's position, radius and velocity, in the order they were added.
    pub fn people(&self) -> Vec<PersonState> {
        self.crowd.states(&self.physics)
    }

    /// One person's state.
    pub fn person(&self, id: PersonId) -> Option<PersonState> {
        let p = self.crowd.get(id)?;
        self.people().into_iter().find(|s| s.body == p.body)
    }

    /// The spec a person was added with.
    pub fn person_spec(&self, id: PersonId) -> Option<&PersonSpec> {
        self.crowd.get(id).map(|p| &p.spec)
    }

    /// The collider of a person (e.g. to tell people apart from walls in a ray cast).
    pub fn person_collider(&self, id: PersonId) -> Option<ColliderHandle> {
        self.crowd.get(id).map(|p| p.collider)
    }

    /// Replaces the social-force parameters for everyone.
    pub fn set_social_force(&mut self, params: SocialForceParams) {
        self.crowd.params = params;
    }

    /// The social-force parameters in use.
    pub fn social_force(&self) -> SocialForceParams {
        self.crowd.params
    }

    /// The people's planning grid for the current door state (0.1 m cells with clearance).
    pub fn nav_grid(&mut self) -> NavGrid {
        self.crowd.nav(&self.spec, &self.doors).clone()
    }
}
