//! Line 2 of Table 8.1 as a scatter with a bounded kernel, with the coarsening correction.
//!
//! The literal sum over all cells for all cells is O(|G|^2) (1.2e11 kernel evaluations at
//! 0.15 m x 5 deg). Instead each live cell pushes its mass to the few cells around its
//! predicted pose (Thrun's selective updating: a cell with no mass costs nothing). Because
//! the odometry control is the same for every cell, the predicted displacement depends only
//! on the source heading bin, and the heading change not at all: the kernel is built once per
//! prediction per bin, and the 3D kernel factors into an (x, y) scatter followed by one
//! circular heading convolution shared by every cell.

use crate::core::LocalizerError;
use crate::core::{OdometryControl, normalize_angle};

use super::config::GridConfig;
use super::layout::{GridLayout, NO_CELL};
use super::row_pool::RowPool;
use super::rows::{madd_row, row_sum};

/// Standard deviations of the prediction kernel: planar (metres) and heading (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KernelSigmas {
    /// Planar standard deviation, metres.
    pub xy: f64,
    /// Heading standard deviation, radians.
    pub yaw: f64,
}

/// Rotation magnitude as Nav2 measures it for the noise: a backwards move is not a half-turn.
fn rot_noise(rot: f64) -> f64 {
    let a = normalize_angle(rot).abs();
    a.min((std::f64::consts::PI - a).abs())
}

/// The kernel widths for control `u`: the odometry motion model's variances (Probabilistic
/// Robotics Table 5.6, Nav2's `alpha1..alpha4`), and, with the coarsening correction, half
/// the cell in quadrature so that a move shorter than a cell still moves mass.
pub(crate) fn kernel_sigmas(u: &OdometryControl, cfg: &GridConfig) -> KernelSigmas {
    let (r1, r2, t) = (rot_noise(u.rot1), rot_noise(u.rot2), u.trans);
    let var_rot1 = cfg.alpha1 * r1 * r1 + cfg.alpha2 * t * t;
    let var_rot2 = cfg.alpha1 * r2 * r2 + cfg.alpha2 * t * t;
    let var_trans = cfg.alpha3 * t * t + cfg.alpha4 * (r1 * r1 + r2 * r2);
    // Along-track var_trans, across-track t^2 var_rot1: an isotropic kernel keeps their mean.
    let mut var_xy = 0.5 * (var_trans + t * t * var_rot1);
    let mut var_yaw = var_rot1 + var_rot2;
    if cfg.coarsening_correction {
        let half_xy = 0.5 * cfg.xy_resolution;
        let half_yaw = 0.5 * cfg.yaw_resolution;
        var_xy += half_xy * half_xy;
        var_yaw += half_yaw * half_yaw;
    }
    KernelSigmas {
        xy: var_xy.sqrt(),
        yaw: var_yaw.sqrt(),
    }
}

/// A discretised 1D Gaussian centred `shift` cells from the source cell with `sigma` cells,
/// cut at `k` sigmas and normalized. When no cell centre lies inside the cut (a kernel
/// narrower than a cell), all mass goes to the nearest cell: exactly the centre-to-centre
/// behaviour of Table 8.1 that freezes a coarse grid.
pub(crate) fn kernel_1d(shift: f64, sigma: f64, k: f64) -> Vec<(i32, f32)> {
    let lo = (shift - k * sigma).ceil() as i32;
    let hi = (shift + k * sigma).floor() as i32;
    if lo > hi || sigma <= 0.0 {
        return vec![(shift.round() as i32, 1.0)];
    }
    let w: Vec<(i32, f64)> = (lo..=hi)
        .map(|o| {
            let z = (o as f64 - shift) / sigma;
            (o, (-0.5 * z * z).exp())
        })
        .collect();
    let total: f64 = w.iter().map(|(_, v)| v).sum();
    w.into_iter()
        .map(|(o, v)| (o, (v / total) as f32))
        .collect()
}

/// Per-heading 1D kernels along one axis, laid out for whole-row operations: offset
/// `lo + k` carries weight `w[k * bins + j]` for source heading bin `j` (0 where that bin's
/// kernel does not reach), so one offset is one multiply-add over a contiguous row.
#[derive(Debug, Clone, Default)]
struct AxisKernel {
    lo: i32,
    n: usize,
    w: Vec<f32>,
}

