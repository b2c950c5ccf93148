//! `World`: the map's static solids and doors in a rapier2d `PhysicsWorld` (no gravity: the
//! simulation is top-down), stepped at a fixed dt, plus the people who walk in it.

use rapier2d::geometry::{BroadPhaseBvh, BvhOptimizationStrategy};
use rapier2d::prelude::*;

use super::colliders::{ColliderKind, obstacle_collider};
use super::config::WorldConfig;
use super::doors::DoorState;
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::lidar::StaticGrid;
use crate::map::MapSpec;
use crate::people::Crowd;

/// The simulated world. Owns the rapier `PhysicsWorld`; robots insert their bodies through
/// [`World::physics_mut`] and apply forces before each [`World::step`]. `Send`, so a runner can
/// simulate independent seeds on different threads.
pub struct World {
    pub(crate) spec: MapSpec,
    pub(crate) config: WorldConfig,
    pub(crate) physics: PhysicsWorld,
    pub(crate) time: f64,
    pub(crate) steps: u64,
    pub(crate) doors: Vec<DoorState>,
    pub(crate) static_colliders: Vec<ColliderHandle>,
    /// The static colliders binned for the LiDAR's ray casts.
    pub(crate) static_grid: StaticGrid,
    pub(crate) crowd: Crowd,
}

