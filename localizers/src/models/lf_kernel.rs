//! The likelihood field's inner loop: transform every beam end point by every particle, look
//! up a per-cell table, add. It is written so that the scalar path and the AVX2 path give
//! bit-identical sums:
//! - lanes are *particles*, never beams, so each particle's sum runs over its beams in the
//!   same order in both paths (no reassociated reduction);
//! - the same f32 operations in the same order (multiply, then add; no fused multiply-add);
//! - bounds without branches: the table is padded by one cell holding the "farther than
//!   `laser_likelihood_max_dist`" value on every side, and cell coordinates are clamped into
//!   the padded range, so a point anywhere off the map reads the pad.

use crate::core::Pose2;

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
            // Two groups of 8 particles per pass over the beams: two independent gather and
            // accumulate chains hide the gather latency. The remainder goes 8 at a time.
            let mut qs = [CellPose {
                px: 0.0,
                py: 0.0,
                c: 0.0,
                s: 0.0,
            }; 32];
            while n - done >= 16 {
                for (l, q) in qs.iter_mut().take(16).enumerate() {
                    *q = self.cell_pose(&poses[done + l]);
                }
                // SAFETY: AVX2 was detected at run time just above; indices are clamped into
                // the padded table inside the kernel.
                unsafe { self.sum_avx2::<2>(ex, ey, &qs[..16], &mut out[done..done + 16]) };
                done += 16;
            }
            while n - done >= 8 {
                for (l, q) in qs.iter_mut().take(8).enumerate() {
                    *q = self.cell_pose(&poses[done + l]);
                }
                // SAFETY: as above.
                unsafe { self.sum_avx2::<1>(ex, ey, &qs[..8], &mut out[done..done + 8]) };
                done += 8;
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = use_avx2;
        for i in done..n {
            out[i] = self.sum_one(ex, ey, &poses[i]);
        }
    }

    /// `G` groups of 8 particles (`qs.len() == out.len() == 8 G`), lanes = particles.
    #[allow(clippy::needless_range_loop)] // g indexes five parallel register arrays
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn sum_avx2<const G: usize>(
        &self,
        ex: &[f32],
        ey: &[f32],
        qs: &[CellPose],
        out: &mut [f32],
    ) {
        use std::arch::x86_64::*;
        let load = |g: usize, f: fn(&CellPose) -> f32| {
            let a: [f32; 8] = std::array::from_fn(|l| f(&qs[8 * g + l]));
            // SAFETY: `a` is 8 f32, an unaligned load reads exactly it.
            unsafe { _mm256_loadu_ps(a.as_ptr()) }
        };
        let px: [__m256; G] = std::array::from_fn(|g| load(g, |q| q.px));
        let py: [__m256; G] = std::array::from_fn(|g| load(g, |q| q.py));
        let c: [__m256; G] = std::array::from_fn(|g| load(g, |q| q.c));
        let s: [__m256; G] = std::array::from_fn(|g| load(g, |q| q.s));
        let zero = _mm256_setzero_ps();
        let max_x = _mm256_set1_ps(self.max_ix);
        let max_y = _mm256_set1_ps(self.max_iy);
        let stride = _mm256_set1_epi32(self.stride as i32);
        let base = self.values.as_ptr();
        let mut acc = [_mm256_setzero_ps(); G];
        for (&x, &y) in ex.iter().zip(ey) {
            let bx = _mm256_set1_ps(x);
            let by = _mm256_set1_ps(y);
            for g in 0..G {
                // Same operation order as `lookup`: (p + c*x) - s*y and (p + s*x) + c*y.
                let gx = _mm256_sub_ps(
                    _mm256_add_ps(px[g], _mm256_mul_ps(c[g], bx)),
                    _mm256_mul_ps(s[g], by),
                );
                let gy = _mm256_add_ps(
                    _mm256_add_ps(py[g], _mm256_mul_ps(s[g], bx)),
                    _mm256_mul_ps(c[g], by),
                );
                // max(g, 0) returns 0 for a NaN g, like f32::max.
                let gx = _mm256_min_ps(_mm256_max_ps(gx, zero), max_x);
                let gy = _mm256_min_ps(_mm256_max_ps(gy, zero), max_y);
                let idx = _mm256_add_epi32(
                    _mm256_mullo_epi32(_mm256_cvttps_epi32(gy), stride),
                    _mm256_cvttps_epi32(gx),
                );
                // SAFETY: every index is in [0, values.len()) by the clamp above.
                let v = unsafe { _mm256_i32gather_ps::<4>(base, idx) };
                acc[g] = _mm256_add_ps(acc[g], v);
            }
        }
        for g in 0..G {
            // SAFETY: `out` has 8 G elements.
            unsafe { _mm256_storeu_ps(out.as_mut_ptr().add(8 * g), acc[g]) };
        }
    }
}
