//! A synthetic, deliberately asymmetric floor plan (three rooms, a doorway, boxes of different
//! sizes), a back-and-forth tour through it, and noise-free or noisy scans synthesised with
//! `core::grid_raycast::cast`. Shared by the particle-filter tests and benches.
#![allow(dead_code)]

use localizers::cast;
use localizers::{CellState, FilterRng, LaserScan, OccupancyGrid, Pose2, SensorMount};
use rand::RngExt;

/// Solid rectangles (x0, y0, x1, y1) in metres.
pub const SOLIDS: &[(f64, f64, f64, f64)] = &[
    // Outer walls of a 10 m x 7 m floor.
    (0.0, 0.0, 10.0, 0.1),
    (0.0, 6.9, 10.0, 7.0),
    (0.0, 0.0, 0.1, 7.0),
    (9.9, 0.0, 10.0, 7.0),
    // Wall at x = 4 with a doorway at y in [4.5, 5.5].
    (3.95, 0.0, 4.05, 4.5),
    (3.95, 5.5, 4.05, 7.0),
    // Wall at y = 3.5 closing off the lower right room, open for x < 6.5.
    (6.5, 3.45, 10.0, 3.55),
    // Furniture of different sizes.
    (1.0, 5.0, 2.0, 6.0),
    (7.5, 0.5, 8.0, 1.6),
    (2.5, 0.8, 3.0, 1.2),
    (8.6, 4.6, 9.4, 5.2),
];

/// The map at `res` metres per cell (occupied where a cell centre is inside a solid).
pub fn asymmetric_map(res: f64) -> OccupancyGrid {
    let (w, h) = ((10.0 / res).round() as usize, (7.0 / res).round() as usize);
    let mut cells = vec![CellState::Free; w * h];
    for iy in 0..h {
        for ix in 0..w {
            let x = (ix as f64 + 0.5) * res;
            let y = (iy as f64 + 0.5) * res;
            if SOLIDS
                .iter()
                .any(|&(x0, y0, x1, y1)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
            {
                cells[iy * w + ix] = CellState::Occupied;
            }
        }
    }
    OccupancyGrid::new(w, h, res, 0.0, 0.0, cells).unwrap()
}

/// The LiDAR mount used in the tests: 0.1 m ahead of the base, upright.
pub fn mount() -> SensorMount {
    SensorMount {
        pose: Pose2::new(0.1, 0.0, 0.0),
        inverted: false,
    }
}

/// A 360-degree scan of `beams` beams from a robot base at `base`, ray cast on `map`, with
/// optional Gaussian range noise of standard deviation `sigma` (metres).
pub fn synth_scan(
    map: &OccupancyGrid,
    mount: &SensorMount,
    base: &Pose2,
    beams: usize,
    sigma: f64,
    rng: Option<&mut FilterRng>,
) -> LaserScan {
    let range_max = 12.0;
    let inc = 2.0 * std::f64::consts::PI / beams as f64;
    let angle_min = -std::f64::consts::PI;
    let sensor = mount.sensor_pose(base);
    let mut rng = rng;
    let ranges = (0..beams)
        .map(|i| {
            let b = mount.bearing_in_base(angle_min + i as f64 * inc) - mount.pose.theta;
            match cast(map, sensor.x, sensor.y, sensor.theta + b, range_max) {
                Some(r) => {
                    let noise = match rng.as_deref_mut() {
                        Some(g) if sigma > 0.0 => sigma * localizers::sample_standard_normal(g),
                        _ => 0.0,
                    };
                    ((r + noise).max(0.0)) as f32
                }
                None => f32::INFINITY,
            }
        })
        .collect();
    LaserScan {
        angle_min,
        angle_increment: inc,
        range_min: 0.05,
        range_max,
        ranges,
    }
}

/// Waypoints of a tour through all three rooms, free with at least 0.3 m clearance.
pub const WAYPOINTS: &[(f64, f64)] = &[
    (1.5, 2.5),
    (3.0, 4.0),
    (4.0, 5.0),
    (5.5, 5.0),
    (5.5, 2.0),
    (8.5, 2.6),
];

/// True poses along the waypoints and back, `step` metres apart, heading along the path.
pub fn tour(step: f64) -> Vec<Pose2> {
    let mut pts: Vec<(f64, f64)> = WAYPOINTS.to_vec();
    pts.extend(WAYPOINTS.iter().rev().skip(1));
    let mut out = Vec::new();
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        let heading = dy.atan2(dx);
        let n = (len / step).ceil() as usize;
        for k in 0..n {
            let f = k as f64 / n as f64;
            out.push(Pose2::new(a.0 + f * dx, a.1 + f * dy, heading));
        }
    }
    out
}

/// Odometry poses for a true trajectory: the same increments in an odom frame offset from the
/// map, except that a teleport at step `kidnap_at` (if any) contributes no odometry.
pub fn odometry(truth: &[Pose2], kidnap_at: Option<usize>) -> Vec<Pose2> {
    let mut odom = vec![Pose2::new(-3.0, 1.0, 0.4)];
    for t in 1..truth.len() {
        let delta = if Some(t) == kidnap_at {
            Pose2::default()
        } else {
            truth[t - 1].inverse().compose(&truth[t])
        };
        let next = odom[t - 1].compose(&delta);
        odom.push(next);
    }
    odom
}

/// A uniform draw in [0, 1) from the test generator (keeps `rand` out of each test file).
pub fn uniform(rng: &mut FilterRng) -> f64 {
    rng.random::<f64>()
}

/// `n` true poses shuttling between `a` and `b`, `step` metres apart, heading along the motion.
pub fn shuttle(a: (f64, f64), b: (f64, f64), step: f64, n: usize) -> Vec<Pose2> {
    let mut out = Vec::new();
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    let per_leg = (len / step).ceil() as usize;
    let mut leg = 0usize;
    while out.len() < n {
        for k in 0..per_leg {
            let f = k as f64 / per_leg as f64;
            let (f, h) = if leg.is_multiple_of(2) {
                (f, dy.atan2(dx))
            } else {
                (1.0 - f, (-dy).atan2(-dx))
            };
            out.push(Pose2::new(a.0 + f * dx, a.1 + f * dy, h));
            if out.len() == n {
                break;
            }
        }
        leg += 1;
    }
    out
}
