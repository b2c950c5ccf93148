//! Geometry of the pose grid: which (x, y) cells exist, where their centres are, and how a
//! pose cell `(xy cell, yaw bin)` maps to a slot of the belief vector.

use std::f64::consts::PI;

use crate::core::LocalizerError;
use crate::core::normalize_angle;
use crate::core::{CellState, OccupancyGrid};

/// Marks a dense (x, y) cell that has no state (its centre is not free map space).
pub(crate) const NO_CELL: u32 = u32::MAX;

/// The pose grid over a map's free space. Only (x, y) cells whose centre lies in a free map
/// cell get state; each has `yaw_bins` heading bins stored contiguously, so pose cell
/// `(c, j)` is slot `c * yaw_bins + j` of the belief.
#[derive(Debug, Clone)]
pub(crate) struct GridLayout {
    /// Columns of the dense (x, y) grid covering the map.
    pub width: usize,
    /// Rows of the dense (x, y) grid, bottom row first.
    pub height: usize,
    /// Planar cell edge, metres.
    pub resolution: f64,
    /// World coordinates of the lower-left corner of dense cell (0, 0), metres (the map's
    /// origin, so grid and map cell edges coincide when the resolution is a multiple).
    pub origin: (f64, f64),
    /// Heading bins per (x, y) cell.
    pub yaw_bins: usize,
    /// Heading bin width, radians; bin `j` is centred on `j * yaw_resolution`.
    pub yaw_resolution: f64,
    /// Dense (ix, iy) of every free (x, y) cell, bottom row first.
    pub cells: Vec<(u32, u32)>,
    /// Dense index `iy * width + ix` -> free cell number, or [`NO_CELL`].
    pub index: Vec<u32>,
}

impl GridLayout {
    /// The grid at `resolution` metres and `yaw_bins` headings over `map`'s free space.
    pub fn new(
        map: &OccupancyGrid,
        resolution: f64,
        yaw_bins: usize,
    ) -> Result<Self, LocalizerError> {
        let extent_x = map.width() as f64 * map.resolution();
        let extent_y = map.height() as f64 * map.resolution();
        // A tiny tolerance so that 12 m / 0.15 m is 80 columns, not 81.
        let width = ((extent_x / resolution) - 1e-9).ceil().max(1.0) as usize;
        let height = ((extent_y / resolution) - 1e-9).ceil().max(1.0) as usize;
        let o = map.origin();
        let mut cells = Vec::new();
        let mut index = vec![NO_CELL; width * height];
        for iy in 0..height {
            for ix in 0..width {
                let x = o.x + (ix as f64 + 0.5) * resolution;
                let y = o.y + (iy as f64 + 0.5) * resolution;
                if map.state_at(x, y) == CellState::Free {
                    index[iy * width + ix] = cells.len() as u32;
                    cells.push((ix as u32, iy as u32));
                }
            }
        }
        if cells.is_empty() {
            return Err(LocalizerError::NoFreeSpace);
        }
        Ok(Self {
            width,
            height,
            resolution,
            origin: (o.x, o.y),
            yaw_bins,
            yaw_resolution: 2.0 * PI / yaw_bins as f64,
            cells,
            index,
        })
    }

    /// Number of (x, y) cells with state.
    pub fn xy_count(&self) -> usize {
        self.cells.len()
    }

    /// Number of pose cells with state, |G|.
    pub fn pose_count(&self) -> usize {
        self.cells.len() * self.yaw_bins
    }

    /// World centre of free cell `c`, metres.
    pub fn centre(&self, c: usize) -> (f64, f64) {
        let (ix, iy) = self.cells[c];
        (
            self.origin.0 + (ix as f64 + 0.5) * self.resolution,
            self.origin.1 + (iy as f64 + 0.5) * self.resolution,
        )
    }

    /// Heading at the centre of bin `j`, radians in (-pi, pi].
    pub fn bin_angle(&self, j: usize) -> f64 {
        normalize_angle(j as f64 * self.yaw_resolution)
    }

    /// The bin containing heading `theta`.
    pub fn bin_of(&self, theta: f64) -> usize {
        let b = (theta / self.yaw_resolution).round() as i64;
        b.rem_euclid(self.yaw_bins as i64) as usize
    }

    /// The free cell containing world point (x, y), if it has state.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<usize> {
        let ix = ((x - self.origin.0) / self.resolution).floor();
        let iy = ((y - self.origin.1) / self.resolution).floor();
        if ix < 0.0 || iy < 0.0 || ix >= self.width as f64 || iy >= self.height as f64 {
            return None;
        }
        let c = self.index[iy as usize * self.width + ix as usize];
        (c != NO_CELL).then_some(c as usize)
    }

    /// The free cell at dense (ix, iy), which may lie outside the grid.
    pub fn cell_at_index(&self, ix: i64, iy: i64) -> Option<usize> {
        if ix < 0 || iy < 0 || ix >= self.width as i64 || iy >= self.height as i64 {
            return None;
        }
        let c = self.index[iy as usize * self.width + ix as usize];
        (c != NO_CELL).then_some(c as usize)
    }

    /// Heap bytes held by the layout.
    pub fn memory_bytes(&self) -> usize {
        self.cells.capacity() * std::mem::size_of::<(u32, u32)>()
            + self.index.capacity() * std::mem::size_of::<u32>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_only_free_centres() {
        // 12 x 9 m at 0.05 m, all free but one 1 m x 1 m block at (3..4, 2..3).
        let (w, h) = (240, 180);
        let cells = (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as f64 * 0.05, (i / w) as f64 * 0.05);
                if (3.0..4.0).contains(&x) && (2.0..3.0).contains(&y) {
                    CellState::Occupied
                } else {
                    CellState::Free
                }
            })
            .collect();
        let map = OccupancyGrid::new(w, h, 0.05, 0.0, 0.0, cells).unwrap();
        let g = GridLayout::new(&map, 0.15, 72).unwrap();
        assert_eq!((g.width, g.height), (80, 60));
        // Centres at 3.075 .. 3.975 (7 columns) and 2.025 .. 2.925 (7 rows) are blocked.
        assert_eq!(g.xy_count(), 4800 - 49);
        assert_eq!(g.pose_count(), (4800 - 49) * 72);
        let c = g.cell_at(0.1, 0.1).unwrap();
        assert_eq!(g.centre(c), (0.075, 0.075));
        assert!(g.cell_at(3.5, 2.5).is_none());
        assert_eq!(g.bin_of(-2.5f64.to_radians() + 1e-9), 0);
        assert_eq!(g.bin_of(-5f64.to_radians()), 71);
        assert!((g.bin_angle(36) - PI).abs() < 1e-12);
    }
}
