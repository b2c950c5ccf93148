//! The exact Euclidean distance transform of a map's occupied cells, computed once per map.
//!
//! Felzenszwalb and Huttenlocher's separable algorithm (lower envelope of parabolas, one pass
//! per axis) gives the exact squared distance between cell centres in O(cells). The likelihood
//! field (Probabilistic Robotics, Table 6.3) and the grid localizer's precomputation read it.

use super::grid_map::{CellState, OccupancyGrid};

/// Distance from every cell centre to the nearest OCCUPIED cell centre (unknown cells are no
/// obstacle: Nav2's `map_update_cspace` seeds only `occ_state == +1`), in metres, stored as
/// f32 row-major with the same layout as the [`OccupancyGrid`]. Cells farther than
/// `max_dist` are clamped to `max_dist`, so lookups need no further branch.
#[derive(Debug, Clone)]
pub struct DistanceField {
    width: usize,
    height: usize,
    resolution: f64,
    origin_x: f64,
    origin_y: f64,
    max_dist: f32,
    dist: Vec<f32>,
}

/// One-dimensional squared distance transform of `f` (Felzenszwalb & Huttenlocher 2012).
fn edt_1d(f: &[f64], out: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        if f[q].is_infinite() && f[v[k]].is_infinite() {
            continue;
        }
        loop {
            let p = v[k];
            // Intersection of the parabolas rooted at q and p.
            let s = if f[p].is_infinite() {
                f64::NEG_INFINITY
            } else {
                ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64))
            };
            if s <= z[k] && k > 0 {
                k -= 1;
                continue;
            }
            if s <= z[k] {
                // k == 0 and the new parabola dominates everywhere: replace the root.
                v[0] = q;
                z[0] = f64::NEG_INFINITY;
                z[1] = f64::INFINITY;
                break;
            }
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = f64::INFINITY;
            break;
        }
    }
    k = 0;
    for (q, o) in out.iter_mut().enumerate().take(n) {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        let d = q as f64 - p as f64;
        *o = if f[p].is_infinite() {
            f64::INFINITY
        } else {
            d * d + f[p]
        };
    }
}

impl DistanceField {
    /// The exact distance transform of `map`'s occupied cells, clamped at `max_dist` metres
    /// (Nav2's `laser_likelihood_max_dist`). A map with no occupied cell is `max_dist`
    /// everywhere.
    pub fn new(map: &OccupancyGrid, max_dist: f64) -> Self {
        let (w, h) = (map.width(), map.height());
        let n = w.max(h);
        let mut grid: Vec<f64> = map
            .cells()
            .iter()
            .map(|c| {
                if *c == CellState::Occupied {
                    0.0
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        let (mut f, mut out) = (vec![0.0; n], vec![0.0; n]);
        let (mut v, mut z) = (vec![0usize; n], vec![0.0; n + 1]);
        // Columns first, then rows: the squared EDT is separable.
        for ix in 0..w {
            for iy in 0..h {
                f[iy] = grid[iy * w + ix];
            }
            edt_1d(&f[..h], &mut out[..h], &mut v, &mut z);
            for iy in 0..h {
                grid[iy * w + ix] = out[iy];
            }
        }
        for iy in 0..h {
            f[..w].copy_from_slice(&grid[iy * w..(iy + 1) * w]);
            edt_1d(&f[..w], &mut out[..w], &mut v, &mut z);
            grid[iy * w..(iy + 1) * w].copy_from_slice(&out[..w]);
        }
        let res = map.resolution();
        let dist = grid
            .iter()
            .map(|d2| (d2.sqrt() * res).min(max_dist) as f32)
            .collect();
        let o = map.origin();
        Self {
            width: w,
            height: h,
            resolution: res,
            origin_x: o.x,
            origin_y: o.y,
            max_dist: max_dist as f32,
            dist,
        }
    }

    /// Distance in metres from world point (x, y) to the nearest obstacle; `max_dist` outside
    /// the map.
    pub fn distance_at(&self, x: f64, y: f64) -> f32 {
        let ix = ((x - self.origin_x) / self.resolution).floor();
        let iy = ((y - self.origin_y) / self.resolution).floor();
        if ix < 0.0 || iy < 0.0 || ix >= self.width as f64 || iy >= self.height as f64 {
            return self.max_dist;
        }
        self.dist[iy as usize * self.width + ix as usize]
    }

    /// Like [`DistanceField::distance_at`], but `None` for a point off the map (Nav2's beam
    /// skipping counts only on-map end points).
    pub fn distance_on_map(&self, x: f64, y: f64) -> Option<f32> {
        let ix = ((x - self.origin_x) / self.resolution).floor();
        let iy = ((y - self.origin_y) / self.resolution).floor();
        if ix < 0.0 || iy < 0.0 || ix >= self.width as f64 || iy >= self.height as f64 {
            return None;
        }
        Some(self.dist[iy as usize * self.width + ix as usize])
    }

    /// The clamp distance, metres.
    pub fn max_dist(&self) -> f32 {
        self.max_dist
    }
    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Cell edge, metres.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    /// Lower-left corner of cell (0, 0), metres.
    pub fn origin(&self) -> (f64, f64) {
        (self.origin_x, self.origin_y)
    }
    /// Distances in metres, row-major, bottom row first.
    pub fn distances(&self) -> &[f32] {
        &self.dist
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute_force(map: &OccupancyGrid, max_dist: f64) -> Vec<f32> {
        let occ: Vec<(i64, i64)> = (0..map.height() as i64)
            .flat_map(|y| (0..map.width() as i64).map(move |x| (x, y)))
            .filter(|&(x, y)| map.get(x, y) == CellState::Occupied)
            .collect();
        let mut out = Vec::new();
        for iy in 0..map.height() as i64 {
            for ix in 0..map.width() as i64 {
                let best = occ
                    .iter()
                    .map(|&(ox, oy)| (((ox - ix).pow(2) + (oy - iy).pow(2)) as f64).sqrt())
                    .fold(f64::INFINITY, f64::min);
                out.push((best * map.resolution()).min(max_dist) as f32);
            }
        }
        out
    }

    #[test]
    fn matches_brute_force_exactly() {
        // A deterministic scatter of obstacles (a small LCG, no RNG crate needed here).
        let (w, h) = (37, 23);
        let mut state = 12345u64;
        let cells = (0..w * h)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                if (state >> 33).is_multiple_of(17) {
                    CellState::Occupied
                } else {
                    CellState::Free
                }
            })
            .collect();
        let map = OccupancyGrid::new(w, h, 0.05, 0.0, 0.0, cells).unwrap();
        let df = DistanceField::new(&map, 10.0);
        let bf = brute_force(&map, 10.0);
        for (a, b) in df.distances().iter().zip(&bf) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
    }

    #[test]
    fn clamps_and_handles_empty_maps() {
        let mut cells = vec![CellState::Free; 50];
        cells[0] = CellState::Occupied;
        let map = OccupancyGrid::new(50, 1, 0.1, 0.0, 0.0, cells).unwrap();
        let df = DistanceField::new(&map, 2.0);
        assert!((df.distance_at(0.35, 0.05) - 0.3).abs() < 1e-6);
        assert_eq!(df.distance_at(4.95, 0.05), 2.0);
        assert_eq!(df.distance_at(-1.0, 0.0), 2.0);
        let empty = OccupancyGrid::new(4, 4, 0.1, 0.0, 0.0, vec![CellState::Free; 16]).unwrap();
        assert!(
            DistanceField::new(&empty, 2.0)
                .distances()
                .iter()
                .all(|d| *d == 2.0)
        );
    }
}
