//! The histogram itself: one f32 per pose cell over free space, the list of live (x, y)
//! cells that selective updating iterates, the two initialisations, and line 3 of Table 8.1
//! with the kidnap floor.

use crate::core::LocalizerError;
use crate::core::WeightedPose;
use crate::core::{OdometryControl, Pose2, normalize_angle};

use super::config::GridConfig;
use super::layout::GridLayout;
use super::motion::{KernelSigmas, Predictor};
use super::sensor::LikelihoodLookup;

/// A histogram belief. Invariant: an (x, y) cell not in `active` has zero mass in every
/// heading bin, and `active` is sorted.
#[derive(Debug, Clone)]
pub(crate) struct Belief {
    /// Mass of pose cell `(c, j)` at `c * yaw_bins + j`; sums to 1 over the live cells.
    pub values: Vec<f32>,
    /// The live (x, y) cells, sorted.
    pub active: Vec<u32>,
    /// Per (x, y) cell: 1 when it is in `active`.
    live: Vec<u8>,
    /// Correction scratch: unnormalized posterior of the live pose cells, in `active` order.
    weights: Vec<f64>,
    /// Correction scratch: background pose cells evaluated by the floor sweep.
    swept: Vec<(u32, f64)>,
    /// Which residue class of background cells the next sweep evaluates.
    sweep_phase: usize,
    /// The previous live list, reused as the next one's storage.
    spare: Vec<u32>,
}

/// What one correction did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CorrectionReport {
    /// sum(prior * likelihood) / sum(prior) over the evaluated cells: the evidence.
    pub evidence: f64,
    /// Background cells the floor brought back to life.
    pub reactivated: usize,
    /// Pose cells holding more than the floor's per-cell mass afterwards.
    pub above_floor: usize,
}

impl Belief {
    /// An empty belief for `layout` (call an initialisation before use).
    pub fn new(layout: &GridLayout) -> Self {
        Self {
            values: vec![0.0; layout.pose_count()],
            active: Vec::new(),
            live: vec![0; layout.xy_count()],
            weights: Vec::with_capacity(layout.pose_count()),
            swept: Vec::new(),
            sweep_phase: 0,
            spare: Vec::new(),
        }
    }

    /// Heap bytes held by the belief and its correction scratch.
    pub fn memory_bytes(&self) -> usize {
        self.values.capacity() * 4
            + self.active.capacity() * 4
            + self.live.capacity()
            + self.weights.capacity() * 8
            + self.swept.capacity() * 16
            + self.spare.capacity() * 4
    }

    fn clear(&mut self, layout: &GridLayout) {
        let t = layout.yaw_bins;
        for &c in &self.active {
            let c = c as usize;
            self.values[c * t..(c + 1) * t].fill(0.0);
            self.live[c] = 0;
        }
        self.active.clear();
        self.sweep_phase = 0;
    }

    /// Line 2 of Table 8.1: moves the belief by control `u` with `predictor`'s bounded
    /// kernel and makes the cells that received mass the live set.
    pub fn predict(
        &mut self,
        predictor: &mut Predictor,
        layout: &GridLayout,
        cfg: &GridConfig,
        u: &OdometryControl,
    ) -> Result<KernelSigmas, LocalizerError> {
        let mut next = std::mem::take(&mut self.spare);
        let result = predictor.predict(layout, cfg, u, &mut self.values, &self.active, &mut next);
        for &c in &self.active {
            self.live[c as usize] = 0;
        }
        for &c in &next {
            self.live[c as usize] = 1;
        }
        self.spare = std::mem::replace(&mut self.active, next);
        result
    }

    /// Global localization: uniform over every free pose cell.
    pub fn set_uniform(&mut self, layout: &GridLayout) {
        self.clear(layout);
        let v = 1.0 / layout.pose_count() as f32;
        self.values.fill(v);
        self.active.extend(0..layout.xy_count() as u32);
        self.live.fill(1);
    }

