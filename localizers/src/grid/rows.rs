//! Arithmetic on heading rows (the `yaw_bins` contiguous masses of one planar cell), written
//! with independent lanes so the compiler vectorizes them: every pass over the belief is
//! made of these.

/// Sum of a row with eight independent lanes (so it vectorizes), in f32: a heading row has at
/// most a few hundred entries, far from f32's precision limits.
#[inline]
pub(crate) fn row_sum(r: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let mut chunks = r.chunks_exact(8);
    for q in &mut chunks {
        for (a, v) in acc.iter_mut().zip(q) {
            *a += v;
        }
    }
    acc.iter().sum::<f32>() + chunks.remainder().iter().sum::<f32>()
}

/// Dot product of a row with a per-bin table, eight lanes, f32.
#[inline]
pub(crate) fn row_dot(r: &[f32], v: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let mut rc = r.chunks_exact(8);
    let mut vc = v.chunks_exact(8);
    for (q, w) in (&mut rc).zip(&mut vc) {
        for ((a, x), y) in acc.iter_mut().zip(q).zip(w) {
            *a += x * y;
        }
    }
    let tail: f32 = rc
        .remainder()
        .iter()
        .zip(vc.remainder())
        .map(|(x, y)| x * y)
        .sum();
    acc.iter().sum::<f32>() + tail
}

/// `dst[j] += src[j] * w[j]` over a row (auto-vectorized).
#[inline]
pub(crate) fn madd_row(dst: &mut [f32], src: &[f32], w: &[f32]) {
    for ((d, s), w) in dst.iter_mut().zip(src).zip(w) {
        *d += s * w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_agree_with_plain_loops() {
        let r: Vec<f32> = (0..75).map(|i| (i % 11) as f32 * 0.25).collect();
        let v: Vec<f32> = (0..75).map(|i| 1.0 - (i % 5) as f32 * 0.1).collect();
        let plain_sum: f32 = r.iter().sum();
        let plain_dot: f32 = r.iter().zip(&v).map(|(a, b)| a * b).sum();
        assert!((row_sum(&r) - plain_sum).abs() < 1e-4);
        assert!((row_dot(&r, &v) - plain_dot).abs() < 1e-4);
        let mut d = vec![1.0f32; 75];
        madd_row(&mut d, &r, &v);
        for ((d, r), v) in d.iter().zip(&r).zip(&v) {
            assert_eq!(*d, 1.0 + r * v);
        }
    }
}
