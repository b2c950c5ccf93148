//! "Is something close ahead?": the free distance in front of the robot's footprint, from
//! ray casts into the world or from the robot's own LiDAR scan.

use world::{LaserScan, Pose2, World};

use crate::drive::Robot;
use crate::error::RobotError;

/// Free distance ahead of the footprint (m), by `rays` parallel ray casts spread across the
/// footprint's width (its reach on both sides), each from the robot's centre along its heading
/// and measured from the footprint's front (its reach); `range` caps the answer. People,
/// doors and furniture count; the robot itself does not.
pub fn obstacle_ahead(
    world: &World,
    robot: &Robot,
    range: f64,
    rays: usize,
) -> Result<f64, RobotError> {
    free_along(world, robot, range, rays, 0.0)
}

/// Free distance behind the footprint (m), as [`obstacle_ahead`] with the rays cast backwards
/// (for a robot reversing).
pub fn obstacle_behind(
    world: &World,
    robot: &Robot,
    range: f64,
    rays: usize,
) -> Result<f64, RobotError> {
    free_along(world, robot, range, rays, std::f64::consts::PI)
}

/// Free distance along the heading `yaw + turn` (see [`obstacle_ahead`]).
fn free_along(
    world: &World,
    robot: &Robot,
    range: f64,
    rays: usize,
    turn: f64,
) -> Result<f64, RobotError> {
    let pose = robot.true_pose(world)?;
    let heading = pose.yaw + turn;
    let reach = robot.model().footprint.reach();
    let (s, c) = heading.sin_cos();
    let n = rays.max(1);
    let mut best = range;
    // The moving shapes (people, doors) posed once for all the rays.
    let mut caster = world.ray_caster(Some(robot.body()));
    for k in 0..n {
        let offset = if n == 1 {
            0.0
        } else {
            reach * (2.0 * k as f64 / (n - 1) as f64 - 1.0)
        };
        let (x, y) = (pose.x - s * offset, pose.y + c * offset);
        if let Some(t) = caster.cast(x, y, heading, range + reach) {
            best = best.min((t - reach).max(0.0));
        }
    }
    Ok(best)
}

/// Free distance ahead of a footprint of `reach` metres (front and half-width), from a scan
/// taken at `laser` (the mount pose in the base frame; `inverted` flips the bearings): the
/// nearest valid return inside the corridor `|y| < reach`, `x > 0` of the base frame, minus
/// the reach; `range` when there is none.
pub fn obstacle_ahead_in_scan(
    scan: &LaserScan,
    laser: Pose2,
    inverted: bool,
    reach: f64,
    range: f64,
) -> f64 {
    let sign = if inverted { -1.0 } else { 1.0 };
    let mut best = range;
    for (i, &r) in scan.ranges.iter().enumerate() {
        if !scan.is_valid_return(i) {
            continue;
        }
        let bearing = laser.yaw + sign * scan.bearing(i);
        let (x, y) = (
            laser.x + r as f64 * bearing.cos(),
            laser.y + r as f64 * bearing.sin(),
        );
        if x > 0.0 && y.abs() < reach {
            best = best.min((x - reach).max(0.0));
        }
    }
    best
}
