//! The per-update steering: every person's desired velocity from their path, the social forces
//! of the people, walls, closed doors and robots around them, and the resulting velocity set
//! on their rapier body (which then resolves the hard contacts).

use rapier2d::parry::shape::SharedShape;
use rapier2d::prelude::*;

use super::crowd::Crowd;
use super::social_force::{Neighbour, Surroundings, acceleration};
use crate::lidar::{Mailbox, StaticGrid};
use crate::map::MapSpec;
use crate::nav::tables_for;
use crate::physics::{ColliderKind, DoorStates, Physics};

/// People never walk faster than this multiple of their preferred speed (pedsim's vmax).
const MAX_SPEED_FACTOR: f64 = 1.3;

/// A list of world points, metres.
type Points = Vec<(f64, f64)>;

impl Crowd {
    /// Sets every person's velocity for the coming `dt` seconds (one steering period).
    /// `statics` is the grid over `physics`' static colliders (their nearest points are the
    /// walls a person feels).
    pub(crate) fn pre_step(
        &mut self,
        physics: &mut Physics,
        spec: &MapSpec,
        statics: &StaticGrid,
        dt: f64,
    ) {
        if self.people.is_empty() {
            return;
        }
        let velocities = self.steer(physics, spec, statics, dt);
        for (body, vx, vy) in velocities {
            if let Some(rb) = physics.rapier_mut().bodies.get_mut(body) {
                rb.set_linvel(Vector::new(vx as f32, vy as f32), true);
            }
        }
    }

    /// Every person's new velocity `(body, vx, vy)`, in the order they were added.
    fn steer(
        &mut self,
        physics: &Physics,
        spec: &MapSpec,
        statics: &StaticGrid,
        dt: f64,
    ) -> Vec<(RigidBodyHandle, f64, f64)> {
        let doors = physics.door_states();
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
        let movers = movers(physics.rapier());
        let closed_doors = fixed_extras(physics, statics, doors);
        let mut mailbox = Mailbox::new(statics);
        let mut obstacles = Vec::new();
        let mut neighbours: Vec<Neighbour> = Vec::new();
        let mut near_movers: Points = Vec::new();
        let mut velocities = Vec::with_capacity(self.people.len());
        for ((person, me), &t) in self.people.iter_mut().zip(&states).zip(&table_of) {
            let pos = (me.x, me.y);
            let desired = person.desired_velocity(nav, &tables[t], pos, dt);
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
        velocities
    }
}

/// The parentless solids that are not in the static grid, at their current pose: closed doors,
/// and colliders someone inserted besides the map's (listed only when the collider count says
/// there are any). With the grid's walls and furniture these are what the wall force sees.
fn fixed_extras(
    physics: &Physics,
    statics: &StaticGrid,
    doors: &DoorStates,
) -> Vec<(SharedShape, Pose)> {
    let rapier = physics.rapier();
    let mut out: Vec<(SharedShape, Pose)> = doors
        .iter()
        .filter(|d| !d.open)
        .filter_map(|d| rapier.colliders.get(d.collider))
        .filter(|c| c.is_enabled() && !c.is_sensor())
        .map(|c| (c.shared_shape().clone(), *c.position()))
        .collect();
    let attached: usize = rapier
        .bodies
        .iter()
        .map(|(_, rb)| rb.colliders().len())
        .sum();
    // Unknown space is left to the planner's clearance and the physics' contacts (its runs
    // are many on a scanned map; listing them per step would cost more than the walk).
    let unknown = physics.unknown_colliders().len();
    if rapier.colliders.len() > statics.len() + unknown + doors.len() + attached {
        for (_, c) in rapier.colliders.iter() {
            if c.parent().is_none()
                && c.is_enabled()
                && !c.is_sensor()
                && !matches!(
                    ColliderKind::of(c),
                    ColliderKind::Door(_) | ColliderKind::Static(_) | ColliderKind::Unknown(_)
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
fn movers(rapier: &PhysicsWorld) -> Vec<(SharedShape, Pose)> {
    let mut out = Vec::new();
    for (_, rb) in rapier.bodies.iter() {
        for ch in rb.colliders() {
            if let Some(c) = rapier.colliders.get(*ch)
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
