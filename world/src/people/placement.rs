//! Adding and removing people: a body and collider per person in the rapier state, placed
//! where their disc touches nothing (at a given start or a seeded random free spot).

use rand::RngExt;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::prelude::*;

use super::crowd::{Crowd, mix_seed};
use super::person::Person;
use super::spec::{Behaviour, CrowdSpec, PersonId, PersonSpec};
use crate::error::WorldError;
use crate::map::MapSpec;
use crate::nav::NavGrid;
use crate::physics::{ColliderKind, Physics};

/// A person's mass, kg (density is derived from it and the radius).
const PERSON_MASS: f64 = 70.0;
/// Minimum gap between people placed at random, metres.
const PLACEMENT_GAP: f64 = 0.15;

/// The distance from `(x, y)` to the nearest collider attached to a rigid body (people,
/// robots), at the bodies' current poses; infinity when there are none.
fn distance_to_bodies(physics: &Physics, x: f64, y: f64) -> f64 {
    let rapier = physics.rapier();
    let p = Vector::new(x as f32, y as f32);
    let mut best = f64::INFINITY;
    for (_, rb) in rapier.bodies.iter() {
        for ch in rb.colliders() {
            if let Some(c) = rapier.colliders.get(*ch) {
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

/// True when a disc of `radius` at `(x, y)` is clear of static solids, closed doors, people
/// and robots, with `gap` to spare from bodies.
fn clear_for_person(
    physics: &Physics,
    spec: &MapSpec,
    (x, y): (f64, f64),
    radius: f64,
    gap: f64,
) -> bool {
    spec.is_free(x, y, radius, |id| physics.door_open(id))
        && distance_to_bodies(physics, x, y) > radius + gap
}

impl Crowd {
    /// Adds a person to `physics` (built from `spec`); returns its id. The start must be free
    /// (walls, furniture, closed doors, other bodies); a random-tour walker without a start is
    /// placed at a random free spot.
    pub(crate) fn add_person(
        &mut self,
        physics: &mut Physics,
        spec: &MapSpec,
        person: PersonSpec,
    ) -> Result<PersonId, WorldError> {
        let source = format!("<person {}>", self.next_id);
        person.validate(&source)?;
        let start = match (&person.start, &person.behaviour) {
            (Some(s), _) => (s[0], s[1]),
            (None, Behaviour::Route { waypoints }) => (waypoints[0][0], waypoints[0][1]),
            (None, Behaviour::RandomTour) => {
                self.random_free_spot(physics, spec, person.radius, &[])?
            }
        };
        if !clear_for_person(physics, spec, start, person.radius, 0.0) {
            return Err(WorldError::invalid(
                source,
                "start",
                "a position where the person's disc touches nothing",
                format!("{start:?}"),
            ));
        }
        let id = PersonId(self.next_id);
        self.next_id += 1;
        let r = person.radius as f32;
        let body = RigidBodyBuilder::dynamic()
            .translation(Vector::new(start.0 as f32, start.1 as f32))
            .lock_rotations()
            .can_sleep(false);
        let collider = ColliderBuilder::ball(r)
            .density((PERSON_MASS / (std::f64::consts::PI * person.radius * person.radius)) as f32)
            .friction(0.0) // people slide along walls rather than sticking to them
            .restitution(0.0)
            .user_data(ColliderKind::Person(id.0).to_user_data());
        let (bh, ch) = physics.rapier_mut().insert(body, collider);
        let rng = Xoshiro256PlusPlus::seed_from_u64(mix_seed(self.seed, id.0));
        self.people.push(Person::new(id, person, bh, ch, rng));
        Ok(id)
    }

    /// Adds `crowd.count` random-tour walkers at random free spots (seeded by the crowd's
    /// seed), apart from each other, from bodies already present and from the `keep_clear`
    /// discs.
    pub(crate) fn add_crowd(
        &mut self,
        physics: &mut Physics,
        spec: &MapSpec,
        crowd: &CrowdSpec,
    ) -> Result<Vec<PersonId>, WorldError> {
        let keep: Vec<[f64; 3]> = crowd.keep_clear.clone();
        (0..crowd.count)
            .map(|_| {
                let start = self.random_free_spot(physics, spec, crowd.radius, &keep)?;
                self.add_person(
                    physics,
                    spec,
                    PersonSpec {
                        radius: crowd.radius,
                        speed: crowd.speed,
                        pause: crowd.pause,
                        start: Some([start.0, start.1]),
                        behaviour: Behaviour::RandomTour,
                    },
                )
            })
            .collect()
    }

    /// A seeded random cell centre where a disc of `radius` is clear (by
    /// [`PLACEMENT_GAP`] from bodies) and outside every `keep_clear` disc `[x, y, r]`.
    fn random_free_spot(
        &mut self,
        physics: &Physics,
        spec: &MapSpec,
        radius: f64,
        keep_clear: &[[f64; 3]],
    ) -> Result<(f64, f64), WorldError> {
        let nav = self.nav_grid(physics, spec);
        let cells = nav.passable_cells(radius + 0.1);
        for _ in 0..1000 {
            if cells.is_empty() {
                break;
            }
            let (cx, cy) = cells[self.rng.random_range(0..cells.len())];
            let (x, y) = nav.center(cx, cy);
            if keep_clear
                .iter()
                .all(|k| (x - k[0]).hypot(y - k[1]) > k[2] + radius)
                && clear_for_person(physics, spec, (x, y), radius, PLACEMENT_GAP)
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
    pub(crate) fn remove_person(
        &mut self,
        physics: &mut Physics,
        id: PersonId,
    ) -> Result<(), WorldError> {
        let i = self
            .people
            .iter()
            .position(|p| p.id == id)
            .ok_or(WorldError::UnknownPerson(id.0))?;
        let p = self.people.remove(i);
        physics.rapier_mut().remove_body(p.body);
        Ok(())
    }

    /// The planning grid for `physics`' current door state, as a copy.
    pub(crate) fn nav_grid(&mut self, physics: &Physics, spec: &MapSpec) -> NavGrid {
        self.nav(spec, physics.door_states()).clone()
    }
}
