//! The map a localizer is given: a trinary occupancy grid, as ROS `map_server` delivers it.

use serde::{Deserialize, Serialize};

use super::error::LocalizerError;
use super::pose::Pose2;

/// The state of one map cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CellState {
    /// Known free space.
    Free,
    /// Known obstacle.
    Occupied,
    /// Never observed.
    Unknown,
}

/// A row-major occupancy grid. Cell `(ix, iy)` covers
/// `[origin.x + ix * resolution, origin.x + (ix + 1) * resolution)` and likewise in y, with
/// row `iy = 0` at the *bottom* (lowest y), unlike the PGM image a map file stores.
/// The origin is axis-aligned (a yawed `map_server` origin is rotated away by the loader).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    resolution: f64,
    origin_x: f64,
    origin_y: f64,
    cells: Vec<CellState>,
}

impl OccupancyGrid {
    /// A grid from its cells (row-major, bottom row first). Refuses a size that disagrees
    /// with the cell count, an empty grid, and a resolution that is not finite and positive.
    pub fn new(
        width: usize,
        height: usize,
        resolution: f64,
        origin_x: f64,
        origin_y: f64,
        cells: Vec<CellState>,
    ) -> Result<Self, LocalizerError> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(LocalizerError::invalid(
                "resolution",
                "a finite resolution > 0 m",
                resolution,
            ));
        }
        if width == 0 || height == 0 || cells.len() != width * height {
            return Err(LocalizerError::invalid(
                "cells",
                format!("width * height = {} cells, non-empty", width * height),
                cells.len(),
            ));
        }
        if !(origin_x.is_finite() && origin_y.is_finite()) {
            return Err(LocalizerError::invalid(
                "origin",
                "a finite origin",
                format!("({origin_x}, {origin_y})"),
            ));
        }
        Ok(Self {
            width,
            height,
            resolution,
            origin_x,
            origin_y,
            cells,
        })
    }

    /// A `width` x `height` room at `resolution` with a one-cell wall all round, origin at
    /// (0, 0): the crate's unit tests share it.
    #[cfg(test)]
    pub(crate) fn walled_room(width: usize, height: usize, resolution: f64) -> Self {
        let cells = (0..width * height)
            .map(|i| {
                let (ix, iy) = (i % width, i / width);
                if ix == 0 || iy == 0 || ix == width - 1 || iy == height - 1 {
                    CellState::Occupied
                } else {
                    CellState::Free
                }
            })
            .collect();
        Self::new(width, height, resolution, 0.0, 0.0, cells).expect("a valid room")
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Cell edge length, metres.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    /// World coordinates of the lower-left corner of cell (0, 0), metres.
    pub fn origin(&self) -> Pose2 {
        Pose2::new(self.origin_x, self.origin_y, 0.0)
    }
    /// All cells, row-major, bottom row first.
    pub fn cells(&self) -> &[CellState] {
        &self.cells
    }

    /// The state of cell `(ix, iy)`; outside the grid is `Unknown`.
    pub fn get(&self, ix: i64, iy: i64) -> CellState {
        if ix < 0 || iy < 0 || ix as usize >= self.width || iy as usize >= self.height {
            return CellState::Unknown;
        }
        self.cells[iy as usize * self.width + ix as usize]
    }

    /// The cell containing world point (x, y), which may lie outside the grid.
    pub fn world_to_cell(&self, x: f64, y: f64) -> (i64, i64) {
        (
            ((x - self.origin_x) / self.resolution).floor() as i64,
            ((y - self.origin_y) / self.resolution).floor() as i64,
        )
    }

    /// The centre of cell `(ix, iy)` in world coordinates, metres.
    pub fn cell_center(&self, ix: i64, iy: i64) -> (f64, f64) {
        (
            self.origin_x + (ix as f64 + 0.5) * self.resolution,
            self.origin_y + (iy as f64 + 0.5) * self.resolution,
        )
    }

    /// The state at world point (x, y).
    pub fn state_at(&self, x: f64, y: f64) -> CellState {
        let (ix, iy) = self.world_to_cell(x, y);
        self.get(ix, iy)
    }

    /// Indices `(ix, iy)` of every free cell, bottom row first: where particles are drawn
    /// (uniform initialization, injection), never unknown or occupied cells (Nav2 AMCL's
    /// `free_space_indices` takes `occ_state == -1` only).
    pub fn free_cells(&self) -> Vec<(u32, u32)> {
        let mut out = Vec::new();
        for iy in 0..self.height {
            for ix in 0..self.width {
                if self.cells[iy * self.width + ix] == CellState::Free {
                    out.push((ix as u32, iy as u32));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_round_trip() {
        let mut cells = vec![CellState::Free; 20 * 10];
        cells[3 * 20 + 7] = CellState::Occupied;
        let g = OccupancyGrid::new(20, 10, 0.5, -1.0, 2.0, cells).unwrap();
        let (x, y) = g.cell_center(7, 3);
        assert_eq!((x, y), (2.75, 3.75));
        assert_eq!(g.world_to_cell(x, y), (7, 3));
        assert_eq!(g.state_at(x, y), CellState::Occupied);
        assert_eq!(g.get(-1, 0), CellState::Unknown);
        assert_eq!(g.free_cells().len(), 199);
    }

    #[test]
    fn refuses_bad_sizes_and_resolutions() {
        assert!(OccupancyGrid::new(2, 2, 0.0, 0.0, 0.0, vec![CellState::Free; 4]).is_err());
        assert!(OccupancyGrid::new(2, 2, f64::NAN, 0.0, 0.0, vec![CellState::Free; 4]).is_err());
        assert!(OccupancyGrid::new(2, 3, 0.1, 0.0, 0.0, vec![CellState::Free; 4]).is_err());
    }
}
