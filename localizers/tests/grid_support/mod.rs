//! Shared fixtures of the grid localizer's tests and benchmark: an apartment-like,
//! deliberately asymmetric 12 x 9 m floor plan at 0.05 m, a driven route through it, scans
//! ray-cast from the map with `core::grid_raycast::cast`, and noise-free odometry reported in
//! an odom frame that differs from the map frame.

#![allow(dead_code)]

use std::f64::consts::PI;

use localizers::cast;
use localizers::{CellState, LaserScan, OccupancyGrid, OdometryControl, Pose2, SensorMount};

/// Map resolution, metres.
pub const MAP_RES: f64 = 0.05;

/// Obstacles of the floor plan as (x0, y0, x1, y1) rectangles in metres.
const WALLS: &[(f64, f64, f64, f64)] = &[
    // Outer walls.
    (0.0, 0.0, 12.0, 0.1),
    (0.0, 8.9, 12.0, 9.0),
    (0.0, 0.0, 0.1, 9.0),
    (11.9, 0.0, 12.0, 9.0),
    // Corridor, y in [4.0, 5.2]: lower wall with doors at x 1.5..2.4 and 8.0..8.9.
    (0.0, 3.9, 1.5, 4.0),
    (2.4, 3.9, 8.0, 4.0),
    (8.9, 3.9, 12.0, 4.0),
    // Upper wall with doors at x 2.8..3.6 (bedroom), 4.8..5.6 (bath), 9.5..10.4 (study).
    (0.0, 5.2, 2.8, 5.3),
    (3.6, 5.2, 4.8, 5.3),
    (5.6, 5.2, 9.5, 5.3),
    (10.4, 5.2, 12.0, 5.3),
    // Living room | kitchen, with a pass-through at y 1.0..2.0.
    (7.0, 0.0, 7.1, 1.0),
    (7.0, 2.0, 7.1, 3.9),
    // Bedroom | bath | study.
    (4.2, 5.3, 4.3, 9.0),
    (6.5, 5.3, 6.6, 9.0),
    // Furniture: sofa, coffee table, kitchen counter and table.
    (0.8, 0.5, 3.0, 1.3),
    (3.8, 2.0, 4.6, 2.6),
    (10.9, 0.1, 11.9, 3.0),
    (8.5, 1.5, 9.5, 2.3),
    // Bed, wardrobe, bath tub, shelf, desk, and a plant at the corridor's east end.
    (0.1, 6.5, 2.0, 8.9),
    (3.2, 8.3, 4.2, 8.9),
    (4.3, 7.6, 5.2, 8.9),
    (6.6, 6.0, 6.9, 8.0),
    (10.6, 7.9, 11.9, 8.9),
    (11.3, 4.1, 11.6, 4.4),
];

/// The apartment as an occupancy grid at 0.05 m, 240 x 180 cells, origin (0, 0).
pub fn apartment() -> OccupancyGrid {
    let (w, h) = (240usize, 180usize);
    let mut cells = vec![CellState::Free; w * h];
    for &(x0, y0, x1, y1) in WALLS {
        let ix0 = (x0 / MAP_RES).round() as usize;
        let ix1 = ((x1 / MAP_RES).round() as usize).min(w);
        let iy0 = (y0 / MAP_RES).round() as usize;
        let iy1 = ((y1 / MAP_RES).round() as usize).min(h);
        for iy in iy0..iy1 {
            for ix in ix0..ix1 {
                cells[iy * w + ix] = CellState::Occupied;
            }
        }
    }
    OccupancyGrid::new(w, h, MAP_RES, 0.0, 0.0, cells).expect("valid apartment grid")
}

/// The LiDAR: 10 cm ahead of the base, upright.
pub fn mount() -> SensorMount {
    SensorMount {
        pose: Pose2::new(0.1, 0.0, 0.0),
        inverted: false,
    }
}

/// A 360-beam, 360-degree, 0.12-12 m scan ray-cast from the map at `true_pose` (no noise
/// beyond the grid's own quantization; no return is `+inf`).
pub fn scan_at(map: &OccupancyGrid, mount: &SensorMount, true_pose: &Pose2) -> LaserScan {
    let sensor = mount.sensor_pose(true_pose);
    let n = 360;
    let angle_min = -PI;
    let angle_increment = 2.0 * PI / n as f64;
    let range_max = 12.0;
    let ranges = (0..n)
        .map(|i| {
            let b = angle_min + i as f64 * angle_increment;
            let dir = true_pose.theta + mount.bearing_in_base(b);
            match cast(map, sensor.x, sensor.y, dir, range_max) {
                Some(r) if r < range_max => r as f32,
                _ => f32::INFINITY,
            }
        })
        .collect();
    LaserScan {
        angle_min,
        angle_increment,
        range_min: 0.12,
        range_max,
        ranges,
    }
}