    /// Position tracking: the Gaussian `mean`, `covariance` (m^2, rad^2) evaluated at the cell
    /// centres within 3.5 sigma, after adding each cell's half extent in quadrature so that a
    /// zero covariance still spreads over the cells around the mean.
    pub fn set_gaussian(
        &mut self,
        layout: &GridLayout,
        mean: &Pose2,
        covariance: &[[f64; 3]; 3],
    ) -> Result<(), LocalizerError> {
        let bad = |why: &str| {
            LocalizerError::invalid(
                "Initialization::Tracking",
                why,
                format!("mean {mean:?}, covariance {covariance:?}"),
            )
        };
        if !mean.is_finite() || covariance.iter().flatten().any(|v| !v.is_finite()) {
            return Err(bad("a finite mean and covariance"));
        }
        let mut s = *covariance;
        let half = [
            0.5 * layout.resolution,
            0.5 * layout.resolution,
            0.5 * layout.yaw_resolution,
        ];
        for (a, h) in half.iter().enumerate() {
            s[a][a] += h * h;
        }
        let inv = invert3(&s).ok_or_else(|| bad("a positive definite covariance"))?;
        let (sx, sy, st) = (s[0][0].sqrt(), s[1][1].sqrt(), s[2][2].sqrt());
        const CUT: f64 = 3.5;
        self.clear(layout);
        let t = layout.yaw_bins;
        let r = layout.resolution;
        let ix0 = ((mean.x - CUT * sx - layout.origin.0) / r).floor() as i64;
        let ix1 = ((mean.x + CUT * sx - layout.origin.0) / r).ceil() as i64;
        let iy0 = ((mean.y - CUT * sy - layout.origin.1) / r).floor() as i64;
        let iy1 = ((mean.y + CUT * sy - layout.origin.1) / r).ceil() as i64;
        let mut total = 0.0f64;
        for iy in iy0..=iy1 {
            for ix in ix0..=ix1 {
                let Some(c) = layout.cell_at_index(ix, iy) else {
                    continue;
                };
                let (x, y) = layout.centre(c);
                let mut any = false;
                for j in 0..t {
                    let e = [
                        x - mean.x,
                        y - mean.y,
                        normalize_angle(layout.bin_angle(j) - mean.theta),
                    ];
                    if e[2].abs() > CUT * st {
                        continue;
                    }
                    let m2: f64 = (0..3)
                        .map(|a| (0..3).map(|b| e[a] * inv[a][b] * e[b]).sum::<f64>())
                        .sum();
                    if m2 <= CUT * CUT {
                        let w = (-0.5 * m2).exp();
                        self.values[c * t + j] = w as f32;
                        total += w;
                        any = true;
                    }
                }
                if any {
                    self.active.push(c as u32);
                    self.live[c] = 1;
                }
            }
        }
        if total <= 0.0 {
            self.clear(layout);
            return Err(bad("a mean with a free grid cell within 3.5 sigma"));
        }
        self.active.sort_unstable();
        for &c in &self.active {
            let c = c as usize;
            for v in &mut self.values[c * t..(c + 1) * t] {
                *v = (*v as f64 / total) as f32;
            }
        }
        Ok(())
    }

    /// Equal mass on the cell of each of `poses` (duplicates add up).
    pub fn set_cells(
        &mut self,
        layout: &GridLayout,
        poses: &[Pose2],
    ) -> Result<(), LocalizerError> {
        let t = layout.yaw_bins;
        let mut slots = Vec::with_capacity(poses.len());
        for p in poses {
            let c = (p.is_finite())
                .then(|| layout.cell_at(p.x, p.y))
                .flatten()
                .ok_or_else(|| {
                    LocalizerError::invalid(
                        "initialize_particles",
                        "poses in free grid cells",
                        format!("{p:?}"),
                    )
                })?;
            slots.push((c, c * t + layout.bin_of(p.theta)));
        }
        if slots.is_empty() {
            return Err(LocalizerError::invalid(
                "initialize_particles",
                "at least one pose",
                "none",
            ));
        }
        self.clear(layout);
        let m = 1.0 / slots.len() as f32;
        for (c, k) in slots {
            self.values[k] += m;
            if self.live[c] == 0 {
                self.live[c] = 1;
                self.active.push(c as u32);
            }
        }
        self.active.sort_unstable();
        Ok(())
    }

