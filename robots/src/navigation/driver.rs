//! [`Driver`]: the route follower wired to a robot in a world, at a control rate.

use world::World;

use super::follower::{FollowerState, RouteFollower, Twist};
use super::follower_config::FollowerConfig;
use super::obstacle::{obstacle_ahead, obstacle_behind};
use crate::drive::Robot;
use crate::error::RobotError;

/// What [`Driver::update`] reports.
pub type DriverStatus = FollowerState;

/// Drives a robot along waypoints: every `1 / control_rate_hz` seconds it reads the robot's
/// true pose (the route is the experimenter's, not the localizer's), casts 5 rays ahead for
/// obstacles (and 5 behind while backing off), and sets the follower's twist on the robot.
#[derive(Debug, Clone)]
pub struct Driver {
    follower: RouteFollower,
    period: f64,
    since: f64,
    last: Twist,
}

impl Driver {
    /// A driver for `waypoints` (world frame) commanding at `control_rate_hz` (e.g. 20).
    pub fn new(
        waypoints: Vec<(f64, f64)>,
        config: FollowerConfig,
        control_rate_hz: f64,
    ) -> Result<Driver, RobotError> {
        if !(control_rate_hz.is_finite() && control_rate_hz > 0.0) {
            return Err(RobotError::invalid(
                "<driver>",
                "control_rate_hz",
                "a rate > 0 Hz",
                control_rate_hz,
            ));
        }
        Ok(Driver {
            follower: RouteFollower::new(waypoints, config)?,
            period: 1.0 / control_rate_hz,
            since: f64::INFINITY,
            last: Twist::default(),
        })
    }

    /// Call before every `robot.pre_step`: updates the command when a control period has
    /// elapsed (the first call always does), and returns the follower's state.
    pub fn update(&mut self, world: &World, robot: &mut Robot) -> Result<DriverStatus, RobotError> {
        if self.since >= self.period - 1e-12 {
            let dt = if self.since.is_finite() {
                self.since
            } else {
                self.period
            };
            let pose = robot.true_pose(world)?;
            let range = 2.0;
            let free = obstacle_ahead(world, robot, range, 5)?;
            let behind = if self.follower.state() == FollowerState::BackingOff {
                obstacle_behind(world, robot, range, 5)?
            } else {
                f64::INFINITY
            };
            self.last = self.follower.command_with_rear(pose, free, behind, dt);
            robot.set_twist(self.last.v, self.last.omega);
            self.since = 0.0;
        }
        self.since += world.dt();
        Ok(self.follower.state())
    }

    /// The last commanded twist.
    pub fn twist(&self) -> Twist {
        self.last
    }

    /// The follower (state, path, blocked time).
    pub fn follower(&self) -> &RouteFollower {
        &self.follower
    }
}
