//! Synthetic maps and noise-free scans for the proposal and Mixture-MCL tests: an
//! Apartment-like floor plan rasterised from rectangles, a map of two exactly identical rooms,
//! and scans cast on the grid with `core::grid_raycast::cast`.
#![allow(dead_code)]

use localizers::cast;
use localizers::{CellState, LaserScan, OccupancyGrid, Pose2, SensorMount};

/// An axis-aligned solid rectangle (x0, y0, x1, y1), metres.
pub type Rect = (f64, f64, f64, f64);

/// A grid of `width_m` x `height_m` metres at `res` with origin `origin`, where a cell is
/// occupied when its centre lies inside any of `solids` and free otherwise.
pub fn grid_from_rects(
    origin: (f64, f64),
    width_m: f64,
    height_m: f64,
    res: f64,
    solids: &[Rect],
) -> OccupancyGrid {
    let (w, h) = (
        (width_m / res).round() as usize,
        (height_m / res).round() as usize,
    );
    let mut cells = vec![CellState::Free; w * h];
    for iy in 0..h {
        for ix in 0..w {
            let x = origin.0 + (ix as f64 + 0.5) * res;
            let y = origin.1 + (iy as f64 + 0.5) * res;
            if solids
                .iter()
                .any(|&(x0, y0, x1, y1)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
            {
                cells[iy * w + ix] = CellState::Occupied;
            }
        }
    }
    OccupancyGrid::new(w, h, res, origin.0, origin.1, cells).expect("valid test grid")
}

/// A wall segment of thickness 0.10 m centred on (a, b), not extended past its end points.
fn wall(a: (f64, f64), b: (f64, f64)) -> Rect {
    let t = 0.05;
    (
        a.0.min(b.0) - if a.0 == b.0 { t } else { 0.0 },
        a.1.min(b.1) - if a.1 == b.1 { t } else { 0.0 },
        a.0.max(b.0) + if a.0 == b.0 { t } else { 0.0 },
        a.1.max(b.1) + if a.1 == b.1 { t } else { 0.0 },
    )
}

/// The Apartment's floor plan (walls and furniture of `world/maps/apartment.yaml`, retyped
/// here because this crate may not depend on `world`) at 0.05 m. Rooms A (x 0-4) and C
/// (x 8-12) are translates of each other but for their doorways, which differ by 10 cm.
pub fn apartment_like() -> OccupancyGrid {
    let mut s = vec![
        wall((-0.05, 0.0), (12.05, 0.0)),
        wall((-0.05, 9.0), (12.05, 9.0)),
        wall((0.0, 0.0), (0.0, 9.0)),
        wall((12.0, 0.0), (12.0, 9.0)),
        wall((0.0, 5.5), (1.5, 5.5)),
        wall((2.4, 5.5), (5.55, 5.5)),
        wall((6.45, 5.5), (9.6, 5.5)),
        wall((10.5, 5.5), (12.0, 5.5)),
        wall((4.0, 5.5), (4.0, 9.0)),
        wall((8.0, 5.5), (8.0, 9.0)),
        wall((0.0, 4.0), (3.0, 4.0)),
        wall((4.5, 4.0), (12.0, 4.0)),
        wall((7.5, 0.0), (7.5, 2.6)),
    ];
    s.extend_from_slice(&[
        (1.2, 7.0, 2.8, 8.95),
        (0.05, 7.6, 0.75, 8.4),
        (3.25, 7.6, 3.95, 8.4),
        (9.2, 7.0, 10.8, 8.95),
        (8.05, 7.6, 8.75, 8.4),
        (11.25, 7.6, 11.95, 8.4),
        (4.05, 8.2, 5.2, 8.95),
        (7.6, 6.0, 7.95, 8.0),
        (0.6, 0.3, 2.6, 1.1),
        (1.1, 1.8, 2.1, 2.4),
        (5.0, 1.4, 6.4, 2.4),
        (0.05, 2.5, 0.45, 3.6),
        (7.55, 0.05, 11.95, 0.7),
        (9.4, 1.8, 10.6, 2.5),
        (11.3, 3.0, 11.95, 3.95),
    ]);
    grid_from_rects((-0.2, -0.2), 12.4, 9.4, 0.05, &s)
}

/// Offset in x between the two rooms of [`twin_rooms`], metres (a whole number of cells).
pub const TWIN_OFFSET: f64 = 5.0;

/// Two exactly identical closed rooms 4 m x 3.5 m, the second the first translated by
/// [`TWIN_OFFSET`] in x; each has two boxes placed so that the room itself has no symmetry.
pub fn twin_rooms() -> OccupancyGrid {
    let mut s = Vec::new();
    for k in 0..2 {
        let dx = k as f64 * TWIN_OFFSET;
        s.extend_from_slice(&[
            wall((dx, 0.0), (dx + 4.0, 0.0)),
            wall((dx, 3.5), (dx + 4.0, 3.5)),
            wall((dx, -0.05), (dx, 3.55)),
            wall((dx + 4.0, -0.05), (dx + 4.0, 3.55)),
            (dx + 0.5, 0.5, dx + 1.5, 1.0),
            (dx + 3.0, 2.5, dx + 3.5, 3.45),
        ]);
    }
    grid_from_rects((-0.2, -0.2), 9.4, 4.0, 0.05, &s)
}

/// A noise-free full-circle scan of `beams` readings (range 0.12-12 m) taken by a sensor at
/// `mount` on a robot base at `base`, cast on the grid. No return is `+inf`.
pub fn synth_scan(
    map: &OccupancyGrid,
    base: &Pose2,
    mount: &SensorMount,
    beams: usize,
) -> LaserScan {
    let sensor = mount.sensor_pose(base);
    let increment = 2.0 * std::f64::consts::PI / beams as f64;
    let angle_min = -std::f64::consts::PI;
    let ranges = (0..beams)
        .map(|i| {
            let bearing = angle_min + i as f64 * increment;
            let dir = sensor.theta + if mount.inverted { -bearing } else { bearing };
            match cast(map, sensor.x, sensor.y, dir, 12.0) {
                Some(r) if r >= 0.12 => r as f32,
                Some(_) => 0.0,
                None => f32::INFINITY,
            }
        })
        .collect();
    LaserScan {
        angle_min,
        angle_increment: increment,
        range_min: 0.12,
        range_max: 12.0,
        ranges,
    }
}

/// The usual mount in these tests: 10 cm ahead of the base, upright.
pub fn front_mount() -> SensorMount {
    SensorMount {
        pose: Pose2::new(0.1, 0.0, 0.0),
        inverted: false,
    }
}

/// True when `p` is within `d` metres and `a` radians of `q`.
pub fn near(p: &Pose2, q: &Pose2, d: f64, a: f64) -> bool {
    p.distance(q) <= d && p.heading_error(q) <= a
}
