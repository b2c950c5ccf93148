//! Line 2 of Table 8.1 as a scatter with a bounded kernel, with the coarsening correction.
//!
//! The literal sum over all cells for all cells is O(|G|^2) (1.2e11 kernel evaluations at
//! 0.15 m x 5 deg). Instead each live cell pushes its mass to the few cells around its
//! predicted pose (Thrun's selective updating: a cell with no mass costs nothing). Because
//! the odometry control is the same for every cell, the predicted displacement depends only
//! on the source heading bin, and the heading change not at all: the kernel is built once per
//! prediction per bin, and the 3D kernel factors into an (x, y) scatter followed by one
//! circular heading convolution shared by every cell.

use crate::core::error::LocalizerError;
use crate::core::pose::{OdometryControl, normalize_angle};

use super::config::GridConfig;
use super::layout::GridLayout;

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

/// Scratch and kernels of the prediction, kept between updates so a step allocates nothing.
#[derive(Debug, Clone, Default)]
pub(crate) struct Predictor {
    /// Belief after the (x, y) scatter, before the heading convolution; all zero between
    /// predictions.
    scattered: Vec<f32>,
    /// Per (x, y) cell: 1 when it received mass this prediction.
    touched: Vec<u8>,
    /// The cells that received mass, in first-touch order.
    touched_list: Vec<u32>,
    /// Per source heading bin, the (dx, dy, weight) entries of its planar kernel.
    xy_kernel: Vec<(i32, i32, f32)>,
    /// `xy_kernel[xy_start[j]..xy_start[j + 1]]` belongs to bin `j`.
    xy_start: Vec<usize>,
}

impl Predictor {
    /// Scratch for a grid of `layout`'s size.
    pub fn new(layout: &GridLayout) -> Self {
        Self {
            scattered: vec![0.0; layout.pose_count()],
            touched: vec![0; layout.xy_count()],
            ..Self::default()
        }
    }

    /// Heap bytes held by the scratch.
    pub fn memory_bytes(&self) -> usize {
        self.scattered.capacity() * 4
            + self.touched.capacity()
            + self.touched_list.capacity() * 4
            + self.xy_kernel.capacity() * std::mem::size_of::<(i32, i32, f32)>()
            + self.xy_start.capacity() * std::mem::size_of::<usize>()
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
        let t_bins = layout.yaw_bins;
        let res = layout.resolution;
        let k = cfg.kernel_sigmas;

        // Planar kernels, one per source heading (the displacement depends on it).
        self.xy_kernel.clear();
        self.xy_start.clear();
        for j in 0..t_bins {
            self.xy_start.push(self.xy_kernel.len());
            let heading = layout.bin_angle(j) + u.rot1;
            let kx = kernel_1d(u.trans * heading.cos() / res, sig.xy / res, k);
            let ky = kernel_1d(u.trans * heading.sin() / res, sig.xy / res, k);
            for &(dy, wy) in &ky {
                for &(dx, wx) in &kx {
                    self.xy_kernel.push((dx, dy, wx * wy));
                }
            }
        }
        self.xy_start.push(self.xy_kernel.len());

        // One heading kernel for all cells, folded onto the circle.
        let dtheta = layout.yaw_resolution;
        let mut yaw_w = vec![0.0f32; t_bins];
        for (o, w) in kernel_1d((u.rot1 + u.rot2) / dtheta, sig.yaw / dtheta, k) {
            yaw_w[o.rem_euclid(t_bins as i32) as usize] += w;
        }
        let yaw_kernel: Vec<(usize, f32)> = yaw_w
            .iter()
            .enumerate()
            .filter(|(_, w)| **w > 0.0)
            .map(|(o, w)| (o, *w))
            .collect();

        // (x, y) scatter, keeping each source's heading bin.
        for &c in active.iter() {
            let c = c as usize;
            let (ix, iy) = layout.cells[c];
            let src = &belief[c * t_bins..(c + 1) * t_bins];
            for (j, &m) in src.iter().enumerate() {
                if m == 0.0 {
                    continue; // selective updating
                }
                for &(dx, dy, w) in &self.xy_kernel[self.xy_start[j]..self.xy_start[j + 1]] {
                    let Some(d) =
                        layout.cell_at_index(ix as i64 + dx as i64, iy as i64 + dy as i64)
                    else {
                        continue;
                    };
                    self.scattered[d * t_bins + j] += m * w;
                    if self.touched[d] == 0 {
                        self.touched[d] = 1;
                        self.touched_list.push(d as u32);
                    }
                }
            }
        }
        for &c in active.iter() {
            let c = c as usize;
            belief[c * t_bins..(c + 1) * t_bins].fill(0.0);
        }

        // Heading convolution into the belief, and the new live set.
        self.touched_list.sort_unstable();
        let mut total = 0.0f64;
        for &d in &self.touched_list {
            let d = d as usize;
            self.touched[d] = 0;
            let row = d * t_bins;
            for j in 0..t_bins {
                let v = self.scattered[row + j];
                if v == 0.0 {
                    continue;
                }
                self.scattered[row + j] = 0.0;
                for &(o, w) in &yaw_kernel {
                    let jj = j + o;
                    let jj = if jj >= t_bins { jj - t_bins } else { jj };
                    belief[row + jj] += v * w;
                }
            }
            total += belief[row..row + t_bins]
                .iter()
                .map(|&v| v as f64)
                .sum::<f64>();
        }
        next_active.clear();
        next_active.extend_from_slice(&self.touched_list);
        self.touched_list.clear();
        if !(total > 0.0 && total.is_finite()) {
            return Err(LocalizerError::Diverged(format!(
                "grid prediction left no mass in free space (total {total})"
            )));
        }
        let scale = (1.0 / total) as f32;
        for &d in next_active.iter() {
            let d = d as usize;
            for v in &mut belief[d * t_bins..(d + 1) * t_bins] {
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
}
