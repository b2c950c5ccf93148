//! The likelihood field's inner loop: transform every beam end point by every particle, look
//! up a per-cell table, add. It is written so that the scalar path and the AVX2 path give
//! bit-identical sums:
//! - lanes are *particles*, never beams, so each particle's sum runs over its beams in the
//!   same order in both paths (no reassociated reduction);
//! - the same f32 operations in the same order (multiply, then add; no fused multiply-add);
//! - bounds without branches: the table is padded by one cell holding the "farther than
//!   `laser_likelihood_max_dist`" value on every side, and cell coordinates are clamped into
//!   the padded range, so a point anywhere off the map reads the pad.

use crate::core::pose::Pose2;

/// A per-cell table of per-beam terms, padded by one cell on every side.
#[derive(Debug, Clone)]
pub struct LfTable {
    /// Values, row-major, bottom row first, `(width + 2) * (height + 2)` of them.
    pub values: Vec<f32>,
    /// Row stride, `width + 2`.
    pub stride: usize,
    /// Largest padded column index, `width + 1`, as f32 for the clamp.
    pub max_ix: f32,
    /// Largest padded row index, `height + 1`.
    pub max_iy: f32,
    /// Map origin x, metres.
    pub origin_x: f64,
    /// Map origin y, metres.
    pub origin_y: f64,
    /// 1 / resolution, cells per metre.
    pub inv_res: f64,
}

/// A particle's pose in padded cell units with its heading's cos/sin scaled by 1/resolution.
#[derive(Debug, Clone, Copy)]
struct CellPose {
    px: f32,
    py: f32,
    c: f32,
    s: f32,
}

impl LfTable {
    fn cell_pose(&self, p: &Pose2) -> CellPose {
        let (s, c) = p.theta.sin_cos();
        CellPose {
            // +1: the pad column/row.
            px: ((p.x - self.origin_x) * self.inv_res + 1.0) as f32,
            py: ((p.y - self.origin_y) * self.inv_res + 1.0) as f32,
            c: (c * self.inv_res) as f32,
            s: (s * self.inv_res) as f32,
        }
    }

    #[inline(always)]
    fn lookup(&self, q: &CellPose, ex: f32, ey: f32) -> f32 {
        let gx = (q.px + q.c * ex) - q.s * ey;
        let gy = (q.py + q.s * ex) + q.c * ey;
        let ix = gx.max(0.0).min(self.max_ix) as i32;
        let iy = gy.max(0.0).min(self.max_iy) as i32;
        self.values[(iy * self.stride as i32 + ix) as usize]
    }

    /// The sum of table terms over all end points for one pose (scalar reference path).
    pub fn sum_one(&self, ex: &[f32], ey: &[f32], pose: &Pose2) -> f32 {
        let q = self.cell_pose(pose);
        let mut acc = 0.0f32;
        for (&x, &y) in ex.iter().zip(ey) {
            acc += self.lookup(&q, x, y);
        }
        acc
    }

    /// `out[i]` = the sum for `poses[i]`, using AVX2 gathers when `use_avx2` and the CPU has
    /// them; identical results either way.
    pub fn sum_batch(
        &self,
        ex: &[f32],
        ey: &[f32],
        poses: &[Pose2],
        out: &mut [f32],
        use_avx2: bool,
    ) {
        let n = poses.len().min(out.len());
        let mut done = 0;
        #[cfg(target_arch = "x86_64")]
        if use_avx2 && std::arch::is_x86_feature_detected!("avx2") {
            let chunks = n / 8;
            for k in 0..chunks {
                let mut qs = [CellPose {
                    px: 0.0,
                    py: 0.0,
                    c: 0.0,
                    s: 0.0,
                }; 8];
                for (l, q) in qs.iter_mut().enumerate() {
                    *q = self.cell_pose(&poses[8 * k + l]);
                }
                // SAFETY: AVX2 was detected at run time just above; indices are clamped into
                // the padded table inside the kernel.
                unsafe { self.sum8_avx2(ex, ey, &qs, &mut out[8 * k..8 * k + 8]) };
            }
            done = chunks * 8;
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = use_avx2;
        for i in done..n {
            out[i] = self.sum_one(ex, ey, &poses[i]);
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn sum8_avx2(&self, ex: &[f32], ey: &[f32], qs: &[CellPose; 8], out: &mut [f32]) {
        use std::arch::x86_64::*;
        let lane = |f: fn(&CellPose) -> f32| {
            let a: [f32; 8] = std::array::from_fn(|l| f(&qs[l]));
            // SAFETY: `a` is 8 f32, an unaligned load reads exactly it.
            unsafe { _mm256_loadu_ps(a.as_ptr()) }
        };
        let px = lane(|q| q.px);
        let py = lane(|q| q.py);
        let c = lane(|q| q.c);
        let s = lane(|q| q.s);
        let zero = _mm256_setzero_ps();
        let max_x = _mm256_set1_ps(self.max_ix);
        let max_y = _mm256_set1_ps(self.max_iy);
        let stride = _mm256_set1_epi32(self.stride as i32);
        let base = self.values.as_ptr();
        let mut acc = _mm256_setzero_ps();
        for (&x, &y) in ex.iter().zip(ey) {
            let bx = _mm256_set1_ps(x);
            let by = _mm256_set1_ps(y);
            // Same operation order as `lookup`: (p + c*x) - s*y and (p + s*x) + c*y.
            let gx = _mm256_sub_ps(
                _mm256_add_ps(px, _mm256_mul_ps(c, bx)),
                _mm256_mul_ps(s, by),
            );
            let gy = _mm256_add_ps(
                _mm256_add_ps(py, _mm256_mul_ps(s, bx)),
                _mm256_mul_ps(c, by),
            );
            // max(g, 0) returns 0 for a NaN g, like f32::max.
            let gx = _mm256_min_ps(_mm256_max_ps(gx, zero), max_x);
            let gy = _mm256_min_ps(_mm256_max_ps(gy, zero), max_y);
            let ix = _mm256_cvttps_epi32(gx);
            let iy = _mm256_cvttps_epi32(gy);
            let idx = _mm256_add_epi32(_mm256_mullo_epi32(iy, stride), ix);
            // SAFETY: every index is in [0, values.len()) by the clamp above.
            let v = unsafe { _mm256_i32gather_ps::<4>(base, idx) };
            acc = _mm256_add_ps(acc, v);
        }
        // SAFETY: `out` has at least 8 elements (the caller passes an 8-slice).
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), acc) };
    }
}
