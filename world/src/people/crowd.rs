//! The crowd: every person in the world and their shared seeded RNG.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::prelude::PhysicsWorld;

use crate::map::MapSpec;
use crate::physics::DoorStates;

/// All people in a world.
pub struct Crowd {
    #[allow(dead_code)]
    rng: Xoshiro256PlusPlus,
}

impl Crowd {
    /// An empty crowd whose random choices derive from `seed`.
    pub fn new(seed: u64) -> Self {
        Crowd {
            rng: Xoshiro256PlusPlus::seed_from_u64(seed),
        }
    }

    pub(crate) fn pre_step(
        &mut self,
        _physics: &mut PhysicsWorld,
        _spec: &MapSpec,
        _doors: &DoorStates,
        _dt: f64,
    ) {
    }

    pub(crate) fn post_step(&mut self, _physics: &PhysicsWorld, _dt: f64) {}
}
