//! The likelihood field range-finder model, Probabilistic Robotics Table 6.3, with the
//! distance field computed once per map (exact EDT) and the per-beam term tabulated per cell
//! as f32, so weighting a particle is a transform, a clamp and a lookup per beam.
//!
//! Two aggregations over beams, named as Nav2's `laser_model_type`:
//! - [`Aggregation::Product`] (`likelihood_field_prob`, the default): the proper product of
//!   Table 6.3, `log q = sum_k ln(z_hit * N(d_k; 0, sigma_hit^2) + z_rand / laser_max_range)`,
//!   with the normalized Gaussian as in the book.
//! - [`Aggregation::Nav2Cubed`] (`likelihood_field`, Nav2's default): Nav2's ad-hoc score
//!   `q = 1 + sum_k pz_k^3` with `pz = z_hit * exp(-d^2 / (2 sigma_hit^2)) + z_rand /
//!   laser_max_range` (unnormalized Gaussian, as Nav2 writes it). It is not a likelihood: it
//!   grows with the number of agreeing beams instead of multiplying evidence, so it is far
//!   flatter than the product (a particle explaining half the beams keeps roughly half the
//!   score instead of a vanishing fraction). That flatness makes it forgiving and slow to
//!   converge, and it changes what the surprise detector sees: its level is the score itself
//!   (see [`SensorModel::level`]), whose ratio w_fast / w_slow is still scale-free.
//!   Measured on the synthetic map of `tests/pf_filter.rs` (30 beams, sigma_hit 0.2 m): Nav2's
//!   score tracks with 0.106 m mean error against 0.019 m for the product, and Augmented MCL
//!   with uniform injection re-localized after 0 of 8 kidnaps within 70 updates against 8 of 8.
//!
//! Max-range readings are skipped (Table 6.3 line 3, and Nav2), as are NaN and short readings.
//! A beam end point off the map reads the value for distance `laser_likelihood_max_dist`.
//!
//! The range limits follow Nav2 (see [`RangeLimits`]): the random component is uniform over
//! the *effective* maximum range `min(scan.range_max, laser_max_range)` (the scan's own when
//! `laser_max_range <= 0`), so the per-cell table depends on it. The table for the configured
//! value is built with the model; a scan whose effective maximum differs gets its own table,
//! built once on first sight and kept. Nav2's beam skipping ([`BeamSkipParams`]) runs in
//! [`SensorModel::skip_beams`].

use std::sync::{Arc, Mutex};

use crate::core::DistanceField;
use crate::core::OccupancyGrid;
use crate::core::Pose2;
use crate::core::{LaserScan, SensorMount};
use crate::core::{LocalizerError, check_positive, check_weight};

use super::beam_skip::{BeamSkipOutcome, BeamSkipParams};
use super::lf_kernel::LfTable;
use super::prepared_scan::{PreparedScan, RangeLimits};
use super::sensor_model::SensorModel;

/// How per-beam terms are combined into a scan score.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Aggregation {
    /// The product of per-beam likelihoods (Nav2 `likelihood_field_prob`).
    #[default]
    Product,
    /// Nav2's `1 + sum pz^3` (Nav2 `likelihood_field`).
    Nav2Cubed,
}

/// Parameters of the likelihood field, Nav2 names and units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LikelihoodFieldParams {
    /// Weight of the Gaussian hit component.
    pub z_hit: f64,
    /// Weight of the uniform random component.
    pub z_rand: f64,
    /// Standard deviation of the hit Gaussian, metres.
    pub sigma_hit: f64,
    /// Distances beyond this are clamped to it, metres.
    pub laser_likelihood_max_dist: f64,
    /// Maximum range, metres (Nav2 `laser_max_range`): the effective maximum is
    /// `min(scan.range_max, laser_max_range)`, or the scan's own when <= 0. The random
    /// component is uniform over it.
    pub laser_max_range: f64,
    /// Readings at or below this are unused, metres (Nav2 `laser_min_range`; <= 0: the scan's
    /// own `range_min` only).
    pub laser_min_range: f64,
    /// Number of evenly spaced beams used per scan.
    pub max_beams: usize,
    /// Product (proper) or Nav2's cubed sum.
    pub aggregation: Aggregation,
    /// Nav2's beam skipping (`do_beamskip`); `None` = off.
    pub beam_skip: Option<BeamSkipParams>,
}

impl Default for LikelihoodFieldParams {
    fn default() -> Self {
        Self {
            z_hit: 0.5,
            z_rand: 0.4,
            sigma_hit: 0.2,
            laser_likelihood_max_dist: 2.0,
            laser_max_range: 12.0,
            laser_min_range: -1.0,
            max_beams: 60,
            aggregation: Aggregation::Product,
            beam_skip: None,
        }
    }
}

