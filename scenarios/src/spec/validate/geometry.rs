//! [`validate_geometry`]: poses and routes against the world's free space.

use crate::spec::error::{At, SpecError, invalid};
use crate::spec::scenario::ScenarioSpec;

use super::common::at;

/// What [`validate_geometry`] needs to know about the world.
pub trait FreeSpace {
    /// True when a disc of radius `clearance` at `(x, y)` touches no static obstacle and lies
    /// inside the map.
    fn is_free(&self, x: f64, y: f64, clearance: f64) -> bool;
    /// True when the map has a door with this id.
    fn has_door(&self, id: &str) -> bool;
}

/// Step along route segments when checking them, metres.
const SEGMENT_STEP_M: f64 = 0.02;

/// Checks poses and routes against the world: the start pose must leave room for the robot
/// (`robot_radius`), every waypoint segment must keep `robot_radius` from every wall and piece
/// of furniture (sampled every 2 cm: the robot could not drive it otherwise), people's routes
/// must not cross solids, and every door named must exist.
pub fn validate_geometry(
    s: &ScenarioSpec,
    file: &str,
    world: &dyn FreeSpace,
    robot_radius: f64,
) -> Result<(), SpecError> {
    // Every start the jitter can draw must fit: the robot's radius plus the jitter.
    let jitter = s.start.as_ref().map_or(0.0, |p| p.value.jitter_xy_m);
    if let Some(p) = &s.start
        && !world.is_free(p.value.x, p.value.y, robot_radius + jitter)
    {
        return Err(invalid(
            file,
            at(p),
            "start",
            format!(
                "a pose with {:.2} m of free space around it (the robot's radius{})",
                robot_radius + jitter,
                if jitter > 0.0 {
                    " plus jitter_xy_m"
                } else {
                    ""
                }
            ),
            format!(
                "({}, {}) inside or touching an obstacle",
                p.value.x, p.value.y
            ),
        ));
    }
    validate_waypoints_free(s, file, world, robot_radius, jitter)?;
    validate_events_free(s, file, world)?;
    for (field, doors) in [
        ("doors", &s.doors),
        ("localizer_map.doors", &s.localizer_map.doors),
    ] {
        if let Some(id) = doors.keys().find(|id| !world.has_door(id)) {
            return Err(invalid(
                file,
                At::default(),
                &format!("{field}.{id}"),
                "a door of the map",
                id.clone(),
            ));
        }
    }
    Ok(())
}

/// Every waypoint is free and every segment keeps `robot_radius` from solids, the first one
/// from anywhere in the start's jitter disc (its edge sampled in 16 directions).
fn validate_waypoints_free(
    s: &ScenarioSpec,
    file: &str,
    world: &dyn FreeSpace,
    robot_radius: f64,
    jitter: f64,
) -> Result<(), SpecError> {
    let Some(w) = &s.route.waypoints else {
        return Ok(());
    };
    let pts = &w.value;
    for (i, p) in pts.iter().enumerate() {
        if !world.is_free(p[0], p[1], 0.0) {
            return Err(invalid(
                file,
                at(w),
                &format!("route.waypoints[{i}]"),
                "a waypoint in free space",
                format!("{p:?} inside an obstacle"),
            ));
        }
    }
    let mut segs: Vec<([f64; 2], [f64; 2], usize)> = pts
        .windows(2)
        .enumerate()
        .map(|(i, w)| (w[0], w[1], i))
        .collect();
    if let Some(p) = &s.start {
        segs.insert(0, ([p.value.x, p.value.y], pts[0], usize::MAX));
        if jitter > 0.0 {
            for k in 0..16 {
                let a = std::f64::consts::TAU * f64::from(k) / 16.0;
                let from = [p.value.x + jitter * a.cos(), p.value.y + jitter * a.sin()];
                segs.insert(0, (from, pts[0], usize::MAX));
            }
        }
    }
    for (a, b, i) in segs {
        if let Some(hit) = first_blocked(world, a, b, robot_radius) {
            let field = if i == usize::MAX {
                "route.waypoints[0]".to_string()
            } else {
                format!("route.waypoints[{}]", i + 1)
            };
            return Err(invalid(
                file,
                at(w),
                &field,
                "a straight segment from the previous point through free space",
                format!(
                    "{a:?} -> {b:?} passes through a wall or obstacle near ({:.2}, {:.2})",
                    hit[0], hit[1]
                ),
            ));
        }
    }
    Ok(())
}

/// Every door an event switches exists, and every appearing person's route is free.
fn validate_events_free(
    s: &ScenarioSpec,
    file: &str,
    world: &dyn FreeSpace,
) -> Result<(), SpecError> {
    for (i, e) in s.events.iter().enumerate() {
        if let Some(d) = &e.door
            && !world.has_door(d)
        {
            return Err(invalid(
                file,
                at(&e.at_s),
                &format!("events[{i}].door"),
                "a door of the map",
                d.clone(),
            ));
        }
        if let Some(p) = &e.person_appears {
            for (j, w) in p.route.windows(2).enumerate() {
                if let Some(hit) = first_blocked(world, w[0], w[1], 0.0) {
                    return Err(invalid(
                        file,
                        at(&e.at_s),
                        &format!("events[{i}].person_appears.route[{}]", j + 1),
                        "a route through free space",
                        format!("blocked near ({:.2}, {:.2})", hit[0], hit[1]),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The first sampled point of segment `a -> b` that is not free, if any.
fn first_blocked(
    world: &dyn FreeSpace,
    a: [f64; 2],
    b: [f64; 2],
    clearance: f64,
) -> Option<[f64; 2]> {
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    let n = (len / SEGMENT_STEP_M).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let u = k as f64 / n as f64;
            [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]
        })
        .find(|p| !world.is_free(p[0], p[1], clearance))
}