    /// Line 3 of Table 8.1 with the kidnap floor: every live pose cell's prior is mixed with
    /// the uniform floor, `(1 - eps) p + eps / N`, multiplied by its looked-up likelihood and
    /// normalized. Background cells (dead, so holding only the floor) are evaluated one in
    /// `floor_sweep_stride` per call, rotating, and come back to life when their posterior
    /// clears `prune_below / N`. Live cells below that threshold die.
    pub fn correct(
        &mut self,
        layout: &GridLayout,
        lookup: &LikelihoodLookup,
        cfg: &GridConfig,
    ) -> Result<CorrectionReport, LocalizerError> {
        let t = layout.yaw_bins;
        let n = layout.pose_count() as f64;
        let eps = cfg.kidnap_floor;
        let floor_cell = eps / n;
        // Sized once (truncating or growing only by the difference), written row by row.
        self.weights.resize(self.active.len() * t, 0.0);
        let (mut z, mut prior_sum) = (0.0f64, 0.0f64);
        let keep_prior = 1.0 - eps;
        for (&c, wrow) in self.active.iter().zip(self.weights.chunks_exact_mut(t)) {
            let c = c as usize;
            lookup.cell_likelihoods(c, wrow);
            let (mut zc, mut pc) = (0.0f64, 0.0f64);
            for (w, &v) in wrow.iter_mut().zip(&self.values[c * t..(c + 1) * t]) {
                let prior = v as f64 * keep_prior + floor_cell;
                *w *= prior;
                zc += *w;
                pc += prior;
            }
            z += zc;
            prior_sum += pc;
        }
        self.swept.clear();
        if eps > 0.0 {
            let stride = cfg.floor_sweep_stride;
            let phase = self.sweep_phase;
            self.sweep_phase = (phase + 1) % stride;
            // The final total only grows, so a swept cell below the cut computed from the live
            // cells alone is certainly pruned: count it, do not keep it.
            let surely_pruned = cfg.prune_below / n * z;
            for c in 0..layout.xy_count() {
                if self.live[c] != 0 {
                    continue;
                }
                let j0 = (phase + stride - (c * t) % stride) % stride;
                for j in (j0..t).step_by(stride) {
                    let w = floor_cell * lookup.likelihood(c, j);
                    if w >= surely_pruned {
                        self.swept.push(((c * t + j) as u32, w));
                    }
                    z += w;
                    prior_sum += floor_cell;
                }
            }
        }
        if !(z > 0.0 && z.is_finite()) {
            return Err(LocalizerError::Diverged(format!(
                "grid correction: total posterior mass {z}"
            )));
        }
        let keep = cfg.prune_below / n * z;
        let kept = kept_sum(&self.weights, keep)
            + self
                .swept
                .iter()
                .map(|&(_, w)| w)
                .filter(|&w| w >= keep)
                .sum::<f64>();
        if kept <= 0.0 || kept.is_nan() {
            return Err(LocalizerError::Diverged(
                "grid correction: every cell fell below prune_below".into(),
            ));
        }
        let above = floor_cell;
        let mut above_floor = 0usize;
        let mut next_active = Vec::with_capacity(self.active.len());
        let inv_kept = 1.0 / kept;
        for (&c, wrow) in self.active.iter().zip(self.weights.chunks_exact(t)) {
            let cu = c as usize;
            let mut any = false;
            for (v, &w) in self.values[cu * t..(cu + 1) * t].iter_mut().zip(wrow) {
                *v = if w >= keep {
                    (w * inv_kept) as f32
                } else {
                    0.0
                };
                any |= *v > 0.0;
                above_floor += (*v as f64 > above) as usize;
            }
            if any {
                next_active.push(c);
            } else {
                self.live[cu] = 0;
            }
        }
        let mut reactivated = 0;
        for &(k, w) in &self.swept {
            if w < keep {
                continue;
            }
            let v = (w * inv_kept) as f32;
            self.values[k as usize] = v;
            above_floor += (v as f64 > above) as usize;
            reactivated += 1;
            let c = k as usize / t;
            if self.live[c] == 0 {
                self.live[c] = 1;
                next_active.push(c as u32);
            }
        }
        next_active.sort_unstable();
        self.active = next_active;
        Ok(CorrectionReport {
            evidence: z / prior_sum * lookup.log_scale().exp(),
            reactivated,
            above_floor,
        })
    }

    /// Live pose cells with mass, as weighted cell-centre poses.
    pub fn particles(&self, layout: &GridLayout) -> Vec<WeightedPose> {
        let t = layout.yaw_bins;
        let mut out = Vec::new();
        for &c in &self.active {
            let c = c as usize;
            let (x, y) = layout.centre(c);
            for j in 0..t {
                let m = self.values[c * t + j];
                if m > 0.0 {
                    out.push(WeightedPose {
                        pose: Pose2::new(x, y, layout.bin_angle(j)),
                        weight: m as f64,
                    });
                }
            }
        }
        out
    }

    /// Pose cells with mass above `floor`.
    pub fn count_above(&self, layout: &GridLayout, floor: f64) -> usize {
        let t = layout.yaw_bins;
        self.active
            .iter()
            .map(|&c| {
                let c = c as usize;
                self.values[c * t..(c + 1) * t]
                    .iter()
                    .filter(|&&v| v as f64 > floor)
                    .count()
            })
            .sum()
    }
}

/// Sum of the weights at or above `keep`, four lanes so the adds overlap.
fn kept_sum(weights: &[f64], keep: f64) -> f64 {
    let mut acc = [0.0f64; 4];
    let mut chunks = weights.chunks_exact(4);
    for q in &mut chunks {
        for (a, &w) in acc.iter_mut().zip(q) {
            *a += if w >= keep { w } else { 0.0 };
        }
    }
    let tail: f64 = chunks.remainder().iter().filter(|&&w| w >= keep).sum();
    acc.iter().sum::<f64>() + tail
}

/// Inverse of a symmetric positive definite 3x3 matrix, `None` when it is not.
fn invert3(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    let c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    let c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    let det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    // Sylvester's criterion: all leading principal minors positive.
    let minor2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if !(det > 0.0 && det.is_finite() && m[0][0] > 0.0 && minor2 > 0.0) {
        return None;
    }
    let inv = [
        [
            c00 / det,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det,
        ],
        [
            c01 / det,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det,
        ],
        [
            c02 / det,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det,
        ],
    ];
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_a_correlated_covariance() {
        let m = [[2.0, 0.5, 0.1], [0.5, 1.0, 0.2], [0.1, 0.2, 0.5]];
        let inv = invert3(&m).unwrap();
        for (a, row) in m.iter().enumerate() {
            for (b, want) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]][a]
                .iter()
                .enumerate()
            {
                let v: f64 = (0..3).map(|k| row[k] * inv[k][b]).sum();
                assert!((v - want).abs() < 1e-12);
            }
        }
        assert!(invert3(&[[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]).is_none());
    }
}
