//! Where Augmented MCL's recovery particles come from (Table 8.3 line 13), as a pluggable
//! part: [`UniformFree`] here; the measurement-driven `FromSensor` lives in `proposal/`.

use std::sync::Arc;

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::OccupancyGrid;
use crate::core::Pose2;
use crate::models::PreparedScan;

/// A source of injected poses.
pub trait Injector: Send {
    /// Appends `count` poses to `out`. `scan` is this update's prepared scan (ignored by
    /// injectors that do not look at the measurement).
    fn inject(
        &mut self,
        count: usize,
        scan: &PreparedScan,
        rng: &mut FilterRng,
        out: &mut Vec<Pose2>,
    );

    /// Approximate heap bytes of the injector's precomputed tables (for cost scoring).
    fn memory_bytes(&self) -> usize {
        0
    }
}

/// The free cells of a map, for sampling poses uniformly over free space.
#[derive(Debug, Clone)]
pub struct FreeSpace {
    cells: Vec<(u32, u32)>,
    resolution: f64,
    origin_x: f64,
    origin_y: f64,
}

impl FreeSpace {
    /// The free cells of `map`; refuses a map without any.
    pub fn new(map: &OccupancyGrid) -> Result<Self, LocalizerError> {
        let cells = map.free_cells();
        if cells.is_empty() {
            return Err(LocalizerError::NoFreeSpace);
        }
        let o = map.origin();
        Ok(Self {
            cells,
            resolution: map.resolution(),
            origin_x: o.x,
            origin_y: o.y,
        })
    }

    /// Number of free cells.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Always false (construction refuses an empty set).
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// A pose uniform over free space: a uniformly chosen free cell, a uniform point inside
    /// it, a uniform heading in [-pi, pi). Consumes four uniforms.
    pub fn sample(&self, rng: &mut FilterRng) -> Pose2 {
        let (ix, iy) = self.cells[rng.random_range(0..self.cells.len())];
        let x = self.origin_x + (ix as f64 + rng.random::<f64>()) * self.resolution;
        let y = self.origin_y + (iy as f64 + rng.random::<f64>()) * self.resolution;
        let theta = (rng.random::<f64>() * 2.0 - 1.0) * std::f64::consts::PI;
        Pose2::new(x, y, theta)
    }

    /// True when (x, y) lies in a free cell.
    pub fn contains(&self, map: &OccupancyGrid, x: f64, y: f64) -> bool {
        map.state_at(x, y) == crate::core::CellState::Free
    }
}

/// Table 8.3 as written: injected poses uniform over the map's free space.
#[derive(Debug, Clone)]
pub struct UniformFree {
    free: Arc<FreeSpace>,
}

impl UniformFree {
    /// A uniform injector over `free`.
    pub fn new(free: Arc<FreeSpace>) -> Self {
        Self { free }
    }
}

impl Injector for UniformFree {
    fn inject(
        &mut self,
        count: usize,
        _scan: &PreparedScan,
        rng: &mut FilterRng,
        out: &mut Vec<Pose2>,
    ) {
        out.extend((0..count).map(|_| self.free.sample(rng)));
    }
}

impl Injector for Box<dyn Injector> {
    fn inject(
        &mut self,
        count: usize,
        scan: &PreparedScan,
        rng: &mut FilterRng,
        out: &mut Vec<Pose2>,
    ) {
        (**self).inject(count, scan, rng, out)
    }

    fn memory_bytes(&self) -> usize {
        (**self).memory_bytes()
    }
}