impl LikelihoodFieldParams {
    /// Refuses out-of-range values, naming the parameter. The product form needs
    /// `z_hit + z_rand <= 1` (the rest is the short/max mass the field does not model; the
    /// spec checks the full four-way sum) and `z_hit + z_rand > 0`.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        check_weight("z_hit", self.z_hit)?;
        check_weight("z_rand", self.z_rand)?;
        check_positive("sigma_hit", self.sigma_hit)?;
        check_positive("laser_likelihood_max_dist", self.laser_likelihood_max_dist)?;
        for (name, v) in [
            ("laser_max_range", self.laser_max_range),
            ("laser_min_range", self.laser_min_range),
        ] {
            if v.is_nan() || v == f64::INFINITY {
                return Err(LocalizerError::invalid(
                    name,
                    "a finite range in metres (<= 0: the scan's own)",
                    v,
                ));
            }
        }
        if let Some(b) = &self.beam_skip {
            b.validate()?;
        }
        if self.max_beams == 0 {
            return Err(LocalizerError::invalid("max_beams", "at least 1 beam", 0));
        }
        let s = self.z_hit + self.z_rand;
        if self.aggregation == Aggregation::Product && !(s > 0.0 && s <= 1.0 + 1e-9) {
            return Err(LocalizerError::invalid(
                "z_hit + z_rand",
                "a sum in (0, 1]",
                s,
            ));
        }
        Ok(())
    }

    /// The per-beam term for an end point at distance `d` (metres) from the nearest obstacle:
    /// `ln(pz)` for the product, `pz^3` for Nav2's aggregation, with the random component
    /// uniform over `laser_max_range`.
    pub fn term(&self, d: f64) -> f64 {
        self.term_for_range(d, self.laser_max_range)
    }

    /// [`LikelihoodFieldParams::term`] with the random component uniform over `range_max`.
    pub fn term_for_range(&self, d: f64, range_max: f64) -> f64 {
        let d = d.min(self.laser_likelihood_max_dist);
        let rand = self.z_rand / range_max;
        let v = self.sigma_hit * self.sigma_hit;
        match self.aggregation {
            Aggregation::Product => {
                let hit = (-0.5 * d * d / v).exp() / (2.0 * std::f64::consts::PI * v).sqrt();
                (self.z_hit * hit + rand).ln()
            }
            Aggregation::Nav2Cubed => {
                let pz = self.z_hit * (-0.5 * d * d / v).exp() + rand;
                pz * pz * pz
            }
        }
    }
}

/// The likelihood field model for one map and one sensor mount.
#[derive(Debug)]
pub struct LikelihoodField {
    params: LikelihoodFieldParams,
    mount: SensorMount,
    field: DistanceField,
    /// The table for the configured `laser_max_range` (unused when that is <= 0).
    table: LfTable,
    /// Tables for other effective maximum ranges, keyed by the range's bits.
    other: Mutex<Vec<(u64, Arc<LfTable>)>>,
    use_simd: bool,
}

impl Clone for LikelihoodField {
    fn clone(&self) -> Self {
        let other = match self.other.lock() {
            Ok(o) => o.clone(),
            Err(poisoned) => poisoned.into_inner().clone(),
        };
        Self {
            params: self.params,
            mount: self.mount,
            field: self.field.clone(),
            table: self.table.clone(),
            other: Mutex::new(other),
            use_simd: self.use_simd,
        }
    }
}

/// The padded per-cell table of `params`' term for the random component over `range_max`.
fn build_table(df: &DistanceField, params: &LikelihoodFieldParams, range_max: f64) -> LfTable {
    let (w, h) = (df.width(), df.height());
    let stride = w + 2;
    let pad = params.term_for_range(params.laser_likelihood_max_dist, range_max) as f32;
    let mut values = vec![pad; stride * (h + 2)];
    let dist = df.distances();
    for iy in 0..h {
        for ix in 0..w {
            values[(iy + 1) * stride + ix + 1] =
                params.term_for_range(dist[iy * w + ix] as f64, range_max) as f32;
        }
    }
    let (ox, oy) = df.origin();
    LfTable {
        values,
        stride,
        max_ix: (w + 1) as f32,
        max_iy: (h + 1) as f32,
        origin_x: ox,
        origin_y: oy,
        inv_res: 1.0 / df.resolution(),
    }
}

impl LikelihoodField {
    /// Precomputes the distance field and the per-cell term table of `map`.
    pub fn new(
        map: &OccupancyGrid,
        mount: SensorMount,
        params: LikelihoodFieldParams,
    ) -> Result<Self, LocalizerError> {
        params.validate()?;
        let field = DistanceField::new(map, params.laser_likelihood_max_dist);
        // With `laser_max_range <= 0` the range comes from the scans; the placeholder table
        // (for 1 m) is never read, since no effective range is <= 0.
        let configured = if params.laser_max_range > 0.0 {
            params.laser_max_range
        } else {
            1.0
        };
        let table = build_table(&field, &params, configured);
        Ok(Self {
            params,
            mount,
            field,
            table,
            other: Mutex::new(Vec::new()),
            use_simd: true,
        })
    }