impl World {
    /// Builds the world: one static collider per wall and box, one per door (disabled while the
    /// door is open). Refuses an invalid spec or config.
    pub fn new(spec: &MapSpec, config: WorldConfig) -> Result<World, WorldError> {
        let source = format!("<map {}>", spec.name);
        spec.validate(&source)?;
        // Both reach rapier as f32: a value that is positive as f64 but 0 or inf as f32
        // (1e-50, 1e39) is as wrong as a negative one.
        let in_range = |v: f64, max: f64| (v as f32) > 0.0 && v <= max;
        if !in_range(config.dt, 1.0) {
            return Err(WorldError::invalid(
                "<world config>",
                "dt",
                "a step in (0, 1] seconds",
                config.dt.to_string(),
            ));
        }
        if !in_range(config.prediction_distance, 1.0) {
            return Err(WorldError::invalid(
                "<world config>",
                "prediction_distance",
                "a distance in (0, 1] metres",
                config.prediction_distance.to_string(),
            ));
        }
        if config.solver_iterations == 0 {
            return Err(WorldError::invalid(
                "<world config>",
                "solver_iterations",
                "at least 1",
                "0",
            ));
        }
        if !(config.people_rate_hz.is_finite() && config.people_rate_hz > 0.0) {
            return Err(WorldError::invalid(
                "<world config>",
                "people_rate_hz",
                "a steering rate > 0 Hz",
                config.people_rate_hz.to_string(),
            ));
        }
        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::ZERO;
        physics.integration_parameters.dt = config.dt as f32;
        physics.integration_parameters.num_solver_iterations = config.solver_iterations;
        physics
            .integration_parameters
            .normalized_prediction_distance = config.prediction_distance as f32;
        if !config.broad_phase_optimization {
            physics.broad_phase =
                BroadPhaseBvh::with_optimization_strategy(BvhOptimizationStrategy::None);
        }

        let static_colliders: Vec<ColliderHandle> = spec
            .static_obstacles()
            .iter()
            .enumerate()
            .map(|(i, o)| {
                physics.insert_collider(obstacle_collider(o, ColliderKind::Static(i as u64)), None)
            })
            .collect();
        let doors = spec
            .doors
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let mut c = obstacle_collider(
                    &crate::geometry::Obstacle::from_rect(&d.rect),
                    ColliderKind::Door(i as u64),
                );
                c.set_enabled(!d.open);
                DoorState {
                    id: d.id.clone(),
                    collider: physics.insert_collider(c, None),
                    open: d.open,
                }
            })
            .collect();
        // Put the static colliders into the broad phase now, so ray casts work before the first
        // step. Safe here: there are no bodies yet whose island bookkeeping this could skip.
        physics.detect_collisions(&(), &());
        let static_grid = StaticGrid::build(&physics.colliders, &static_colliders);
        Ok(World {
            spec: spec.clone(),
            crowd: Crowd::new(config.seed),
            config,
            physics,
            time: 0.0,
            steps: 0,
            doors,
            static_colliders,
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
        &self.config
    }

    /// The fixed physics step, seconds.
    pub fn dt(&self) -> f64 {
        self.config.dt
    }

    /// Simulated time since construction, seconds (`steps() * dt()`, without accumulated
    /// rounding).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Number of steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Advances by one fixed step: people choose their velocities (social force; every
    /// [`WorldConfig::people_steer_every`] steps, starting with the first), then rapier
    /// integrates every body and resolves contacts.
    pub fn step(&mut self) {
        let dt = self.config.dt;
        let every = self.config.people_steer_every();
        if self.steps.is_multiple_of(every) {
            self.crowd.pre_step(
                &mut self.physics,
                &self.spec,
                &self.doors,
                &self.static_grid,
                dt * every as f64,
            );
        }
        self.physics.step();
        self.steps += 1;
        self.time = self.steps as f64 * dt;
    }

    /// The rapier world, read-only.
    pub fn physics(&self) -> &PhysicsWorld {
        &self.physics
    }

    /// The rapier world, for inserting bodies and applying forces. Colliders without a parent
    /// body inserted here, like colliders attached to bodies, are seen by the LiDAR at once
    /// (they are tested directly, not through the static grid, which holds only the map's
    /// solids: do not move or remove those).
    pub fn physics_mut(&mut self) -> &mut PhysicsWorld {
        &mut self.physics
    }

    /// Floor friction coefficient at `(x, y)`: the first friction zone containing the point,
    /// else the map's default.
    pub fn friction_at(&self, x: f64, y: f64) -> f64 {
        self.spec.friction_at(x, y)
    }

    /// Moves a body to `pose` and zeroes its velocities and accumulated forces (the kidnap).
    pub fn teleport(&mut self, body: RigidBodyHandle, pose: Pose2) -> Result<(), WorldError> {
        if !pose.is_finite() {
            return Err(WorldError::invalid(
                "<teleport>",
                "pose",
                "finite x, y, yaw",
                format!("{pose:?}"),
            ));
        }
        let rb = self
            .physics
            .bodies
            .get_mut(body)
            .ok_or_else(|| WorldError::Unsatisfiable {
                what: "teleport".into(),
                problem: format!("no rigid body {body:?} in this world"),
            })?;
        rb.set_position(pose.to_physics(), true);
        rb.set_linvel(Vector::ZERO, true);
        rb.set_angvel(0.0, true);
        rb.reset_forces(true);
        rb.reset_torques(true);
        Ok(())
    }

    /// Pose of a body in the world frame.
    pub fn body_pose(&self, body: RigidBodyHandle) -> Option<Pose2> {
        self.physics
            .bodies
            .get(body)
            .map(|rb| Pose2::from_physics(rb.position()))
    }

    /// The static colliders (walls, boxes, imported cells), in map order.
    pub fn static_colliders(&self) -> &[ColliderHandle] {
        &self.static_colliders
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
    fn apartment_has_one_collider_per_solid() {
        let w = World::apartment();
        let spec = MapSpec::apartment();
        assert_eq!(
            w.static_colliders().len(),
            spec.walls.len() + spec.boxes.len()
        );
        assert_eq!(
            w.physics().colliders.len(),
            spec.walls.len() + spec.boxes.len() + spec.doors.len()
        );
        assert_eq!(w.physics().gravity, Vector::ZERO);
    }

    #[test]
    fn people_steer_at_their_configured_rate() {
        let c = WorldConfig::default();
        // 25 Hz at the default 50 Hz physics: every 2nd step.
        assert_eq!(
            (c.dt, c.people_rate_hz, c.people_steer_every()),
            (0.02, 25.0, 2)
        );
        let fast = WorldConfig {
            people_rate_hz: 1000.0, // faster than physics: every step
            ..WorldConfig::default()
        };
        assert_eq!(fast.people_steer_every(), 1);
        for bad in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            let cfg = WorldConfig {
                people_rate_hz: bad,
                ..WorldConfig::default()
            };
            assert!(World::new(&MapSpec::apartment(), cfg).is_err(), "{bad}");
        }
        // dt and prediction_distance also refuse what f32 turns into 0 or inf.
        for bad in [0.0, -5.0, f64::NAN, f64::INFINITY, 1e-50, 1e39, 2.0] {
            let cfg = WorldConfig {
                prediction_distance: bad,
                ..WorldConfig::default()
            };
            let err = World::new(&MapSpec::apartment(), cfg)
                .err()
                .expect("refused");
            assert!(err.to_string().contains("prediction_distance"), "{err}");
            let cfg = WorldConfig {
                dt: bad,
                ..WorldConfig::default()
            };
            let err = World::new(&MapSpec::apartment(), cfg)
                .err()
                .expect("refused");
            assert!(
                err.to_string()
                    .contains("dt: expected a step in (0, 1] seconds"),
                "{err}"
            );
        }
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
    fn teleport_moves_and_stops_a_body() {
        let mut w = World::apartment();
        let (h, _) = w.physics_mut().insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(2.0, 2.0))
                .linvel(Vector::new(1.0, 0.0)),
            ColliderBuilder::ball(0.2),
        );
        w.step();
        w.teleport(h, Pose2::new(6.0, 4.75, 1.0)).unwrap();
        let p = w.body_pose(h).unwrap();
        assert!(
            (p.x - 6.0).abs() < 1e-6 && (p.y - 4.75).abs() < 1e-6 && (p.yaw - 1.0).abs() < 1e-6
        );
        assert_eq!(w.physics().bodies[h].linvel(), Vector::ZERO);
        w.step();
        let p = w.body_pose(h).unwrap();
        assert!(
            (p.x - 6.0).abs() < 1e-6,
            "a teleported body stays put: {p:?}"
        );
    }
}
