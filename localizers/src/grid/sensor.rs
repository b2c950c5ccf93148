//! Line 3 of Table 8.1 as a lookup: the likelihood field (Probabilistic Robotics Table 6.3)
//! evaluated at every live pose cell by gathering precomputed values.
//!
//! Precomputed once per map: the distance field quantized to one byte per map cell, padded
//! by the sensor's reach so no lookup needs a bounds check, and for every (x, y) cell the
//! padded index of the map cell under its centre. Per scan: for each (heading bin, used beam)
//! the flat offset from a cell's centre to its beam endpoint (the endpoint in the cell's frame
//! is the same for every cell of a bin), and a 256-entry table from distance code to
//! likelihood at the effective sigma. A pose cell's likelihood is then `beams` gathers and
//! multiplies; nothing else depends on the cell.
//!
//! Memory (12 x 9 m at 0.05 m, 12 m range): the padded codes are (240 + 2 * 244) x
//! (180 + 2 * 244) bytes = 486 kB, the per-cell bases 4 bytes per (x, y) cell, and the
//! per-scan offsets 4 x bins x beams bytes (2.3 kB at 72 x 8).

use crate::core::DistanceField;
use crate::core::LocalizerError;
use crate::core::OccupancyGrid;
use crate::core::{LaserScan, SensorMount};

use super::config::GridConfig;
use super::layout::GridLayout;

/// Number of distance codes: a byte, 255 = `laser_likelihood_max_dist`.
const CODES: usize = 256;

/// The likelihood-field lookup of one map and pose grid.
#[derive(Debug, Clone)]
pub(crate) struct LikelihoodLookup {
    map_width: usize,
    map_height: usize,
    map_resolution: f64,
    /// Unpadded distance codes, kept to re-pad for a longer-ranged sensor.
    raw_codes: Vec<u8>,
    /// Codes padded by `pad` cells on every side with the far code 255.
    codes: Vec<u8>,
    pad: usize,
    padded_width: usize,
    /// Per (x, y) cell, map cell of its centre in the unpadded map (ix, iy).
    centre_cells: Vec<(u32, u32)>,
    /// Per (x, y) cell, padded flat index of its centre's map cell.
    base: Vec<u32>,
    /// Where a grid centre sits inside its map cell, in map cells (identical for every cell
    /// when the grid resolution is a multiple of the map's; otherwise cell 0's, an error
    /// below one map cell).
    frac: (f64, f64),
    max_dist: f64,
    /// Per scan: `deltas[j * beams + k]`, flat offset of beam k's endpoint for heading bin j.
    deltas: Vec<i32>,
    /// Per scan: likelihood of one beam by distance code, at the effective sigma.
    table: [f32; CODES],
    beams: usize,
    /// The effective sigma of the last prepared scan, metres.
    sigma: f64,
    /// ln of the factor the table's normalization took out of a pose cell's likelihood.
    log_scale: f64,
}

/// What `prepare` made of a scan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PreparedScan {
    /// Beams whose likelihood is multiplied into every cell.
    pub beams: usize,
}

impl LikelihoodLookup {
    /// The lookup for `map` and `layout`: the exact distance field clamped at
    /// `laser_likelihood_max_dist`, quantized to bytes.
    pub fn new(map: &OccupancyGrid, layout: &GridLayout, cfg: &GridConfig) -> Self {
        let max_dist = cfg.laser_likelihood_max_dist;
        let df = DistanceField::new(map, max_dist);
        let raw_codes = df
            .distances()
            .iter()
            .map(|&d| ((d as f64 / max_dist).min(1.0) * 255.0).round() as u8)
            .collect();
        let o = map.origin();
        let res = map.resolution();
        let centre_cells: Vec<(u32, u32)> = (0..layout.xy_count())
            .map(|c| {
                let (x, y) = layout.centre(c);
                let (ix, iy) = map.world_to_cell(x, y);
                (ix as u32, iy as u32)
            })
            .collect();
        let (x0, y0) = layout.centre(0);
        let fx = (x0 - o.x) / res;
        let fy = (y0 - o.y) / res;
        let mut s = Self {
            map_width: map.width(),
            map_height: map.height(),
            map_resolution: res,
            raw_codes,
            codes: Vec::new(),
            pad: 0,
            padded_width: 0,
            centre_cells,
            base: Vec::new(),
            frac: (fx - fx.floor(), fy - fy.floor()),
            max_dist,
            deltas: Vec::new(),
            table: [0.0; CODES],
            beams: 0,
            sigma: cfg.sigma_hit,
            log_scale: 0.0,
        };
        s.repad(2);
        s
    }

    /// Rebuilds the padded codes with `pad` cells of margin.
    fn repad(&mut self, pad: usize) {
        let pw = self.map_width + 2 * pad;
        let ph = self.map_height + 2 * pad;
        let mut codes = vec![255u8; pw * ph];
        for iy in 0..self.map_height {
            let src = &self.raw_codes[iy * self.map_width..(iy + 1) * self.map_width];
            let at = (iy + pad) * pw + pad;
            codes[at..at + self.map_width].copy_from_slice(src);
        }
        self.codes = codes;
        self.pad = pad;
        self.padded_width = pw;
        self.base = self
            .centre_cells
            .iter()
            .map(|&(ix, iy)| ((iy as usize + pad) * pw + ix as usize + pad) as u32)
            .collect();
    }

