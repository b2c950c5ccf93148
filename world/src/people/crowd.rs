//! The crowd: every person in a world, the clearance grid they plan on (rebuilt when a door
//! changes), and the per-step steering that turns social forces into body velocities.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::parry::shape::SharedShape;
use rapier2d::prelude::*;

use super::navgrid::NavGrid;
use super::person::Person;
use super::social_force::{Neighbour, Surroundings, acceleration};
use super::spec::{PersonId, PersonState, SocialForceParams};
use super::tables::{WalkerTables, tables_for};
use crate::lidar::{Mailbox, StaticGrid};
use crate::map::MapSpec;
use crate::physics::{ColliderKind, DoorStates};

/// Resolution of the people's planning grid, metres.
pub(crate) const NAV_RESOLUTION: f64 = 0.1;
/// People never walk faster than this multiple of their preferred speed (pedsim's vmax).
const MAX_SPEED_FACTOR: f64 = 1.3;

/// SplitMix64 finaliser: independent per-person streams from one crowd seed, so adding a person
/// does not change the random choices of the others.
pub(crate) fn mix_seed(seed: u64, id: u64) -> u64 {
    let mut z = seed ^ id.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// All people in a world.
pub struct Crowd {
    pub(crate) seed: u64,
    pub(crate) next_id: u64,
    pub(crate) people: Vec<Person>,
    pub(crate) params: SocialForceParams,
    /// The grid for one door state (the `open` flags in map order), with its per-radius
    /// planning tables.
    nav: Option<(Vec<bool>, NavGrid, Vec<WalkerTables>)>,
    /// Placement RNG (start positions of crowds).
    pub(crate) rng: Xoshiro256PlusPlus,
}

impl Crowd {
    /// An empty crowd whose random choices derive from `seed`.
    pub fn new(seed: u64) -> Self {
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
    pub(crate) fn states(&self, physics: &PhysicsWorld) -> Vec<PersonState> {
        self.people
            .iter()
            .filter_map(|p| {
                let rb = physics.bodies.get(p.body)?;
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

    /// Sets every person's velocity for the coming `dt` seconds (one steering period).
    pub(crate) fn pre_step(
        &mut self,
        physics: &mut PhysicsWorld,
        spec: &MapSpec,
        doors: &DoorStates,
        statics: &StaticGrid,
        dt: f64,
    ) {
        if self.people.is_empty() {
            return;
        }
        self.nav(spec, doors);
        let states = self.states(physics);
        let params = self.params;
        let (_, nav, tables) = self.nav.as_mut().expect("built above");
        let table_of: Vec<usize> = self
            .people
            .iter()
            .map(|p| tables_for(tables, nav, p.spec.radius))
            .collect();
        let (nav, tables) = (&*nav, &*tables);
        let movers = movers(physics);
        let closed_doors = fixed_extras(physics, statics, doors);
        let mut mailbox = Mailbox::new(statics);
        let mut obstacles = Vec::new();
        let mut neighbours: Vec<Neighbour> = Vec::new();
        let mut near_movers: Points = Vec::new();
        let mut velocities = Vec::with_capacity(self.people.len());
        for ((person, me), &t) in self.people.iter_mut().zip(&states).zip(&table_of) {
            let pos = (me.x, me.y);
            let mine = &tables[t];
            let desired = person.desired_velocity(nav, mine, pos, dt);
            // Buffers reused person after person (same contents, no allocation per person).
            neighbours.clear();
            neighbours.extend(
                states
                    .iter()
                    .filter(|o| {
                        let (dx, dy) = (o.x - me.x, o.y - me.y);
                        o.id != me.id && dx * dx + dy * dy < 9.0
                    })
                    .map(|o| Neighbour {
                        x: o.x,
                        y: o.y,
                        radius: o.radius,
                    }),
            );
            obstacles.clear();
            let p = Vector::new(pos.0 as f32, pos.1 as f32);
            statics.nearest_points(p, params.obstacle_range, &mut mailbox, &mut obstacles);
            mover_points(&closed_doors, pos, params.obstacle_range, &mut obstacles);
            near_movers.clear();
            mover_points(&movers, pos, params.mover_range, &mut near_movers);
            let around = Surroundings {
                neighbours: &neighbours,
                obstacles: &obstacles,
                movers: &near_movers,
            };
            let a = acceleration(&params, pos, (me.vx, me.vy), me.radius, desired, &around);
            let (mut vx, mut vy) = (me.vx + a.0 * dt, me.vy + a.1 * dt);
            let vmax = MAX_SPEED_FACTOR * person.spec.speed;
            let v = vx.hypot(vy);
            if v > vmax {
                vx *= vmax / v;
                vy *= vmax / v;
            }
            velocities.push((person.body, vx, vy));
        }
        for (body, vx, vy) in velocities {
            if let Some(rb) = physics.bodies.get_mut(body) {
                rb.set_linvel(Vector::new(vx as f32, vy as f32), true);
            }
        }
    }

    /// The person with this id.
    pub(crate) fn get(&self, id: PersonId) -> Option<&Person> {
        self.people.iter().find(|p| p.id == id)
    }
}

/// A list of world points, metres.
type Points = Vec<(f64, f64)>;

/// The parentless solids that are not in the static grid, at their current pose: closed doors,
/// and colliders someone inserted besides the map's (listed only when the collider count says
/// there are any). With the grid's walls and furniture these are what the wall force sees.
fn fixed_extras(
    physics: &PhysicsWorld,
    statics: &StaticGrid,
    doors: &DoorStates,
) -> Vec<(SharedShape, Pose)> {
    let mut out: Vec<(SharedShape, Pose)> = doors
        .iter()
        .filter(|d| !d.open)
        .filter_map(|d| physics.colliders.get(d.collider))
        .filter(|c| c.is_enabled() && !c.is_sensor())
        .map(|c| (c.shared_shape().clone(), *c.position()))
        .collect();
    let attached: usize = physics
        .bodies
        .iter()
        .map(|(_, rb)| rb.colliders().len())
        .sum();
    if physics.colliders.len() > statics.len() + doors.len() + attached {
        for (_, c) in physics.colliders.iter() {
            if c.parent().is_none()
                && c.is_enabled()
                && !c.is_sensor()
                && !matches!(
                    ColliderKind::of(c),
                    ColliderKind::Door(_) | ColliderKind::Static(_)
                )
            {
                out.push((c.shared_shape().clone(), *c.position()));
            }
        }
    }
    out
}

/// Every collider on a body that is not a person (robots, pushed boxes), at its current pose.
/// There are few, so they are listed once per step instead of searched per person.
fn movers(physics: &PhysicsWorld) -> Vec<(SharedShape, Pose)> {
    let mut out = Vec::new();
    for (_, rb) in physics.bodies.iter() {
        for ch in rb.colliders() {
            if let Some(c) = physics.colliders.get(*ch)
                && c.is_enabled()
                && !c.is_sensor()
                && !matches!(ColliderKind::of(c), ColliderKind::Person(_))
            {
                let local = c.position_wrt_parent().copied().unwrap_or(Pose::IDENTITY);
                out.push((c.shared_shape().clone(), *rb.position() * local));
            }
        }
    }
    out
}

/// Appends to `out` the nearest points of the movers within `range` of `pos`.
fn mover_points(movers: &[(SharedShape, Pose)], pos: (f64, f64), range: f64, out: &mut Points) {
    let p = Vector::new(pos.0 as f32, pos.1 as f32);
    out.extend(
        movers
            .iter()
            .map(|(shape, pose)| {
                let proj = shape.project_point(pose, p, true);
                (proj.point.x as f64, proj.point.y as f64)
            })
            .filter(|q| {
                let (dx, dy) = (q.0 - pos.0, q.1 - pos.1);
                dx * dx + dy * dy <= range * range
            }),
    );
}
