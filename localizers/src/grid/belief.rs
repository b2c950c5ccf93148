//! The histogram itself: one f32 per pose cell over free space, the list of live (x, y)
//! cells that selective updating iterates, and line 3 of Table 8.1 with the kidnap floor (the
//! initialisations are in `initial.rs`).

use crate::core::LocalizerError;
use crate::core::WeightedPose;
use crate::core::{OdometryControl, Pose2};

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
    pub(super) live: Vec<u8>,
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

    pub(super) fn clear(&mut self, layout: &GridLayout) {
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
