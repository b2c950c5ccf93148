//! `NavGrid`: the static world (with one door state) rasterized coarsely, plus a chamfer
//! distance to the nearest solid, so planners can ask "is a disc of radius r free here?".

use crate::geometry::{Obstacle, Rect};
use crate::grid::{OCCUPIED, rasterize_obstacles};

/// A clearance grid over the map's extent.
#[derive(Debug, Clone)]
pub struct NavGrid {
    /// Cells along x.
    pub width: usize,
    /// Cells along y.
    pub height: usize,
    /// Cell edge, metres.
    pub resolution: f64,
    /// World x of the grid's left edge.
    pub x0: f64,
    /// World y of the grid's bottom edge.
    pub y0: f64,
    /// Lower bound on the distance from each cell centre to the nearest solid, metres.
    clearance: Vec<f32>,
    /// A hash of the geometry and the clearances, taken at build: tables derived from one
    /// grid (`Landmarks`) recognise it, and refuse to guide searches on another.
    fingerprint: u64,
}

impl NavGrid {
    /// Builds the grid: rasterize, then a two-pass 3x3 chamfer transform (weights 1 and
    /// sqrt 2; at most 8% over the Euclidean distance, which the half-cell deduction and the
    /// physics' hard contacts absorb).
    pub fn build(obstacles: &[Obstacle], extent: &Rect, resolution: f64) -> NavGrid {
        let g = rasterize_obstacles(obstacles, extent, resolution);
        let (w, h) = (g.width, g.height);
        let big = f32::MAX / 4.0;
        let mut d: Vec<f32> = g
            .data
            .iter()
            .map(|&v| if v == OCCUPIED { 0.0 } else { big })
            .collect();
        chamfer(&mut d, w, h);
        let s2 = std::f32::consts::SQRT_2;
        let r = resolution as f32;
        // Cell-centre distance to an occupied cell's centre, minus half a cell diagonal: a
        // lower bound on the distance to the solid inside that cell.
        let clearance: Vec<f32> = d
            .iter()
            .map(|&c| {
                if c == 0.0 {
                    0.0
                } else {
                    (c * r - 0.5 * s2 * r).max(0.0)
                }
            })
            .collect();
        let geometry = [
            w as u64,
            h as u64,
            resolution.to_bits(),
            extent.x0.to_bits(),
            extent.y0.to_bits(),
        ];
        NavGrid {
            width: w,
            height: h,
            resolution,
            x0: extent.x0,
            y0: extent.y0,
            fingerprint: fingerprint(geometry, &clearance),
            clearance,
        }
    }

    /// The build-time hash of this grid's geometry and clearances (equal for grids built from
    /// the same obstacles, extent and resolution).
    pub fn fingerprint(&self) -> u64 {
        self.fingerprint
    }

    /// The cell containing `(x, y)`, `None` outside.
    pub fn cell(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let gx = (x - self.x0) / self.resolution;
        let gy = (y - self.y0) / self.resolution;
        if gx < 0.0 || gy < 0.0 {
            return None;
        }
        let (cx, cy) = (gx as usize, gy as usize);
        (cx < self.width && cy < self.height).then_some((cx, cy))
    }

    /// Centre of a cell.
    pub fn center(&self, cx: usize, cy: usize) -> (f64, f64) {
        (
            self.x0 + (cx as f64 + 0.5) * self.resolution,
            self.y0 + (cy as f64 + 0.5) * self.resolution,
        )
    }

    /// Clearance at a cell, metres (0 for occupied cells and outside the grid).
    pub fn clearance_at(&self, cx: usize, cy: usize) -> f64 {
        if cx < self.width && cy < self.height {
            self.clearance[cy * self.width + cx] as f64
        } else {
            0.0
        }
    }

    /// True when a disc of radius `r` fits at the cell's centre.
    pub fn passable(&self, cx: usize, cy: usize, r: f64) -> bool {
        self.clearance_at(cx, cy) >= r
    }

