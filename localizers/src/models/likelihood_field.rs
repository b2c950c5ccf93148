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

use crate::core::distance_field::DistanceField;
use crate::core::error::LocalizerError;
use crate::core::grid_map::OccupancyGrid;
use crate::core::pose::Pose2;
use crate::core::scan::{LaserScan, SensorMount};

use super::lf_kernel::LfTable;
use super::prepared_scan::PreparedScan;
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
    /// The range the random component is uniform over, metres (Nav2 `laser_max_range`).
    pub laser_max_range: f64,
    /// Number of evenly spaced beams used per scan.
    pub max_beams: usize,
    /// Product (proper) or Nav2's cubed sum.
    pub aggregation: Aggregation,
}

impl Default for LikelihoodFieldParams {
    fn default() -> Self {
        Self {
            z_hit: 0.5,
            z_rand: 0.4,
            sigma_hit: 0.2,
            laser_likelihood_max_dist: 2.0,
            laser_max_range: 12.0,
            max_beams: 60,
            aggregation: Aggregation::Product,
        }
    }
}

pub(crate) fn invalid(name: &str, expected: &str, got: impl ToString) -> LocalizerError {
    LocalizerError::InvalidParameter {
        name: name.into(),
        expected: expected.into(),
        got: got.to_string(),
    }
}

pub(crate) fn check_positive(name: &str, v: f64) -> Result<(), LocalizerError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(name, "a finite value > 0", v))
    }
}

pub(crate) fn check_weight(name: &str, v: f64) -> Result<(), LocalizerError> {
    if v.is_finite() && (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(invalid(name, "a weight in [0, 1]", v))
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
        check_positive("laser_max_range", self.laser_max_range)?;
        if self.max_beams == 0 {
            return Err(invalid("max_beams", "at least 1 beam", 0));
        }
        let s = self.z_hit + self.z_rand;
        if self.aggregation == Aggregation::Product && !(s > 0.0 && s <= 1.0 + 1e-9) {
            return Err(invalid("z_hit + z_rand", "a sum in (0, 1]", s));
        }
        Ok(())
    }

    /// The per-beam term for an end point at distance `d` (metres) from the nearest obstacle:
    /// `ln(pz)` for the product, `pz^3` for Nav2's aggregation.
    pub fn term(&self, d: f64) -> f64 {
        let d = d.min(self.laser_likelihood_max_dist);
        let rand = self.z_rand / self.laser_max_range;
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
#[derive(Debug, Clone)]
pub struct LikelihoodField {
    params: LikelihoodFieldParams,
    mount: SensorMount,
    table: LfTable,
    use_simd: bool,
}

impl LikelihoodField {
    /// Precomputes the distance field and the per-cell term table of `map`.
    pub fn new(
        map: &OccupancyGrid,
        mount: SensorMount,
        params: LikelihoodFieldParams,
    ) -> Result<Self, LocalizerError> {
        params.validate()?;
        let df = DistanceField::new(map, params.laser_likelihood_max_dist);
        let (w, h) = (df.width(), df.height());
        let stride = w + 2;
        let pad = params.term(params.laser_likelihood_max_dist) as f32;
        let mut values = vec![pad; stride * (h + 2)];
        let dist = df.distances();
        for iy in 0..h {
            for ix in 0..w {
                values[(iy + 1) * stride + ix + 1] = params.term(dist[iy * w + ix] as f64) as f32;
            }
        }
        let (ox, oy) = df.origin();
        Ok(Self {
            params,
            mount,
            table: LfTable {
                values,
                stride,
                max_ix: (w + 1) as f32,
                max_iy: (h + 1) as f32,
                origin_x: ox,
                origin_y: oy,
                inv_res: 1.0 / df.resolution(),
            },
            use_simd: true,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &LikelihoodFieldParams {
        &self.params
    }

    /// Turns the explicit AVX2 kernel on or off (results are identical; for benchmarks).
    pub fn set_simd(&mut self, on: bool) {
        self.use_simd = on;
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
        PreparedScan::new(scan, &self.mount, self.params.max_beams)
    }

    /// For [`Aggregation::Nav2Cubed`] this is `ln(1 + sum pz^3)`.
    fn log_likelihood(&self, scan: &PreparedScan, pose: &Pose2) -> f64 {
        let (ex, ey) = scan.endpoints();
        self.finish(self.table.sum_one(ex, ey, pose))
    }

    fn log_likelihood_batch(&self, scan: &PreparedScan, poses: &[Pose2], out: &mut [f64]) {
        let (ex, ey) = scan.endpoints();
        // Chunks of 256 keep the f32 scratch on the stack.
        let mut buf = [0.0f32; 256];
        for (pc, oc) in poses.chunks(256).zip(out.chunks_mut(256)) {
            let b = &mut buf[..pc.len()];
            self.table.sum_batch(ex, ey, pc, b, self.use_simd);
            for (o, &s) in oc.iter_mut().zip(b.iter()) {
                *o = self.finish(s);
            }
        }
    }

    fn used_beams(&self, scan: &PreparedScan) -> usize {
        scan.endpoint_count()
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.table.values.as_slice())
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
