//! `OccupancyGrid`, shaped like `nav_msgs/OccupancyGrid`: row-major, rows bottom first in
//! memory (row 0 is the lowest y), values 0 (free), 100 (occupied), -1 (unknown).

use serde::{Deserialize, Serialize};

use crate::geometry::Pose2;

/// Cell value: free.
pub const FREE: i8 = 0;
/// Cell value: occupied.
pub const OCCUPIED: i8 = 100;
/// Cell value: unknown.
pub const UNKNOWN: i8 = -1;

/// An occupancy grid. Cell `(cx, cy)` covers `[cx, cx+1) x [cy, cy+1)` times `resolution` in the
/// grid frame, whose lower-left corner is `origin` in the world (ROS map_server: the pose of
/// the lower-left pixel's corner; `origin.yaw` rotates the grid counter-clockwise about it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OccupancyGrid {
    /// Cells along x.
    pub width: usize,
    /// Cells along y.
    pub height: usize,
    /// Cell edge, metres.
    pub resolution: f64,
    /// World pose of the grid's lower-left corner.
    pub origin: Pose2,
    /// `width * height` values, index `cy * width + cx`, row 0 at the bottom.
    pub data: Vec<i8>,
}

impl OccupancyGrid {
    /// A grid of `width x height` cells all set to `fill`.
    pub fn filled(width: usize, height: usize, resolution: f64, origin: Pose2, fill: i8) -> Self {
        OccupancyGrid {
            width,
            height,
            resolution,
            origin,
            data: vec![fill; width * height],
        }
    }

    /// Value of a cell; `None` outside.
    pub fn get(&self, cx: usize, cy: usize) -> Option<i8> {
        (cx < self.width && cy < self.height).then(|| self.data[cy * self.width + cx])
    }

    /// Sets a cell (ignored outside the grid).
    pub fn set(&mut self, cx: usize, cy: usize, v: i8) {
        if cx < self.width && cy < self.height {
            self.data[cy * self.width + cx] = v;
        }
    }

    /// True when the cell is occupied.
    pub fn is_occupied(&self, cx: usize, cy: usize) -> bool {
        self.get(cx, cy) == Some(OCCUPIED)
    }

    /// World coordinates of a cell's centre.
    pub fn cell_center(&self, cx: usize, cy: usize) -> (f64, f64) {
        let gx = (cx as f64 + 0.5) * self.resolution;
        let gy = (cy as f64 + 0.5) * self.resolution;
        self.origin.transform_point(gx, gy)
    }

    /// The cell containing a world point; `None` outside the grid.
    pub fn world_to_cell(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (s, c) = self.origin.yaw.sin_cos();
        let (dx, dy) = (x - self.origin.x, y - self.origin.y);
        let gx = (c * dx + s * dy) / self.resolution;
        let gy = (-s * dx + c * dy) / self.resolution;
        if gx < 0.0 || gy < 0.0 {
            return None;
        }
        let (cx, cy) = (gx.floor() as usize, gy.floor() as usize);
        (cx < self.width && cy < self.height).then_some((cx, cy))
    }

    /// Number of cells with value `v`.
    pub fn count(&self, v: i8) -> usize {
        self.data.iter().filter(|&&d| d == v).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_round_trip_with_yawed_origin() {
        let g = OccupancyGrid::filled(10, 5, 0.1, Pose2::new(2.0, 3.0, 1.0), FREE);
        for (cx, cy) in [(0, 0), (9, 4), (3, 2)] {
            let (x, y) = g.cell_center(cx, cy);
            assert_eq!(g.world_to_cell(x, y), Some((cx, cy)));
        }
        assert_eq!(g.world_to_cell(1.9, 2.9), None);
    }
}
