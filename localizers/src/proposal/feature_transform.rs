//! The feature transform of a map: for every cell, WHICH occupied cell is nearest, not only how
//! far it is.
//!
//! The sensor proposal needs the direction from a candidate sensor position to its nearest
//! obstacle (that direction is where the scan's shortest beam must point), and the core
//! [`DistanceField`](crate::core::DistanceField) only stores distances. This is
//! the same separable lower-envelope algorithm (Felzenszwalb & Huttenlocher 2012), run once per
//! map, keeping the argmin of each pass: the column pass finds the nearest occupied row in every
//! column, the row pass picks the column whose parabola is lowest.

use crate::core::{CellState, OccupancyGrid};

/// Marks a cell with no occupied cell anywhere in the map.
const NONE: u32 = u32::MAX;

/// Nearest occupied cell of every cell, row-major with the [`OccupancyGrid`]'s layout.
#[derive(Debug, Clone)]
pub struct FeatureTransform {
    width: usize,
    height: usize,
    resolution: f64,
    nearest: Vec<u32>,
}

/// Lower envelope of the parabolas `(x - q)^2 + f[q]` over the finite entries of `f`: writes in
/// `arg[x]` the root `q` of the lowest parabola at `x` (or `NONE` when every entry is infinite).
fn lower_envelope_argmin(f: &[f64], arg: &mut [u32], v: &mut Vec<usize>, z: &mut Vec<f64>) {
    v.clear();
    z.clear();
    for (q, &fq) in f.iter().enumerate() {
        if !fq.is_finite() {
            continue;
        }
        loop {
            let Some(&p) = v.last() else {
                v.push(q);
                z.push(f64::NEG_INFINITY);
                break;
            };
            // Abscissa where the parabola rooted at q starts to undercut the one rooted at p.
            let (qf, pf) = (q as f64, p as f64);
            let s = ((fq + qf * qf) - (f[p] + pf * pf)) / (2.0 * (qf - pf));
            // z[0] is -inf, so the first parabola is never popped.
            if s <= *z.last().unwrap_or(&f64::NEG_INFINITY) {
                v.pop();
                z.pop();
                continue;
            }
            v.push(q);
            z.push(s);
            break;
        }
    }
    if v.is_empty() {
        arg.fill(NONE);
        return;
    }
    let mut k = 0usize;
    for (x, a) in arg.iter_mut().enumerate() {
        while k + 1 < v.len() && z[k + 1] < x as f64 {
            k += 1;
        }
        *a = v[k] as u32;
    }
}

impl FeatureTransform {
    /// The exact nearest-occupied-cell map of `map` (distances between cell centres).
    pub fn new(map: &OccupancyGrid) -> Self {
        let (w, h) = (map.width(), map.height());
        let cells = map.cells();
        // Column pass: nearest occupied row in the same column (two linear sweeps).
        let mut near_row = vec![NONE; w * h];
        for ix in 0..w {
            let mut last = NONE;
            for iy in 0..h {
                if cells[iy * w + ix] == CellState::Occupied {
                    last = iy as u32;
                }
                near_row[iy * w + ix] = last;
            }
            let mut next = NONE;
            for iy in (0..h).rev() {
                if cells[iy * w + ix] == CellState::Occupied {
                    next = iy as u32;
                }
                let below = near_row[iy * w + ix];
                let pick = match (below, next) {
                    (NONE, n) => n,
                    (b, NONE) => b,
                    (b, n) => {
                        if iy as u32 - b <= n - iy as u32 {
                            b
                        } else {
                            n
                        }
                    }
                };
                near_row[iy * w + ix] = pick;
            }
        }
        // Row pass: minimise (x - q)^2 + dy(q)^2 over the columns q of the row.
        let mut nearest = vec![NONE; w * h];
        let mut f = vec![0.0f64; w];
        let mut arg = vec![NONE; w];
        let (mut v, mut z) = (Vec::with_capacity(w), Vec::with_capacity(w));
        for iy in 0..h {
            for ix in 0..w {
                let r = near_row[iy * w + ix];
                f[ix] = if r == NONE {
                    f64::INFINITY
                } else {
                    let dy = r as f64 - iy as f64;
                    dy * dy
                };
            }
            lower_envelope_argmin(&f, &mut arg, &mut v, &mut z);
            for ix in 0..w {
                let q = arg[ix];
                nearest[iy * w + ix] = if q == NONE {
                    NONE
                } else {
                    near_row[iy * w + q as usize] * w as u32 + q
                };
            }
        }
        Self {
            width: w,
            height: h,
            resolution: map.resolution(),
            nearest,
        }
    }

    /// Index (`iy * width + ix`) of the occupied cell nearest to cell `index`, or `None` when the
    /// map has no occupied cell.
    pub fn nearest(&self, index: usize) -> Option<usize> {
        match self.nearest.get(index) {
            Some(&n) if n != NONE => Some(n as usize),
            _ => None,
        }
    }

    /// Distance in metres between the centre of cell `index` and the centre of its nearest
    /// occupied cell; `+inf` when the map has no occupied cell.
    pub fn distance(&self, index: usize) -> f64 {
        match self.nearest(index) {
            Some(n) => {
                let (ax, ay) = ((index % self.width) as f64, (index / self.width) as f64);
                let (bx, by) = ((n % self.width) as f64, (n / self.width) as f64);
                (ax - bx).hypot(ay - by) * self.resolution
            }
            None => f64::INFINITY,
        }
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Approximate heap size in bytes.
    pub fn memory_bytes(&self) -> usize {
        self.nearest.len() * std::mem::size_of::<u32>()
    }
}
