//! The published estimate of a grid belief: the dominant mode, never the mean of a multimodal
//! histogram, and the (x, y) marginal for plots.

use crate::core::Estimate;
use crate::core::{Pose2, normalize_angle};

use super::layout::{GridLayout, NO_CELL};
use super::rows::{row_dot, row_sum};

/// The (x, y) marginal on the dense grid (`layout.width x layout.height`, row-major, bottom
/// row first): the belief summed over heading; cells without state are 0.
pub(crate) fn marginal_xy(layout: &GridLayout, belief: &[f32], active: &[u32]) -> Vec<f32> {
    let t = layout.yaw_bins;
    let mut out = vec![0.0f32; layout.width * layout.height];
    for &c in active {
        let c = c as usize;
        let (ix, iy) = layout.cells[c];
        out[iy as usize * layout.width + ix as usize] = row_sum(&belief[c * t..(c + 1) * t]);
    }
    out
}

/// Cells above this fraction of the largest marginal cell form the basins.
const BASIN: f64 = 0.01;

/// Connected (8-neighbour) components of the dense cells `d` with `keep(d)`, seeded in the
/// order of `seeds`; returns (mass, sorted members) of the heaviest (the first on ties).
fn heaviest_component(
    layout: &GridLayout,
    marginal: &[f32],
    seeds: impl Iterator<Item = usize>,
    keep: impl Fn(usize) -> bool,
) -> Option<(f64, Vec<usize>)> {
    let (w, h) = (layout.width as i64, layout.height as i64);
    let mut seen = vec![false; marginal.len()];
    let mut best: Option<(f64, Vec<usize>)> = None;
    let mut stack = Vec::new();
    for start in seeds {
        if seen[start] || !keep(start) {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        let mut members = Vec::new();
        let mut mass = 0.0f64;
        while let Some(d) = stack.pop() {
            members.push(d);
            mass += marginal[d] as f64;
            let (x, y) = ((d % layout.width) as i64, (d / layout.width) as i64);
            for ny in (y - 1).max(0)..=(y + 1).min(h - 1) {
                for nx in (x - 1).max(0)..=(x + 1).min(w - 1) {
                    let n = (ny * w + nx) as usize;
                    if !seen[n] && keep(n) {
                        seen[n] = true;
                        stack.push(n);
                    }
                }
            }
        }
        if best.as_ref().is_none_or(|(m, _)| mass > *m) {
            members.sort_unstable();
            best = Some((mass, members));
        }
    }
    best
}

/// The dominant mode. Basins are connected (8-neighbour) sets of (x, y) cells whose marginal
/// is above 1 % of the largest; the heaviest basin is the mode and gives the mass. Its core,
/// the heaviest connected set of its cells above `threshold` times the basin's largest cell,
/// gives the pose: the core's mean, circular in heading, so that a long tail does not drag
/// the estimate. The covariance is the basin's about that pose, plus each cell's own extent
/// (edge^2 / 12 per axis), so a belief held in one cell still reports the cell's size.
/// `None` when the belief is empty.
pub(crate) fn dominant_mode(
    layout: &GridLayout,
    belief: &[f32],
    active: &[u32],
    threshold: f64,
) -> Option<Estimate> {
    let marginal = marginal_xy(layout, belief, active);
    let max = marginal.iter().cloned().fold(0.0f32, f32::max) as f64;
    if max <= 0.0 {
        return None;
    }
    let dense = |c: &u32| {
        let (ix, iy) = layout.cells[*c as usize];
        iy as usize * layout.width + ix as usize
    };
    let basin_cut = (BASIN * max) as f32;
    let (basin_mass, basin) =
        heaviest_component(layout, &marginal, active.iter().map(dense), |d| {
            marginal[d] > 0.0 && marginal[d] >= basin_cut
        })?;
    let basin_max = basin.iter().map(|&d| marginal[d]).fold(0.0f32, f32::max);
    let core_cut = (threshold * basin_max as f64) as f32;
    let mut in_basin = vec![false; marginal.len()];
    for &d in &basin {
        in_basin[d] = true;
    }
    let (_, core) = heaviest_component(layout, &marginal, basin.iter().copied(), |d| {
        in_basin[d] && marginal[d] >= core_cut
    })?;

    let t = layout.yaw_bins;
    let cell_of = |d: usize| {
        let c = layout.index[d];
        debug_assert_ne!(c, NO_CELL);
        c as usize
    };
    // Per-bin tables so the per-cell sums are dot products over the heading row.
    let sin: Vec<f32> = (0..t).map(|j| layout.bin_angle(j).sin() as f32).collect();
    let cos: Vec<f32> = (0..t).map(|j| layout.bin_angle(j).cos() as f32).collect();
    let row = |c: usize| &belief[c * t..(c + 1) * t];
    let dot = |r: &[f32], v: &[f32]| row_dot(r, v) as f64;
    let (mut sw, mut sx, mut sy, mut ss, mut sc) = (0.0f64, 0.0, 0.0, 0.0, 0.0);
    for &d in &core {
        let c = cell_of(d);
        let (x, y) = layout.centre(c);
        let m = marginal[d] as f64;
        sw += m;
        sx += m * x;
        sy += m * y;
        ss += dot(row(c), &sin);
        sc += dot(row(c), &cos);
    }
    if sw <= 0.0 {
        return None;
    }
    let mean = Pose2::new(sx / sw, sy / sw, ss.atan2(sc));
    let dth: Vec<f32> = (0..t)
        .map(|j| normalize_angle(layout.bin_angle(j) - mean.theta) as f32)
        .collect();
    let dth2: Vec<f32> = dth.iter().map(|v| v * v).collect();
    let mut cov = [[0.0f64; 3]; 3];
    let mut bw = 0.0f64;
    for &d in &basin {
        let c = cell_of(d);
        let (x, y) = layout.centre(c);
        let m = marginal[d] as f64;
        let (ex, ey) = (x - mean.x, y - mean.y);
        let m_th = dot(row(c), &dth);
        bw += m;
        cov[0][0] += m * ex * ex;
        cov[0][1] += m * ex * ey;
        cov[1][1] += m * ey * ey;
        cov[0][2] += ex * m_th;
        cov[1][2] += ey * m_th;
        cov[2][2] += dot(row(c), &dth2);
    }
    cov[1][0] = cov[0][1];
    cov[2][0] = cov[0][2];
    cov[2][1] = cov[1][2];
    let within = [
        layout.resolution * layout.resolution / 12.0,
        layout.resolution * layout.resolution / 12.0,
        layout.yaw_resolution * layout.yaw_resolution / 12.0,
    ];
    for (a, row) in cov.iter_mut().enumerate() {
        for v in row.iter_mut() {
            *v /= bw;
        }
        row[a] += within[a];
    }
    let total: f64 = marginal.iter().map(|&v| v as f64).sum();
    Some(Estimate {
        pose: mean,
        covariance: cov,
        mass: (basin_mass / total).min(1.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::{CellState, OccupancyGrid};

    fn open_layout() -> GridLayout {
        let map = OccupancyGrid::new(40, 20, 0.1, 0.0, 0.0, vec![CellState::Free; 800]).unwrap();
        GridLayout::new(&map, 0.5, 4).unwrap() // 8 x 4 cells, 4 headings
    }

    #[test]
    fn picks_the_heavier_of_two_separated_modes() {
        let g = open_layout();
        let mut bel = vec![0.0f32; g.pose_count()];
        let a = g.cell_at(0.75, 0.75).unwrap();
        let b = g.cell_at(3.25, 1.25).unwrap();
        let b2 = g.cell_at(3.75, 1.25).unwrap();
        bel[a * 4] = 0.4;
        bel[b * 4 + 1] = 0.3;
        bel[b2 * 4 + 1] = 0.3;
        let mut active: Vec<u32> = vec![a as u32, b as u32, b2 as u32];
        active.sort_unstable();
        let e = dominant_mode(&g, &bel, &active, 0.3).unwrap();
        assert!((e.mass - 0.6).abs() < 1e-6);
        assert!((e.pose.x - 3.5).abs() < 1e-6 && (e.pose.y - 1.25).abs() < 1e-6);
        assert!((e.pose.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        // x spread: two cells 0.5 m apart with equal mass -> 0.0625, plus 0.25 / 12.
        assert!((e.covariance[0][0] - (0.0625 + 0.25 / 12.0)).abs() < 1e-6);
        assert!((e.covariance[1][1] - 0.25 / 12.0).abs() < 1e-9);
        let m = marginal_xy(&g, &bel, &active);
        // A weak neighbour joins the basin (mass, covariance) but not the core (pose).
        let c = g.cell_at(2.75, 1.25).unwrap();
        bel[a * 4] = 0.3;
        bel[c * 4 + 1] = 0.1;
        active.push(c as u32);
        active.sort_unstable();
        let e = dominant_mode(&g, &bel, &active, 0.5).unwrap();
        assert!((e.mass - 0.7).abs() < 1e-6);
        assert!((e.pose.x - 3.5).abs() < 1e-6);
        let var_x = (0.3 * 0.0625 + 0.3 * 0.0625 + 0.1 * 0.5625) / 0.7 + 0.25 / 12.0;
        assert!(
            (e.covariance[0][0] - var_x).abs() < 1e-6,
            "{:?}",
            e.covariance
        );
        assert_eq!(m.len(), 32);
        assert!((m.iter().sum::<f32>() - 1.0).abs() < 1e-6);
    }
}