impl AxisKernel {
    /// The kernels for per-bin shifts `shifts` (cells) with `sigma` cells, cut at `k`.
    fn build(&mut self, shifts: &[f64], sigma: f64, k: f64) {
        let bins = shifts.len();
        let per: Vec<Vec<(i32, f32)>> = shifts.iter().map(|&s| kernel_1d(s, sigma, k)).collect();
        let lo = per.iter().flatten().map(|(o, _)| *o).min().unwrap_or(0);
        let hi = per.iter().flatten().map(|(o, _)| *o).max().unwrap_or(0);
        self.lo = lo;
        self.n = (hi - lo + 1) as usize;
        self.w.clear();
        self.w.resize(self.n * bins, 0.0);
        for (j, ker) in per.iter().enumerate() {
            for &(o, w) in ker {
                self.w[(o - lo) as usize * bins + j] = w;
            }
        }
    }
}

/// Scratch and kernels of the prediction, kept between updates so a step allocates nothing.
///
/// The 3D kernel is separable: an x pass and a y pass (each with per-heading kernels, since
/// the displacement depends on the source heading) into dense scratch rows, then one circular
/// heading convolution shared by every cell. Each pass is a multiply-add of whole
/// `yaw_bins`-long rows, and only rows that hold mass are visited (selective updating), so
/// the cost is about (x taps + y taps + heading taps) x bins per live cell instead of their
/// product. The scratch rows are addressed by dense (x, y) cell, so mass can cross a wall cell
/// on the x pass and land in free space on the y pass, exactly as the direct 3D scatter would;
/// but a row exists only for a cell some pass touched (a pool grown on demand, 4 bytes of slot
/// per dense planar cell), so on a large scanned map, mostly walls, unknown and outside, the
/// scratch scales with the free area the belief covers, not with the map's bounding box.
#[derive(Debug, Clone, Default)]
pub(crate) struct Predictor {
    /// The x pass's rows (`slot * bins`); zero between predictions.
    x_pass: RowPool,
    /// The y pass's rows; zero between predictions.
    y_pass: RowPool,
    /// The y pass's slots in dense order.
    order: Vec<u32>,
    kx: AxisKernel,
    ky: AxisKernel,
    shifts: Vec<f64>,
}

impl Predictor {
    /// Scratch for a grid of `layout`'s size (rows are allocated by the first predictions).
    pub fn new(layout: &GridLayout) -> Self {
        let dense = layout.width * layout.height;
        Self {
            x_pass: RowPool::new(dense, layout.yaw_bins),
            y_pass: RowPool::new(dense, layout.yaw_bins),
            ..Self::default()
        }
    }

    /// Heap bytes held by the scratch.
    pub fn memory_bytes(&self) -> usize {
        self.x_pass.memory_bytes()
            + self.y_pass.memory_bytes()
            + (self.kx.w.capacity() + self.ky.w.capacity() + self.order.capacity()) * 4
            + self.shifts.capacity() * 8
    }