    /// Heap bytes held by the lookup.
    pub fn memory_bytes(&self) -> usize {
        self.raw_codes.capacity()
            + self.codes.capacity()
            + self.centre_cells.capacity() * 8
            + self.base.capacity() * 4
            + self.deltas.capacity() * 4
            + std::mem::size_of::<[f32; CODES]>()
    }

    /// The effective sigma of the last prepared scan, metres.
    #[cfg(test)]
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// Builds the per-scan offsets and tables. Beams are subsampled as Nav2 does (every
    /// `(n - 1) / (max_beams - 1)`-th); max-range and invalid readings are skipped, as the
    /// likelihood field prescribes (Table 6.3). Refuses a scan whose geometry is not finite.
    pub fn prepare(
        &mut self,
        scan: &LaserScan,
        mount: &SensorMount,
        layout: &GridLayout,
        cfg: &GridConfig,
    ) -> Result<PreparedScan, LocalizerError> {
        check_geometry(scan)?;
        let n = scan.ranges.len();
        let step = if n > 1 {
            ((n - 1) / (cfg.max_beams - 1)).max(1)
        } else {
            1
        };
        let used: Vec<usize> = (0..n)
            .step_by(step)
            .take(cfg.max_beams)
            .filter(|&i| scan.is_valid_return(i))
            .collect();
        self.beams = used.len();
        self.deltas.clear();
        if used.is_empty() {
            return Ok(PreparedScan { beams: 0 });
        }

        // The sensor's reach from a cell centre (a valid return is shorter than range_max), in
        // map cells, plus the centre's fraction and rounding: padded once per sensor.
        let reach = scan.range_max + mount.pose.x.hypot(mount.pose.y);
        let need = (reach / self.map_resolution).ceil() as usize + 2;
        if need > self.pad {
            self.repad(need);
        }

        let res = self.map_resolution;
        let pw = self.padded_width as i64;
        let z_rand = cfg.z_rand / scan.range_max;
        let endpoints: Vec<(f64, f64)> = used
            .iter()
            .map(|&i| {
                let rho = scan.ranges[i] as f64;
                let beta = mount.bearing_in_base(scan.bearing(i));
                (
                    mount.pose.x + rho * beta.cos(),
                    mount.pose.y + rho * beta.sin(),
                )
            })
            .collect();
        for j in 0..layout.yaw_bins {
            let (s, c) = layout.bin_angle(j).sin_cos();
            for &(ex, ey) in &endpoints {
                let ox = (c * ex - s * ey) / res;
                let oy = (s * ex + c * ey) / res;
                let dx = (self.frac.0 + ox).floor() as i64;
                let dy = (self.frac.1 + oy).floor() as i64;
                self.deltas.push((dy * pw + dx) as i32);
            }
        }
        self.fill_table(cfg, z_rand, used.len());
        Ok(PreparedScan { beams: used.len() })
    }

    /// The likelihood per distance code for this scan's `z_rand` density, stored divided by
    /// the largest value (distance 0), so every factor is in (0, 1] and four of them multiply
    /// safely in f32; `log_scale` restores the evidence of `beams` beams.
    fn fill_table(&mut self, cfg: &GridConfig, z_rand: f64, beams: usize) {
        self.sigma = cfg.effective_sigma_hit();
        let denom = 2.0 * self.sigma * self.sigma;
        let top = cfg.z_hit + z_rand;
        for code in 0..CODES {
            let d = code as f64 / 255.0 * self.max_dist;
            self.table[code] = ((cfg.z_hit * (-d * d / denom).exp() + z_rand) / top) as f32;
        }
        self.log_scale = beams as f64 * top.ln();
    }

    /// ln of the constant factor by which [`Self::likelihood`] is scaled down from
    /// p(z | x, m) (it cancels in the normalization; the evidence needs it back).
    pub fn log_scale(&self) -> f64 {
        self.log_scale
    }

    /// The scaled likelihood of beams `deltas` at padded base index `base`: products of four
    /// factors in f32 (each >= the smallest normalized factor, so no underflow), chained in
    /// f64.
    #[inline]
    fn product(&self, base: usize, deltas: &[i32]) -> f64 {
        let codes = &self.codes;
        let at = |d: i32| self.table[codes[(base as isize + d as isize) as usize] as usize];
        let mut p = 1.0f64;
        let mut chunks = deltas.chunks_exact(4);
        for q in &mut chunks {
            p *= (at(q[0]) * at(q[1]) * (at(q[2]) * at(q[3]))) as f64;
        }
        for &d in chunks.remainder() {
            p *= at(d) as f64;
        }
        p
    }

