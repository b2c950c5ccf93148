//! A ready-made driving scene: Rusty on a seeded random tour of the Apartment with a crowd
//! walking. The drive_route benchmark, the `route_profile` example and the determinism tests
//! all drive this scene, so they measure and pin the same thing.

use rand::SeedableRng;
use world::people::CrowdSpec;
use world::{MapSpec, Pose2, World, WorldConfig, Xoshiro256PlusPlus};

use super::driver::Driver;
use super::follower_config::FollowerConfig;
use super::planner::Planner;
use super::tour::random_tour;
use crate::drive::{DriveConfig, Robot};
use crate::error::RobotError;
use crate::urdf::RobotModel;

/// What the scene contains. The world's own seed is `seed`, as is the tour's generator.
#[derive(Debug, Clone)]
pub struct TourSceneSpec {
    /// Seed of the world (people) and of the tour.
    pub seed: u64,
    /// World settings; `seed` above replaces `world.seed`.
    pub world: WorldConfig,
    /// Where Rusty starts, map frame.
    pub start: Pose2,
    /// Random-tour goals.
    pub goals: usize,
    /// Minimum straight-line distance between consecutive goals, metres.
    pub min_leg_m: f64,
    /// People walking random tours.
    pub people: usize,
    /// Their pause range at each goal, seconds.
    pub pause_s: [f64; 2],
    /// Radius around the start that no person may start in, metres.
    pub keep_clear_m: f64,
    /// Route follower control rate, Hz.
    pub control_hz: f64,
}

impl Default for TourSceneSpec {
    /// The benchmark's scene: 10 people, a 6-goal tour from (3.5, 3.0), seed 11.
    fn default() -> Self {
        TourSceneSpec {
            seed: 11,
            world: WorldConfig::default(),
            start: Pose2::new(3.5, 3.0, 0.0),
            goals: 6,
            min_leg_m: 3.0,
            people: 10,
            pause_s: [0.5, 3.0],
            keep_clear_m: 0.8,
            control_hz: 20.0,
        }
    }
}

/// The world, the robot in it, its route driver and the tour's generator (left where the
/// tour finished with it, for anything else the caller wants to draw).
pub struct TourScene {
    /// The Apartment with its crowd.
    pub world: World,
    /// Rusty at `start`.
    pub robot: Robot,
    /// Pure pursuit over the random tour.
    pub driver: Driver,
    /// The tour's generator.
    pub rng: Xoshiro256PlusPlus,
}

impl TourScene {
    /// Builds the scene on the embedded Apartment: plans the tour on a 5 cm raster with 0.3 m
    /// inflation, then adds the crowd and spawns the robot.
    pub fn apartment(spec: &TourSceneSpec) -> Result<TourScene, RobotError> {
        let mut world = World::new(
            &MapSpec::apartment(),
            WorldConfig {
                seed: spec.seed,
                ..spec.world.clone()
            },
        )?;
        let grid = world.rasterize(0.05, &[])?;
        let planner = Planner::new(&grid, 0.3)?;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(spec.seed);
        let start = (spec.start.x, spec.start.y);
        let tour = random_tour(&planner, start, &mut rng, spec.goals, spec.min_leg_m)?;
        world.add_crowd(&CrowdSpec {
            count: spec.people,
            radius: 0.22,
            speed: 1.0,
            pause: spec.pause_s,
            keep_clear: vec![[start.0, start.1, spec.keep_clear_m]],
        })?;
        let robot = Robot::spawn(
            &mut world,
            &RobotModel::rusty(),
            spec.start,
            &DriveConfig::default(),
        )?;
        let driver = Driver::new(tour.waypoints, FollowerConfig::default(), spec.control_hz)?;
        Ok(TourScene {
            world,
            robot,
            driver,
            rng,
        })
    }
}
