//! The published estimate: the dominant cluster's weighted mean and covariance with its mass,
//! never the mean of a multimodal set (whose mean may sit inside a wall).
//!
//! Clustering is k-means-free and deterministic: particles are binned on a coarse grid
//! (default 0.5 m x 0.5 m x 30 deg, heading bins wrapping around), occupied bins that touch
//! (26-neighbourhood, wrapping in heading) are joined into connected components with a
//! union-find, and the component with the largest total weight wins (ties: the one whose
//! smallest bin key is smallest). Its mean uses the circular mean for the heading and its
//! covariance measures heading deviations wrapped around that mean.

use crate::core::Estimate;
use crate::core::{Pose2, normalize_angle};

/// Bin sizes of the clustering grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClusterParams {
    /// Bin edge in x and y, metres.
    pub bin_xy: f64,
    /// Bin edge in heading, radians (2 pi is divided into `round(2 pi / bin_theta)` bins).
    pub bin_theta: f64,
}

impl Default for ClusterParams {
    fn default() -> Self {
        Self {
            bin_xy: 0.5,
            bin_theta: 30f64.to_radians(),
        }
    }
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// The dominant cluster of the weighted set (weights need not be normalized). `None` for an
/// empty set or zero total weight.
#[allow(clippy::needless_range_loop)] // bins, parents and masses share one index
pub fn dominant_cluster(
    poses: &[Pose2],
    weights: &[f64],
    params: &ClusterParams,
) -> Option<Estimate> {
    let total: f64 = weights.iter().sum();
    if poses.is_empty() || total.is_nan() || total <= 0.0 {
        return None;
    }
    let n_theta =
        ((2.0 * std::f64::consts::PI / params.bin_theta).round() as i64).clamp(1, 1 << 16);
    // Bins packed into one u64 (24 bits x, 24 bits y, 16 bits heading) so sorting and
    // neighbour search work on plain integers; +-2^23 bins of 0.5 m is +-4000 km.
    const OFF: i64 = 1 << 23;
    let pack = |x: i64, y: i64, t: i64| -> u64 {
        (((x + OFF).clamp(0, (1 << 24) - 1) as u64) << 40)
            | (((y + OFF).clamp(0, (1 << 24) - 1) as u64) << 16)
            | (t.rem_euclid(n_theta) as u64)
    };
    let unpack = |k: u64| -> (i64, i64, i64) {
        (
            (k >> 40) as i64 - OFF,
            ((k >> 16) & 0xFF_FFFF) as i64 - OFF,
            (k & 0xFFFF) as i64,
        )
    };
    let key_of = |p: &Pose2| -> u64 {
        let t = ((normalize_angle(p.theta) + std::f64::consts::PI) / (2.0 * std::f64::consts::PI)
            * n_theta as f64)
            .floor() as i64;
        pack(
            (p.x / params.bin_xy).floor() as i64,
            (p.y / params.bin_xy).floor() as i64,
            t,
        )
    };
    let mut order: Vec<(u64, u32)> = poses
        .iter()
        .enumerate()
        .map(|(i, p)| (key_of(p), i as u32))
        .collect();
    order.sort_unstable();
    // Unique bins with their member ranges in `order`.
    let mut bins: Vec<u64> = Vec::new();
    let mut starts: Vec<usize> = Vec::new();
    for (j, (k, _)) in order.iter().enumerate() {
        if bins.last() != Some(k) {
            bins.push(*k);
            starts.push(j);
        }
    }
    starts.push(order.len());
    let mut parent: Vec<usize> = (0..bins.len()).collect();
    for b in 0..bins.len() {
        let (x, y, t) = unpack(bins[b]);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dt in -1..=1 {
                    let nk = pack(x + dx, y + dy, t + dt);
                    // Only look forward: every touching pair is found from its smaller key.
                    if nk <= bins[b] {
                        continue;
                    }
                    if let Ok(o) = bins[b + 1..].binary_search(&nk) {
                        let (ra, rb) = (find(&mut parent, b), find(&mut parent, b + 1 + o));
                        if ra != rb {
                            parent[ra.max(rb)] = ra.min(rb);
                        }
                    }
                }
            }
        }
    }
    let mut mass = vec![0.0f64; bins.len()];
    for b in 0..bins.len() {
        let r = find(&mut parent, b);
        let m: f64 = order[starts[b]..starts[b + 1]]
            .iter()
            .map(|&(_, i)| weights[i as usize])
            .sum();
        mass[r] += m;
    }
    // Roots are the smallest bin index of their component, so the first maximum is the tie-break.
    let mut best = 0usize;
    for r in 0..bins.len() {
        if mass[r] > mass[best] {
            best = r;
        }
    }
    let members: Vec<usize> = (0..bins.len())
        .filter(|&b| find(&mut parent, b) == best)
        .flat_map(|b| {
            order[starts[b]..starts[b + 1]]
                .iter()
                .map(|&(_, i)| i as usize)
        })
        .collect();
    Some(weighted_mean_cov(
        poses,
        weights,
        &members,
        mass[best] / total,
    ))
}

/// Weighted mean (circular in heading) and covariance of `poses[members]`.
pub fn weighted_mean_cov(
    poses: &[Pose2],
    weights: &[f64],
    members: &[usize],
    mass: f64,
) -> Estimate {
    let (mut sw, mut sx, mut sy, mut ss, mut sc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &i in members {
        let w = weights[i];
        let p = &poses[i];
        sw += w;
        sx += w * p.x;
        sy += w * p.y;
        ss += w * p.theta.sin();
        sc += w * p.theta.cos();
    }
    let mean = Pose2::new(sx / sw, sy / sw, ss.atan2(sc));
    let mut cov = [[0.0f64; 3]; 3];
    for &i in members {
        let w = weights[i] / sw;
        let p = &poses[i];
        let d = [
            p.x - mean.x,
            p.y - mean.y,
            normalize_angle(p.theta - mean.theta),
        ];
        for (r, row) in cov.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v += w * d[r] * d[c];
            }
        }
    }
    Estimate {
        pose: mean,
        covariance: cov,
        mass,
    }
}