    /// Scaled likelihood (see [`Self::log_scale`]) of the prepared scan for every bin of (x, y)
    /// cell `c`, written to `out[j]`.
    #[inline]
    pub fn cell_likelihoods(&self, c: usize, out: &mut [f64]) {
        let base = self.base[c] as usize;
        let k = self.beams;
        for (o, deltas) in out.iter_mut().zip(self.deltas.chunks_exact(k)) {
            *o = self.product(base, deltas);
        }
    }

    /// Scaled likelihood of one pose cell `(c, j)` of the prepared scan.
    #[inline]
    pub fn likelihood(&self, c: usize, j: usize) -> f64 {
        let k = self.beams;
        self.product(self.base[c] as usize, &self.deltas[j * k..(j + 1) * k])
    }
}

/// Refuses a scan whose geometry (angle_min, angle_increment, range_max) is not finite.
fn check_geometry(scan: &LaserScan) -> Result<(), LocalizerError> {
    let finite = scan.range_max.is_finite()
        && scan.range_max > 0.0
        && scan.angle_min.is_finite()
        && scan.angle_increment.is_finite();
    if finite {
        return Ok(());
    }
    Err(LocalizerError::invalid(
        "scan",
        "finite angle_min, angle_increment and range_max > 0",
        format!(
            "angle_min {}, angle_increment {}, range_max {}",
            scan.angle_min, scan.angle_increment, scan.range_max
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::Pose2;

    /// 6 x 4 m room at 0.05 m with a one-cell wall all round.
    fn room() -> OccupancyGrid {
        OccupancyGrid::walled_room(120, 80, 0.05)
    }

    #[test]
    fn gather_matches_a_direct_likelihood_field() {
        let map = room();
        let cfg = GridConfig::with_resolution(0.15, 5.0);
        let layout = GridLayout::new(&map, cfg.xy_resolution, cfg.yaw_bins()).unwrap();
        let mut lk = LikelihoodLookup::new(&map, &layout, &cfg);
        let mount = SensorMount {
            pose: Pose2::new(0.1, 0.05, 0.0),
            inverted: true,
        };
        let scan = LaserScan {
            angle_min: -1.0,
            angle_increment: 0.5,
            range_min: 0.1,
            range_max: 8.0,
            ranges: vec![1.0, 2.5, f32::INFINITY, 0.7, 3.3],
        };
        let used = lk.prepare(&scan, &mount, &layout, &cfg).unwrap();
        assert_eq!(used.beams, 4); // the no-return beam is skipped
        let df = DistanceField::new(&map, cfg.laser_likelihood_max_dist);
        let c = layout.cell_at(2.0, 1.5).unwrap();
        let (cx, cy) = layout.centre(c);
        let j = 7;
        let th = layout.bin_angle(j);
        let mut expected = 1.0f64;
        for i in [0usize, 1, 3, 4] {
            let base = Pose2::new(cx, cy, th);
            let sp = mount.sensor_pose(&base);
            // Inverted mount: the bearing runs clockwise from the sensor's heading.
            let dir = sp.theta - scan.bearing(i);
            let rho = scan.ranges[i] as f64;
            let (ex, ey) = (sp.x + rho * dir.cos(), sp.y + rho * dir.sin());
            let d = df.distance_at(ex, ey) as f64;
            let sigma = lk.sigma();
            let code_d = (d / 2.0 * 255.0).round() / 255.0 * 2.0;
            expected *= 0.5 * (-code_d * code_d / (2.0 * sigma * sigma)).exp() + 0.5 / 8.0;
        }
        let got = lk.likelihood(c, j) * lk.log_scale().exp();
        assert!((got / expected - 1.0).abs() < 1e-5, "{got} vs {expected}");
        let mut all = vec![0.0; layout.yaw_bins];
        lk.cell_likelihoods(c, &mut all);
        assert_eq!(all[j], lk.likelihood(c, j));
    }

    #[test]
    fn sigma_is_inflated_by_half_the_cell_diameter() {
        let map = room();
        let mut cfg = GridConfig::with_resolution(0.4, 15.0);
        let layout = GridLayout::new(&map, cfg.xy_resolution, cfg.yaw_bins()).unwrap();
        let mut lk = LikelihoodLookup::new(&map, &layout, &cfg);
        let scan = LaserScan {
            angle_min: 0.0,
            angle_increment: 0.1,
            range_min: 0.1,
            range_max: 8.0,
            ranges: vec![2.0, 2.0],
        };
        lk.prepare(&scan, &SensorMount::default(), &layout, &cfg)
            .unwrap();
        // Diameter of a 0.4 m cell: 0.4 sqrt 2; half of it squared: 0.08.
        let want = (0.04f64 + 0.08).sqrt();
        assert!((lk.sigma() - want).abs() < 1e-12);
        cfg.coarsening_correction = false;
        lk.prepare(&scan, &SensorMount::default(), &layout, &cfg)
            .unwrap();
        assert_eq!(lk.sigma(), 0.2);
    }
}