/// Poses driven through `waypoints`: straight legs in steps of at most `step` metres, with
/// in-place turns of at most `turn_step` radians between legs (the first pose faces the first
/// leg).
pub fn route(waypoints: &[(f64, f64)], step: f64, turn_step: f64) -> Vec<Pose2> {
    let mut out = Vec::new();
    let (x0, y0) = waypoints[0];
    let (x1, y1) = waypoints[1];
    let mut pose = Pose2::new(x0, y0, (y1 - y0).atan2(x1 - x0));
    out.push(pose);
    for w in waypoints.windows(2) {
        let (ax, ay) = w[0];
        let (bx, by) = w[1];
        let heading = (by - ay).atan2(bx - ax);
        let dturn = localizers::normalize_angle(heading - pose.theta);
        let nt = (dturn.abs() / turn_step).ceil() as usize;
        let start = pose.theta;
        for k in 1..=nt {
            let th = localizers::normalize_angle(start + dturn * k as f64 / nt as f64);
            pose = Pose2::new(ax, ay, th);
            out.push(pose);
        }
        pose.theta = heading;
        let len = (bx - ax).hypot(by - ay);
        let ns = (len / step).ceil() as usize;
        for k in 1..=ns {
            let f = k as f64 / ns as f64;
            pose = Pose2::new(ax + f * (bx - ax), ay + f * (by - ay), heading);
            out.push(pose);
        }
    }
    out
}

/// The tour of the apartment the tests drive: living room -> corridor -> study.
pub const TOUR: &[(f64, f64)] = &[
    (5.5, 3.0),
    (1.95, 3.0),
    (1.95, 4.6),
    (9.95, 4.6),
    (9.95, 6.8),
    (8.0, 6.8),
];

/// Where the odom frame's origin sits in the map frame: odometry is exact but expressed in
/// its own frame, as a real robot's is.
pub const ODOM_IN_MAP: Pose2 = Pose2::new(3.0, -1.0, 0.7);

/// The noise-free odometry pose for a robot at `true_pose`.
pub fn odom_of(true_pose: &Pose2) -> Pose2 {
    ODOM_IN_MAP.inverse().compose(true_pose)
}

/// The control between consecutive true poses (as the filter would form it from odometry).
pub fn control(prev: &Pose2, next: &Pose2) -> OdometryControl {
    OdometryControl::between(&odom_of(prev), &odom_of(next))
}

/// One filter step of a drive, as the tests record it.
#[derive(Debug, Clone, Copy)]
pub struct Step {
    /// Position error of the estimate, metres.
    pub error: f64,
    /// Mass of the dominant mode.
    pub mass: f64,
    /// Whether the step ran a correction.
    pub corrected: bool,
    /// The localizer's own lost flag.
    pub lost: bool,
    /// The published estimate.
    pub estimate: Pose2,
    /// Live pose cells (`Diagnostics::particle_count`) and reactivated cells (`injected`).
    pub cells: usize,
    /// Cells the kidnap floor brought back this step.
    pub injected: usize,
}

/// Feeds `loc` the scans at `true_poses` with the matching odometry poses `odom_poses`.
pub fn drive(
    loc: &mut dyn localizers::Localizer,
    map: &OccupancyGrid,
    true_poses: &[Pose2],
    odom_poses: &[Pose2],
) -> Vec<Step> {
    let m = mount();
    true_poses
        .iter()
        .zip(odom_poses)
        .map(|(p, o)| {
            let scan = scan_at(map, &m, p);
            let d = loc.update(o, &scan, false).expect("grid update");
            let e = loc.estimate().expect("estimate");
            Step {
                error: e.pose.distance(p),
                mass: e.mass,
                corrected: d.corrected,
                lost: d.lost_signal,
                estimate: e.pose,
                cells: d.particle_count,
                injected: d.injected,
            }
        })
        .collect()
}

/// Noise-free odometry for a route whose true poses are `true_poses`, continuing from
/// `odom_start` (the odometry pose at `true_poses[0]`): a kidnap leaves odometry seamless.
pub fn odometry_from(odom_start: &Pose2, true_poses: &[Pose2]) -> Vec<Pose2> {
    let first_inv = true_poses[0].inverse();
    true_poses
        .iter()
        .map(|p| odom_start.compose(&first_inv.compose(p)))
        .collect()
}
