//! `Physics`: the map's static solids and doors in a rapier2d `PhysicsWorld` (no gravity: the
//! simulation is top-down), stepped at a fixed dt, with the bodies robots and people add.

use rapier2d::geometry::{BroadPhaseBvh, BvhOptimizationStrategy};
use rapier2d::prelude::*;

use super::colliders::{ColliderKind, obstacle_collider};
use super::config::WorldConfig;
use super::doors::DoorState;
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::map::MapSpec;

/// The rapier state of one world. The LiDAR reads it, the people set their velocities in it
/// and the facade steps it; none of them is known here. `Send`, so a runner can simulate
/// independent seeds on different threads.
pub(crate) struct Physics {
    config: WorldConfig,
    rapier: PhysicsWorld,
    time: f64,
    steps: u64,
    doors: Vec<DoorState>,
    static_colliders: Vec<ColliderHandle>,
    unknown_colliders: Vec<ColliderHandle>,
}

impl Physics {
    /// Builds the state: one static collider per wall and box, one per run of unknown space
    /// (kept apart: bodies collide with it, the LiDAR does not see it), one per door
    /// (disabled while the door is open). Refuses an invalid spec or config.
    pub(crate) fn new(spec: &MapSpec, config: WorldConfig) -> Result<Physics, WorldError> {
        let source = format!("<map {}>", spec.name);
        spec.validate(&source)?;
        config.validate()?;
        let mut rapier = empty_world(&config);
        let static_colliders: Vec<ColliderHandle> = spec
            .known_obstacles()
            .iter()
            .enumerate()
            .map(|(i, o)| {
                rapier.insert_collider(obstacle_collider(o, ColliderKind::Static(i as u64)), None)
            })
            .collect();
        let unknown_colliders: Vec<ColliderHandle> = spec
            .unknown_obstacles()
            .iter()
            .enumerate()
            .map(|(i, o)| {
                rapier.insert_collider(obstacle_collider(o, ColliderKind::Unknown(i as u64)), None)
            })
            .collect();
        let doors = spec
            .doors
            .iter()
            .enumerate()
            .map(|(i, d)| DoorState::insert(&mut rapier, i, d))
            .collect();
        // Put the static colliders into the broad phase now, so ray casts work before the first
        // step. Safe here: there are no bodies yet whose island bookkeeping this could skip.
        rapier.detect_collisions(&(), &());
        Ok(Physics {
            config,
            rapier,
            time: 0.0,
            steps: 0,
            doors,
            static_colliders,
            unknown_colliders,
        })
    }

    /// The configuration this state was built with.
    pub(crate) fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// The fixed step, seconds.
    pub(crate) fn dt(&self) -> f64 {
        self.config.dt
    }

    /// Simulated time since construction, seconds (`steps() * dt()`, without accumulated
    /// rounding).
    pub(crate) fn time(&self) -> f64 {
        self.time
    }

    /// Number of steps taken.
    pub(crate) fn steps(&self) -> u64 {
        self.steps
    }

    /// Advances by one fixed step: rapier integrates every body and resolves contacts.
    pub(crate) fn step(&mut self) {
        self.rapier.step();
        self.steps += 1;
        self.time = self.steps as f64 * self.config.dt;
    }

    /// The rapier world, read-only.
    pub(crate) fn rapier(&self) -> &PhysicsWorld {
        &self.rapier
    }

    /// The rapier world, for inserting bodies and applying forces.
    pub(crate) fn rapier_mut(&mut self) -> &mut PhysicsWorld {
        &mut self.rapier
    }

    /// The doors' run-time states, in map order.
    pub(crate) fn door_states(&self) -> &[DoorState] {
        &self.doors
    }

    /// The doors' run-time states, for switching them.
    pub(super) fn door_states_mut(&mut self) -> (&mut [DoorState], &mut ColliderSet) {
        (&mut self.doors, &mut self.rapier.colliders)
    }

    /// The static colliders the LiDAR sees (walls, boxes, imported occupied cells), in map
    /// order.
    pub(crate) fn static_colliders(&self) -> &[ColliderHandle] {
        &self.static_colliders
    }

    /// The colliders of unknown space (solid to bodies, not seen by the LiDAR), in map order.
    pub(crate) fn unknown_colliders(&self) -> &[ColliderHandle] {
        &self.unknown_colliders
    }

