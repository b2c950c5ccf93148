//! `World`: the map, its rapier state, the grid the LiDAR casts against and the people, built
//! together and stepped together.

use rapier2d::prelude::*;

use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::lidar::StaticGrid;
use crate::map::MapSpec;
use crate::people::Crowd;
use crate::physics::{Physics, WorldConfig};

/// The simulated world. Owns the rapier `PhysicsWorld`; robots insert their bodies through
/// [`World::physics_mut`] and apply forces before each [`World::step`]. `Send`, so a runner can
/// simulate independent seeds on different threads.
pub struct World {
    pub(super) spec: MapSpec,
    pub(super) physics: Physics,
    /// The static colliders binned for the LiDAR's ray casts and the people's wall forces.
    pub(super) static_grid: StaticGrid,
    pub(super) crowd: Crowd,
}

impl World {
    /// Builds the world: one static collider per wall and box, one per run of unknown space
    /// (left out of the LiDAR's grid), one per door (disabled while the door is open). Refuses
    /// an invalid spec or config.
    pub fn new(spec: &MapSpec, config: WorldConfig) -> Result<World, WorldError> {
        let physics = Physics::new(spec, config)?;
        let static_grid =
            StaticGrid::build(&physics.rapier().colliders, physics.static_colliders());
        Ok(World {
            spec: spec.clone(),
            crowd: Crowd::new(physics.config().seed),
            physics,
            static_grid,
        })
    }

    /// The Apartment with the default configuration.
    pub fn apartment() -> World {
        // The embedded map and the default config are valid (pinned by tests).
        World::new(&MapSpec::apartment(), WorldConfig::default()).expect("the Apartment builds")
    }

    /// The map this world was built from (doors in their initial state).
    pub fn spec(&self) -> &MapSpec {
        &self.spec
    }

    /// The configuration this world was built with.
    pub fn config(&self) -> &WorldConfig {
        self.physics.config()
    }

    /// The fixed physics step, seconds.
    pub fn dt(&self) -> f64 {
        self.physics.dt()
    }

    /// Simulated time since construction, seconds (`steps() * dt()`, without accumulated
    /// rounding).
    pub fn time(&self) -> f64 {
        self.physics.time()
    }

    /// Number of steps taken.
    pub fn steps(&self) -> u64 {
        self.physics.steps()
    }

    /// Advances by one fixed step: people choose their velocities (social force; every
    /// [`WorldConfig::people_steer_every`] steps, starting with the first), then rapier
    /// integrates every body and resolves contacts.
    pub fn step(&mut self) {
        let every = self.physics.config().people_steer_every();
        if self.physics.steps().is_multiple_of(every) {
            let period = self.physics.dt() * every as f64;
            self.crowd
                .pre_step(&mut self.physics, &self.spec, &self.static_grid, period);
        }
        self.physics.step();
    }

    /// The rapier world, read-only.
    pub fn physics(&self) -> &PhysicsWorld {
        self.physics.rapier()
    }

    /// The rapier world, for inserting bodies and applying forces. Colliders without a parent
    /// body inserted here, like colliders attached to bodies, are seen by the LiDAR at once
    /// (they are tested directly, not through the static grid, which holds only the map's
    /// solids: do not move or remove those).
    pub fn physics_mut(&mut self) -> &mut PhysicsWorld {
        self.physics.rapier_mut()
    }

    /// Floor friction coefficient at `(x, y)`: the first friction zone containing the point,
    /// else the map's default.
    pub fn friction_at(&self, x: f64, y: f64) -> f64 {
        self.spec.friction_at(x, y)
    }

    /// Moves a body to `pose` and zeroes its velocities and accumulated forces (the kidnap).
    pub fn teleport(&mut self, body: RigidBodyHandle, pose: Pose2) -> Result<(), WorldError> {
        self.physics.teleport(body, pose)
    }

    /// Pose of a body in the world frame.
    pub fn body_pose(&self, body: RigidBodyHandle) -> Option<Pose2> {
        self.physics.body_pose(body)
    }

    /// The static colliders the LiDAR sees (walls, boxes, imported occupied cells), in map
    /// order.
    pub fn static_colliders(&self) -> &[ColliderHandle] {
        self.physics.static_colliders()
    }

    /// The colliders of the map's unknown space (solid to bodies, unseen by the LiDAR), in map
    /// order.
    pub fn unknown_colliders(&self) -> &[ColliderHandle] {
        self.physics.unknown_colliders()
    }

    /// Opens (`open = true`) or closes a door by id. Takes effect at once for the LiDAR and at
    /// the next step for contacts.
    pub fn set_door(&mut self, id: &str, open: bool) -> Result<(), WorldError> {
        self.physics.set_door(id, open)
    }

    /// The state of a door, `None` for an unknown id.
    pub fn door_open(&self, id: &str) -> Option<bool> {
        self.physics.door_open(id)
    }

    /// Every door's id and current state, in map order.
    pub fn doors(&self) -> Vec<(String, bool)> {
        self.physics.doors()
    }

    /// The current state of a door as an override function for rasterizing
    /// (`MapSpec::obstacles_with_doors`).
    pub fn current_door_state(&self, id: &str) -> Option<bool> {
        self.door_open(id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send<T: Send>() {}

    #[test]
    fn world_is_send() {
        assert_send::<World>();
    }

    #[test]
    fn time_advances_by_dt() {
        let mut w = World::apartment();
        for _ in 0..100 {
            w.step();
        }
        assert_eq!(w.steps(), 100);
        assert!((w.time() - 100.0 * w.dt()).abs() < 1e-12);
        assert!((w.time() - 2.0).abs() < 1e-12, "100 steps of 0.02 s");
    }

    #[test]
    fn friction_zone_and_default() {
        let w = World::apartment();
        assert_eq!(w.friction_at(9.0, 1.5), 0.2);
        assert_eq!(w.friction_at(7.9, 1.5), 0.8);
        assert_eq!(w.friction_at(3.0, 3.0), 0.8);
    }

    #[test]
    fn set_door_by_id_and_unknown_id_is_an_error() {
        let mut w = World::apartment();
        assert_eq!(w.door_open("room_b"), Some(true));
        w.set_door("room_b", false).unwrap();
        assert_eq!(w.door_open("room_b"), Some(false));
        assert_eq!(w.current_door_state("room_b"), Some(false));
        let err = w.set_door("room_x", true).unwrap_err().to_string();
        assert!(err.contains("room_x") && err.contains("room_b"), "{err}");
        assert_eq!(w.door_open("room_x"), None);
    }
}