    /// True when a disc of radius `r` fits at every point of the segment (sampled every half
    /// cell).
    pub fn segment_passable(&self, a: (f64, f64), b: (f64, f64), r: f64) -> bool {
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let n = (len / (0.5 * self.resolution)).ceil().max(1.0) as usize;
        let sample = |k: usize| {
            let t = k as f64 / n as f64;
            self.cell(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
                .is_some_and(|(cx, cy)| self.passable(cx, cy, r))
        };
        // The same samples, every one tested, in a coarse-to-fine order: a solid band is at
        // least a wall's thickness plus 2r wide (a dozen samples), so a blocked segment is
        // usually refused within the first, 8-sample-stride pass instead of after a scan up
        // to the wall (the planner's string pulling asks mostly blocked segments).
        const STRIDE: usize = 8;
        (0..=n).step_by(STRIDE).all(sample) && (0..=n).filter(|k| k % STRIDE != 0).all(sample)
    }

    /// Every cell where a disc of radius `r` fits, in row-major order.
    pub fn passable_cells(&self, r: f64) -> Vec<(usize, usize)> {
        self.passable_iter(r).collect()
    }

    /// How many cells a disc of radius `r` fits in (`passable_cells(r).len()`, no list built).
    pub fn passable_count(&self, r: f64) -> usize {
        self.clearance.iter().filter(|&&c| c as f64 >= r).count()
    }

    /// The `k`-th cell of [`NavGrid::passable_cells`] without building the list.
    pub fn nth_passable(&self, r: f64, k: usize) -> Option<(usize, usize)> {
        self.passable_iter(r).nth(k)
    }

    /// Passable cells in row-major order, bottom row first.
    pub(super) fn passable_iter(&self, r: f64) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.height)
            .flat_map(|cy| (0..self.width).map(move |cx| (cx, cy)))
            .filter(move |&(cx, cy)| self.passable(cx, cy, r))
    }
}

/// The two-pass 3x3 chamfer transform of `d` (`w` x `h` cells, row-major, bottom row first) in
/// place: every cell lowered to its neighbours' values plus 1 (edge) or sqrt 2 (diagonal),
/// forward then backward, so each holds its distance in cells to the nearest zero cell.
fn chamfer(d: &mut [f32], w: usize, h: usize) {
    let s2 = std::f32::consts::SQRT_2;
    let relax = |d: &mut [f32], i: usize, j: usize, c: f32| {
        if d[j] + c < d[i] {
            d[i] = d[j] + c;
        }
    };
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            if x > 0 {
                relax(d, i, i - 1, 1.0);
            }
            if y > 0 {
                relax(d, i, i - w, 1.0);
                if x > 0 {
                    relax(d, i, i - w - 1, s2);
                }
                if x + 1 < w {
                    relax(d, i, i - w + 1, s2);
                }
            }
        }
    }
    for y in (0..h).rev() {
        for x in (0..w).rev() {
            let i = y * w + x;
            if x + 1 < w {
                relax(d, i, i + 1, 1.0);
            }
            if y + 1 < h {
                relax(d, i, i + w, 1.0);
                if x + 1 < w {
                    relax(d, i, i + w + 1, s2);
                }
                if x > 0 {
                    relax(d, i, i + w - 1, s2);
                }
            }
        }
    }
}

/// FNV-1a over the grid's `geometry` words and every clearance's bits: once per build,
/// O(cells).
fn fingerprint(geometry: [u64; 5], clearance: &[f32]) -> u64 {
    let mut fingerprint = 0xcbf2_9ce4_8422_2325u64;
    let words = geometry
        .into_iter()
        .chain(clearance.iter().map(|c| u64::from(c.to_bits())));
    for word in words {
        fingerprint = (fingerprint ^ word).wrapping_mul(0x0000_0100_0000_01b3);
    }
    fingerprint
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::MapSpec;

    #[test]
    fn clearance_is_a_lower_bound_near_a_wall() {
        let spec = MapSpec::apartment();
        let g = NavGrid::build(&spec.static_obstacles(), &spec.extent(), 0.1);
        // (6, 3.0): the nearest solid is the corridor wall's face at y = 3.95 -> 0.95 m.
        let (cx, cy) = g.cell(6.0, 3.0).unwrap();
        let (x, y) = g.center(cx, cy);
        let truth = spec
            .static_obstacles()
            .iter()
            .map(|o| o.distance(x, y))
            .fold(f64::INFINITY, f64::min);
        let c = g.clearance_at(cx, cy);
        assert!(
            c <= truth + 1e-9 && c > truth - 0.15,
            "clearance {c} vs true {truth}"
        );
        // Inside a wall: zero.
        let (wx, wy) = g.cell(4.0, 7.0).unwrap();
        assert_eq!(g.clearance_at(wx, wy), 0.0);
    }

    #[test]
    fn counting_and_indexing_passable_cells_match_the_list() {
        let spec = MapSpec::apartment();
        let g = NavGrid::build(&spec.static_obstacles(), &spec.extent(), 0.1);
        for r in [0.0, 0.22, 0.37, 0.6, 5.0] {
            let cells = g.passable_cells(r);
            assert_eq!(g.passable_count(r), cells.len(), "r {r}");
            for k in [
                0,
                1,
                cells.len() / 3,
                cells.len().saturating_sub(1),
                cells.len(),
            ] {
                assert_eq!(g.nth_passable(r, k), cells.get(k).copied(), "r {r} k {k}");
            }
        }
        assert!(g.passable_count(0.37) > 1000 && g.passable_count(5.0) == 0);
    }
}
