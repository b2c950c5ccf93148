//! The crowd: every person in a world, the clearance grid they plan on (rebuilt when a door
//! changes) and the seeds their random choices derive from. Adding people is
//! [`super::placement`], steering them [`super::steering`].

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::person::Person;
use super::spec::{PersonId, PersonSpec, PersonState, SocialForceParams};
use crate::map::MapSpec;
use crate::nav::{NavGrid, WalkerTables};
use crate::physics::{DoorStates, Physics};

/// Resolution of the people's planning grid, metres.
const NAV_RESOLUTION: f64 = 0.1;

/// SplitMix64 finaliser: independent per-person streams from one crowd seed, so adding a person
/// does not change the random choices of the others.
pub(super) fn mix_seed(seed: u64, id: u64) -> u64 {
    let mut z = seed ^ id.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The planning grid for one door state (the `open` flags in map order), with its per-radius
/// planning tables.
pub(super) type NavCache = Option<(Vec<bool>, NavGrid, Vec<WalkerTables>)>;

/// All people in a world.
pub(crate) struct Crowd {
    pub(super) seed: u64,
    pub(super) next_id: u64,
    pub(super) people: Vec<Person>,
    pub(super) params: SocialForceParams,
    pub(super) nav: NavCache,
    /// Placement RNG (start positions of crowds).
    pub(super) rng: Xoshiro256PlusPlus,
}

impl Crowd {
    /// An empty crowd whose random choices derive from `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Crowd {
            seed,
            next_id: 0,
            people: Vec::new(),
            params: SocialForceParams::default(),
            nav: None,
            rng: Xoshiro256PlusPlus::seed_from_u64(mix_seed(seed, u64::MAX)),
        }
    }

    /// The planning grid for the current door state, rebuilt if a door changed since.
    pub(crate) fn nav(&mut self, spec: &MapSpec, doors: &DoorStates) -> &NavGrid {
        let key: Vec<bool> = doors.iter().map(|d| d.open).collect();
        let stale = self.nav.as_ref().is_none_or(|(k, _, _)| *k != key);
        if stale {
            let obstacles =
                spec.obstacles_with_doors(|id| doors.iter().find(|d| d.id == id).map(|d| d.open));
            let grid = NavGrid::build(&obstacles, &spec.extent(), NAV_RESOLUTION);
            let had_grid = self.nav.is_some();
            self.nav = Some((key, grid, Vec::new()));
            if had_grid {
                for p in &mut self.people {
                    p.needs_plan = true; // a door changed: old paths may cross it
                }
            }
        }
        &self.nav.as_ref().expect("just built").1
    }

    /// Positions and velocities of everyone, in the order they were added.
    pub(crate) fn states(&self, physics: &Physics) -> Vec<PersonState> {
        self.people
            .iter()
            .filter_map(|p| {
                let rb = physics.rapier().bodies.get(p.body)?;
                let (t, v) = (rb.translation(), rb.linvel());
                Some(PersonState {
                    id: p.id,
                    x: t.x as f64,
                    y: t.y as f64,
                    radius: p.spec.radius,
                    vx: v.x as f64,
                    vy: v.y as f64,
                    body: p.body,
                })
            })
            .collect()
    }

    /// One person's state.
    pub(crate) fn state(&self, physics: &Physics, id: PersonId) -> Option<PersonState> {
        let p = self.get(id)?;
        self.states(physics).into_iter().find(|s| s.body == p.body)
    }

    /// The person with this id.
    pub(super) fn get(&self, id: PersonId) -> Option<&Person> {
        self.people.iter().find(|p| p.id == id)
    }

    /// The spec a person was added with.
    pub(crate) fn spec_of(&self, id: PersonId) -> Option<&PersonSpec> {
        self.get(id).map(|p| &p.spec)
    }

    /// The collider of a person.
    pub(crate) fn collider_of(&self, id: PersonId) -> Option<rapier2d::prelude::ColliderHandle> {
        self.get(id).map(|p| p.collider)
    }

    /// The social-force parameters everyone walks by.
    pub(crate) fn params(&self) -> SocialForceParams {
        self.params
    }

    /// Replaces the social-force parameters for everyone.
    pub(crate) fn set_params(&mut self, params: SocialForceParams) {
        self.params = params;
    }
}