    fn limits(&self) -> RangeLimits {
        RangeLimits {
            laser_min_range: self.params.laser_min_range,
            laser_max_range: self.params.laser_max_range,
        }
    }

    /// The table for a scan whose effective maximum range is `range_max`: the configured one,
    /// or one built for it (once) and kept.
    fn table_for(&self, range_max: f64) -> TableRef<'_> {
        if range_max == self.params.laser_max_range {
            return TableRef::Own(&self.table);
        }
        let key = range_max.to_bits();
        let mut other = match self.other.lock() {
            Ok(o) => o,
            Err(poisoned) => poisoned.into_inner(),
        };
        if let Some((_, t)) = other.iter().find(|(k, _)| *k == key) {
            return TableRef::Shared(t.clone());
        }
        let t = Arc::new(build_table(&self.field, &self.params, range_max));
        other.push((key, t.clone()));
        TableRef::Shared(t)
    }

    /// The parameters.
    pub fn params(&self) -> &LikelihoodFieldParams {
        &self.params
    }

    /// Turns the explicit AVX2 kernel on or off (results are identical; for benchmarks).
    pub fn set_simd(&mut self, on: bool) {
        self.use_simd = on;
    }

    /// The distance field the table was made from (beam skipping reads it).
    pub fn distance_field(&self) -> &DistanceField {
        &self.field
    }

    fn finish(&self, sum: f32) -> f64 {
        match self.params.aggregation {
            Aggregation::Product => sum as f64,
            Aggregation::Nav2Cubed => (1.0 + sum as f64).ln(),
        }
    }
}

impl SensorModel for LikelihoodField {
    fn prepare(&self, scan: &LaserScan) -> PreparedScan {
        let p = PreparedScan::with_limits(scan, &self.mount, self.params.max_beams, self.limits());
        // Build the table for this effective range now rather than inside a weighting batch.
        let _ = self.table_for(p.range_max);
        p
    }

    /// For [`Aggregation::Nav2Cubed`] this is `ln(1 + sum pz^3)`.
    fn log_likelihood(&self, scan: &PreparedScan, pose: &Pose2) -> f64 {
        let (ex, ey) = scan.endpoints();
        let table = self.table_for(scan.range_max);
        self.finish(table.get().sum_one(ex, ey, pose))
    }

    fn log_likelihood_batch(&self, scan: &PreparedScan, poses: &[Pose2], out: &mut [f64]) {
        let (ex, ey) = scan.endpoints();
        let table = self.table_for(scan.range_max);
        let table = table.get();
        // Chunks of 256 keep the f32 scratch on the stack.
        let mut buf = [0.0f32; 256];
        for (pc, oc) in poses.chunks(256).zip(out.chunks_mut(256)) {
            let b = &mut buf[..pc.len()];
            table.sum_batch(ex, ey, pc, b, self.use_simd);
            for (o, &s) in oc.iter_mut().zip(b.iter()) {
                *o = self.finish(s);
            }
        }
    }

    fn used_beams(&self, scan: &PreparedScan) -> usize {
        scan.endpoint_count()
    }

    fn memory_bytes(&self) -> usize {
        let other: usize = match self.other.lock() {
            Ok(o) => o
                .iter()
                .map(|(_, t)| std::mem::size_of_val(t.values.as_slice()))
                .sum(),
            Err(_) => 0,
        };
        std::mem::size_of_val(self.table.values.as_slice())
            + other
            + std::mem::size_of_val(self.field.distances())
    }

    /// Nav2's beam skipping, when configured (see [`BeamSkipParams`]).
    fn skip_beams(&self, scan: &mut PreparedScan, poses: &[Pose2], converged: bool) -> usize {
        let Some(bs) = &self.params.beam_skip else {
            return 0;
        };
        match bs.decide(scan, poses, &self.field, converged) {
            BeamSkipOutcome::Skip { mask } => {
                let before = scan.rejected_count();
                scan.add_rejected(&mask);
                scan.rejected_count() - before
            }
            BeamSkipOutcome::NotConverged | BeamSkipOutcome::Fallback { .. } => 0,
        }
    }

    fn level(&self, log_likelihood: f64, scan: &PreparedScan) -> f64 {
        let k = self.used_beams(scan);
        if k == 0 {
            return 1.0;
        }
        match self.params.aggregation {
            Aggregation::Product => (log_likelihood / k as f64).exp(),
            // Nav2's score is a sum, not a product: its level is the score itself.
            Aggregation::Nav2Cubed => log_likelihood.exp(),
        }
    }
}

/// A table borrowed from the model or shared from its cache.
enum TableRef<'a> {
    Own(&'a LfTable),
    Shared(Arc<LfTable>),
}

impl TableRef<'_> {
    fn get(&self) -> &LfTable {
        match self {
            TableRef::Own(t) => t,
            TableRef::Shared(t) => t,
        }
    }
}
