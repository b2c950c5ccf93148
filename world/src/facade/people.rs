//! The people part of `World`'s API: adding, removing and observing people, handed to the
//! crowd with the rapier state and map they live in.

use rapier2d::prelude::ColliderHandle;

use super::world::World;
use crate::error::WorldError;
use crate::nav::NavGrid;
use crate::people::{CrowdSpec, PersonId, PersonSpec, PersonState, SocialForceParams};

impl World {
    /// Adds a person; returns its id. The start must be free (walls, furniture, closed doors,
    /// other bodies); a random-tour walker without a start is placed at a random free spot.
    pub fn add_person(&mut self, spec: PersonSpec) -> Result<PersonId, WorldError> {
        self.crowd.add_person(&mut self.physics, &self.spec, spec)
    }

    /// Adds `crowd.count` random-tour walkers at random free spots (seeded by the world's seed),
    /// apart from each other, from bodies already present and from the `keep_clear` discs.
    pub fn add_crowd(&mut self, crowd: &CrowdSpec) -> Result<Vec<PersonId>, WorldError> {
        self.crowd.add_crowd(&mut self.physics, &self.spec, crowd)
    }

    /// Removes a person and its body.
    pub fn remove_person(&mut self, id: PersonId) -> Result<(), WorldError> {
        self.crowd.remove_person(&mut self.physics, id)
    }

    /// Everyone's position, radius and velocity, in the order they were added.
    pub fn people(&self) -> Vec<PersonState> {
        self.crowd.states(&self.physics)
    }

    /// One person's state.
    pub fn person(&self, id: PersonId) -> Option<PersonState> {
        self.crowd.state(&self.physics, id)
    }

    /// The spec a person was added with.
    pub fn person_spec(&self, id: PersonId) -> Option<&PersonSpec> {
        self.crowd.spec_of(id)
    }

    /// The collider of a person (e.g. to tell people apart from walls in a ray cast).
    pub fn person_collider(&self, id: PersonId) -> Option<ColliderHandle> {
        self.crowd.collider_of(id)
    }

    /// Replaces the social-force parameters for everyone.
    pub fn set_social_force(&mut self, params: SocialForceParams) {
        self.crowd.set_params(params);
    }

    /// The social-force parameters in use.
    pub fn social_force(&self) -> SocialForceParams {
        self.crowd.params()
    }

    /// The people's planning grid for the current door state (0.1 m cells with clearance).
    pub fn nav_grid(&mut self) -> NavGrid {
        self.crowd.nav_grid(&self.physics, &self.spec)
    }
}