    /// Moves `belief` by control `u`. Only the (x, y) cells in `active` are read; on return
    /// `next_active` lists (sorted) the cells that hold mass, and the belief is normalized. Mass
    /// pushed into cells without state (walls, outside the map) is dropped: the map says the
    /// robot cannot be there. Returns the kernel widths used.
    pub fn predict(
        &mut self,
        layout: &GridLayout,
        cfg: &GridConfig,
        u: &OdometryControl,
        belief: &mut [f32],
        active: &[u32],
        next_active: &mut Vec<u32>,
    ) -> Result<KernelSigmas, LocalizerError> {
        let sig = kernel_sigmas(u, cfg);
        let t = layout.yaw_bins;
        let (w, h) = (layout.width as i64, layout.height as i64);
        let res = layout.resolution;
        let k = cfg.kernel_sigmas;

        // Planar kernels per source heading (the displacement depends on it).
        self.shifts.clear();
        self.shifts
            .extend((0..t).map(|j| u.trans * (layout.bin_angle(j) + u.rot1).cos() / res));
        self.kx.build(&self.shifts, sig.xy / res, k);
        self.shifts.clear();
        self.shifts
            .extend((0..t).map(|j| u.trans * (layout.bin_angle(j) + u.rot1).sin() / res));
        self.ky.build(&self.shifts, sig.xy / res, k);

        // One heading kernel for all cells, folded onto the circle.
        let dtheta = layout.yaw_resolution;
        let mut yaw_w = vec![0.0f32; t];
        for (o, wt) in kernel_1d((u.rot1 + u.rot2) / dtheta, sig.yaw / dtheta, k) {
            yaw_w[o.rem_euclid(t as i32) as usize] += wt;
        }

        // x pass: live rows of the belief into dense rows.
        for &c in active {
            let c = c as usize;
            let (ix, iy) = layout.cells[c];
            let row = iy as i64 * w + ix as i64;
            let src = &belief[c * t..(c + 1) * t];
            for kk in 0..self.kx.n {
                let ox = self.kx.lo as i64 + kk as i64;
                if !(0..w).contains(&(ix as i64 + ox)) {
                    continue; // off the map: the mass is dropped
                }
                let dst = self.x_pass.row_mut((row + ox) as usize);
                madd_row(dst, src, &self.kx.w[kk * t..(kk + 1) * t]);
            }
        }
        for &c in active {
            let c = c as usize;
            belief[c * t..(c + 1) * t].fill(0.0);
        }

        // y pass.
        for slot in 0..self.x_pass.len() {
            let r = self.x_pass.dense_of(slot);
            let y = (r / layout.width) as i64;
            let src = self.x_pass.slot_row(slot);
            for kk in 0..self.ky.n {
                let oy = self.ky.lo as i64 + kk as i64;
                if !(0..h).contains(&(y + oy)) {
                    continue;
                }
                let dst = self.y_pass.row_mut((r as i64 + oy * w) as usize);
                madd_row(dst, src, &self.ky.w[kk * t..(kk + 1) * t]);
            }
        }
        self.x_pass.clear();

        // Heading convolution into the free cells' rows (in dense order, so the live set comes
        // out sorted); the new live set.
        next_active.clear();
        let mut total = 0.0f64;
        self.y_pass.sorted_slots(&mut self.order);
        for &slot in &self.order {
            let slot = slot as usize;
            let r = self.y_pass.dense_of(slot);
            let src = self.y_pass.slot_row(slot);
            let c = layout.index[r];
            if c == NO_CELL {
                continue; // a wall or outside the map: the robot is not there
            }
            let c = c as usize;
            let out = &mut belief[c * t..(c + 1) * t];
            for (o, &wt) in yaw_w.iter().enumerate() {
                if wt == 0.0 {
                    continue;
                }
                // out[(j + o) mod t] += wt * src[j], as two contiguous runs.
                for (d, s) in out[o..].iter_mut().zip(&src[..t - o]) {
                    *d += wt * s;
                }
                for (d, s) in out[..o].iter_mut().zip(&src[t - o..]) {
                    *d += wt * s;
                }
            }
            let mass = row_sum(out) as f64;
            if mass > 0.0 {
                total += mass;
                next_active.push(c as u32);
            }
        }
        self.y_pass.clear();
        if !(total > 0.0 && total.is_finite()) {
            return Err(LocalizerError::Diverged(format!(
                "grid prediction left no mass in free space (total {total})"
            )));
        }
        let scale = (1.0 / total) as f32;
        for &c in next_active.iter() {
            let c = c as usize;
            for v in &mut belief[c * t..(c + 1) * t] {
                *v *= scale;
            }
        }
        Ok(sig)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernel_is_normalized_and_centred() {
        let k = kernel_1d(0.25, 0.5, 2.5);
        let offsets: Vec<i32> = k.iter().map(|(o, _)| *o).collect();
        // Centres within 0.25 +- 1.25 cells: -1, 0, 1.
        assert_eq!(offsets, vec![-1, 0, 1]);
        let total: f32 = k.iter().map(|(_, w)| w).sum();
        assert!((total - 1.0).abs() < 1e-6);
        let mean: f32 = k.iter().map(|(o, w)| *o as f32 * w).sum();
        // The discrete mean is pulled toward the shift (0.25) but not all the way.
        assert!(mean > 0.15 && mean < 0.25, "{mean}");
    }

    #[test]
    fn narrow_kernel_falls_back_to_the_nearest_centre() {
        // 0.1 m move on a 0.4 m grid with 3 cm noise: the centre-to-centre model of Table 8.1.
        assert_eq!(kernel_1d(0.25, 0.08, 2.5), vec![(0, 1.0)]);
        assert_eq!(kernel_1d(0.75, 0.08, 2.5), vec![(1, 1.0)]);
    }

    #[test]
    fn coarsening_puts_half_a_cell_in_quadrature() {
        let u = OdometryControl {
            rot1: 0.0,
            trans: 0.1,
            rot2: 0.0,
        };
        let mut cfg = GridConfig::with_resolution(0.4, 15.0);
        cfg.alpha1 = 0.0;
        cfg.alpha2 = 0.0;
        cfg.alpha3 = 0.09; // var_trans = 0.09 * 0.01, var_xy = var_trans / 2
        cfg.alpha4 = 0.0;
        let s = kernel_sigmas(&u, &cfg);
        assert!((s.xy - (0.0009f64 / 2.0 + 0.04).sqrt()).abs() < 1e-12);
        assert!((s.yaw - 7.5f64.to_radians()).abs() < 1e-12);
        cfg.coarsening_correction = false;
        let s = kernel_sigmas(&u, &cfg);
        assert!((s.xy - (0.0009f64 / 2.0).sqrt()).abs() < 1e-12);
        assert_eq!(s.yaw, 0.0);
    }

    /// The separable row passes equal the direct 3D scatter of Table 8.1's line 2 with the
    /// same kernels, including mass that crosses a wall cell and mass dropped into walls.
    #[test]
    fn separable_passes_equal_the_direct_scatter() {
        use crate::core::{CellState, OccupancyGrid};
        // 4 x 3 m at 0.1 m with a wall segment at x in [1.5, 1.7), y < 2.
        let (w, h) = (40, 30);
        let cells = (0..w * h)
            .map(|i| {
                let (ix, iy) = (i % w, i / w);
                if (15..17).contains(&ix) && iy < 20 {
                    CellState::Occupied
                } else {
                    CellState::Free
                }
            })
            .collect();
        let map = OccupancyGrid::new(w, h, 0.1, 0.0, 0.0, cells).unwrap();
        let cfg = GridConfig::with_resolution(0.2, 30.0);
        let g = GridLayout::new(&map, 0.2, cfg.yaw_bins()).unwrap();
        let t = g.yaw_bins;
        let mut belief = vec![0.0f32; g.pose_count()];
        let mut active = Vec::new();
        // A few cells next to the wall, several headings each, deterministic masses.
        for (k, (x, y)) in [(1.3, 1.1), (1.1, 1.3), (1.3, 0.5), (2.1, 2.5)]
            .iter()
            .enumerate()
        {
            let c = g.cell_at(*x, *y).unwrap();
            active.push(c as u32);
            for j in 0..t {
                belief[c * t + j] = ((k * t + j) % 7) as f32 + 0.5;
            }
        }
        active.sort_unstable();
        let total: f32 = belief.iter().sum();
        belief.iter_mut().for_each(|v| *v /= total);
        let u = OdometryControl {
            rot1: 0.3,
            trans: 0.35,
            rot2: -0.9,
        };

        // Direct scatter, pose cell by pose cell.
        let sig = kernel_sigmas(&u, &cfg);
        let yaw_k = kernel_1d(
            (u.rot1 + u.rot2) / g.yaw_resolution,
            sig.yaw / g.yaw_resolution,
            2.5,
        );
        let mut direct = vec![0.0f64; g.pose_count()];
        for &c in &active {
            let c = c as usize;
            let (ix, iy) = g.cells[c];
            for j in 0..t {
                let m = belief[c * t + j] as f64;
                let heading = g.bin_angle(j) + u.rot1;
                let kx = kernel_1d(u.trans * heading.cos() / 0.2, sig.xy / 0.2, 2.5);
                let ky = kernel_1d(u.trans * heading.sin() / 0.2, sig.xy / 0.2, 2.5);
                for &(dx, wx) in &kx {
                    for &(dy, wy) in &ky {
                        let Some(d) = g.cell_at_index(ix as i64 + dx as i64, iy as i64 + dy as i64)
                        else {
                            continue;
                        };
                        for &(o, wo) in &yaw_k {
                            let jj = (j as i32 + o).rem_euclid(t as i32) as usize;
                            direct[d * t + jj] += m * (wx * wy * wo) as f64;
                        }
                    }
                }
            }
        }
        let kept: f64 = direct.iter().sum();
        assert!(kept < 0.999, "some mass must land in the wall ({kept})");

        let mut p = Predictor::new(&g);
        let mut next = Vec::new();
        p.predict(&g, &cfg, &u, &mut belief, &active, &mut next)
            .unwrap();
        for (k, (&a, &b)) in belief.iter().zip(&direct).enumerate() {
            assert!(
                (a as f64 - b / kept).abs() < 1e-6,
                "pose cell {k}: {a} vs {}",
                b / kept
            );
        }
        // The live set is exactly the cells that received mass, sorted.
        let mut want: Vec<u32> = (0..g.xy_count())
            .filter(|&c| direct[c * t..(c + 1) * t].iter().any(|&v| v > 0.0))
            .map(|c| c as u32)
            .collect();
        want.sort_unstable();
        assert_eq!(next, want);
        // The scratch is clean for the next prediction.
        assert!(p.x_pass.is_clean() && p.y_pass.is_clean());
    }
}
