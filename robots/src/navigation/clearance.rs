//! Clearance on an occupancy grid: the distance from each cell to the nearest blocked cell,
//! by the exact Euclidean distance transform of Felzenszwalb & Huttenlocher (2012): the
//! lower envelope of parabolas, one pass along rows then one along columns, O(cells).

use world::OccupancyGrid;

/// Occupancy value at or above which a cell blocks (nav_msgs: 0..100; ROS map_server's
/// trinary maps use 100 for occupied).
pub const OCCUPIED_THRESHOLD: i8 = 50;

/// Whether a cell value blocks the robot: occupied, or unknown (-1) unless `unknown_is_free`.
pub fn blocks(value: i8, unknown_is_free: bool) -> bool {
    if value < 0 {
        !unknown_is_free
    } else {
        value >= OCCUPIED_THRESHOLD
    }
}

/// Squared distances, in cells, from every cell centre to the nearest blocked cell centre
/// (`f64::INFINITY` everywhere when nothing blocks). Row-major like the grid. With
/// `edge_blocks`, the ring of cells just outside the grid counts as blocked too (beyond the
/// map is unknown).
pub fn squared_distance_cells(
    grid: &OccupancyGrid,
    unknown_is_free: bool,
    edge_blocks: bool,
) -> Vec<f64> {
    let pad = usize::from(edge_blocks);
    let (w, h) = (grid.width + 2 * pad, grid.height + 2 * pad);
    let mut d = vec![if edge_blocks { 0.0 } else { f64::INFINITY }; w * h];
    for cy in 0..grid.height {
        for cx in 0..grid.width {
            let v = grid.data[cy * grid.width + cx];
            d[(cy + pad) * w + cx + pad] = if blocks(v, unknown_is_free) {
                0.0
            } else {
                f64::INFINITY
            };
        }
    }
    let mut column = vec![0.0; h];
    let mut out = vec![0.0; w.max(h)];
    for x in 0..w {
        for y in 0..h {
            column[y] = d[y * w + x];
        }
        transform_1d(&column, &mut out[..h]);
        for y in 0..h {
            d[y * w + x] = out[y];
        }
    }
    let mut row = vec![0.0; w];
    for y in 0..h {
        row.copy_from_slice(&d[y * w..(y + 1) * w]);
        transform_1d(&row, &mut out[..w]);
        d[y * w..(y + 1) * w].copy_from_slice(&out[..w]);
    }
    if pad == 0 {
        return d;
    }
    (0..grid.height)
        .flat_map(|cy| (0..grid.width).map(move |cx| (cx, cy)))
        .map(|(cx, cy)| d[(cy + pad) * w + cx + pad])
        .collect()
}

/// 1-D squared distance transform of a sampled function `f` (0 at sites, inf elsewhere, or
/// the previous pass's values): `out[q] = min_p (q - p)^2 + f[p]`.
fn transform_1d(f: &[f64], out: &mut [f64]) {
    let n = f.len();
    // Parabola vertices and the boundaries between them.
    let mut v = vec![0usize; n];
    let mut z = vec![0.0f64; n + 1];
    let mut k = 0usize;
    let first = f.iter().position(|x| x.is_finite());
    let Some(first) = first else {
        out.fill(f64::INFINITY);
        return;
    };
    v[0] = first;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    let intersect = |q: usize, p: usize| {
        ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q - p) as f64)
    };
    for (q, fq) in f.iter().enumerate().skip(first + 1) {
        if !fq.is_finite() {
            continue;
        }
        // z[0] = -inf, so this pops at most down to the first parabola.
        let mut s = intersect(q, v[k]);
        while s <= z[k] {
            k -= 1;
            s = intersect(q, v[k]);
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    let mut k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        let dq = q as f64 - p as f64;
        *o = dq * dq + f[p];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use world::Pose2;
    use world::grid::{FREE, OCCUPIED, UNKNOWN};

    #[test]
    fn matches_brute_force() {
        let mut g = OccupancyGrid::filled(13, 9, 0.1, Pose2::default(), FREE);
        for (x, y) in [(0, 0), (5, 4), (12, 8), (7, 1), (7, 2)] {
            g.set(x, y, OCCUPIED);
        }
        g.set(3, 7, UNKNOWN);
        let d = squared_distance_cells(&g, false, false);
        for y in 0..9usize {
            for x in 0..13usize {
                let brute = (0..9usize)
                    .flat_map(|by| (0..13usize).map(move |bx| (bx, by)))
                    .filter(|&(bx, by)| blocks(g.get(bx, by).unwrap(), false))
                    .map(|(bx, by)| (bx.abs_diff(x).pow(2) + by.abs_diff(y).pow(2)) as f64)
                    .fold(f64::INFINITY, f64::min);
                assert_eq!(d[y * 13 + x], brute, "cell ({x}, {y})");
            }
        }
        let d = squared_distance_cells(&g, true, false);
        // Unknown counted as free: (3, 7) is then nearest to the site (5, 4): 2^2 + 3^2.
        assert_eq!(d[7 * 13 + 3], 13.0);
    }

    #[test]
    fn empty_grid_is_infinitely_clear() {
        let g = OccupancyGrid::filled(4, 3, 0.1, Pose2::default(), FREE);
        assert!(
            squared_distance_cells(&g, false, false)
                .iter()
                .all(|d| d.is_infinite())
        );
        // With the edge blocking, the middle cells are 1 or 2 cells from the outside ring.
        let d = squared_distance_cells(&g, false, true);
        assert_eq!(
            d,
            vec![1.0, 1.0, 1.0, 1.0, 1.0, 4.0, 4.0, 1.0, 1.0, 1.0, 1.0, 1.0]
        );
    }
}