    /// Moves a body to `pose` and zeroes its velocities and accumulated forces (the kidnap).
    pub(crate) fn teleport(
        &mut self,
        body: RigidBodyHandle,
        pose: Pose2,
    ) -> Result<(), WorldError> {
        if !pose.is_finite() {
            return Err(WorldError::invalid(
                "<teleport>",
                "pose",
                "finite x, y, yaw",
                format!("{pose:?}"),
            ));
        }
        let rb = self
            .rapier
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
    pub(crate) fn body_pose(&self, body: RigidBodyHandle) -> Option<Pose2> {
        self.rapier
            .bodies
            .get(body)
            .map(|rb| Pose2::from_physics(rb.position()))
    }
}

/// A rapier world with no gravity and `config`'s step, solver and speculative margin, and the
/// broad phase's incremental optimization off unless asked for.
fn empty_world(config: &WorldConfig) -> PhysicsWorld {
    let mut rapier = PhysicsWorld::new();
    rapier.gravity = Vector::ZERO;
    rapier.integration_parameters.dt = config.dt as f32;
    rapier.integration_parameters.num_solver_iterations = config.solver_iterations;
    rapier.integration_parameters.normalized_prediction_distance =
        config.prediction_distance as f32;
    if !config.broad_phase_optimization {
        rapier.broad_phase =
            BroadPhaseBvh::with_optimization_strategy(BvhOptimizationStrategy::None);
    }
    rapier
}

#[cfg(test)]
mod tests {
    use super::*;

    fn apartment() -> Physics {
        Physics::new(&MapSpec::apartment(), WorldConfig::default()).unwrap()
    }

    fn assert_send<T: Send>() {}

    #[test]
    fn physics_is_send() {
        assert_send::<Physics>();
    }

    #[test]
    fn apartment_has_one_collider_per_solid() {
        let p = apartment();
        let spec = MapSpec::apartment();
        assert_eq!(
            p.static_colliders().len(),
            spec.walls.len() + spec.boxes.len()
        );
        assert_eq!(
            p.rapier().colliders.len(),
            spec.walls.len() + spec.boxes.len() + spec.doors.len()
        );
        assert_eq!(p.rapier().gravity, Vector::ZERO);
    }

    #[test]
    fn bad_configs_are_refused() {
        // dt and prediction_distance also refuse what f32 turns into 0 or inf.
        for bad in [0.0, -5.0, f64::NAN, f64::INFINITY, 1e-50, 1e39, 2.0] {
            let cfg = WorldConfig {
                prediction_distance: bad,
                ..WorldConfig::default()
            };
            let err = Physics::new(&MapSpec::apartment(), cfg)
                .err()
                .expect("refused");
            assert!(err.to_string().contains("prediction_distance"), "{err}");
            let cfg = WorldConfig {
                dt: bad,
                ..WorldConfig::default()
            };
            let err = Physics::new(&MapSpec::apartment(), cfg)
                .err()
                .expect("refused");
            assert!(
                err.to_string()
                    .contains("dt: expected a step in (0, 1] seconds"),
                "{err}"
            );
        }
        let cfg = WorldConfig {
            solver_iterations: 0,
            ..WorldConfig::default()
        };
        assert!(Physics::new(&MapSpec::apartment(), cfg).is_err());
    }

    #[test]
    fn time_advances_by_dt() {
        let mut p = apartment();
        for _ in 0..100 {
            p.step();
        }
        assert_eq!(p.steps(), 100);
        assert!((p.time() - 100.0 * p.dt()).abs() < 1e-12);
        assert!((p.time() - 2.0).abs() < 1e-12, "100 steps of 0.02 s");
    }

    #[test]
    fn teleport_moves_and_stops_a_body() {
        let mut p = apartment();
        let (h, _) = p.rapier_mut().insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(2.0, 2.0))
                .linvel(Vector::new(1.0, 0.0)),
            ColliderBuilder::ball(0.2),
        );
        p.step();
        p.teleport(h, Pose2::new(6.0, 4.75, 1.0)).unwrap();
        let q = p.body_pose(h).unwrap();
        assert!(
            (q.x - 6.0).abs() < 1e-6 && (q.y - 4.75).abs() < 1e-6 && (q.yaw - 1.0).abs() < 1e-6
        );
        assert_eq!(p.rapier().bodies[h].linvel(), Vector::ZERO);
        p.step();
        let q = p.body_pose(h).unwrap();
        assert!(
            (q.x - 6.0).abs() < 1e-6,
            "a teleported body stays put: {q:?}"
        );
        assert!(p.teleport(h, Pose2::new(f64::NAN, 0.0, 0.0)).is_err());
    }
}
