//! The beam model, Probabilistic Robotics Table 6.1: a four-way mixture of a Gaussian around
//! the ray-cast range, an exponential for unexpected short readings, a point mass at the
//! maximum range and a uniform, each with the book's normalizers. The expected range comes
//! from ray casting on the grid (`grid_raycast::cast`).
//!
//! `test_range_measurement` (Table 8.4) reads the individual components through
//! [`BeamModel::terms`].

use std::sync::Arc;

use crate::core::LocalizerError;
use crate::core::OccupancyGrid;
use crate::core::Pose2;
use crate::core::cast;
use crate::core::{LaserScan, SensorMount};

use super::normal::{normal_cdf, normal_pdf};
use super::prepared_scan::{BeamKind, PreparedScan};
use super::sensor_model::SensorModel;
use crate::core::{check_positive, check_weight};

/// Parameters of the beam model, Nav2 names, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamModelParams {
    /// Weight of the hit Gaussian.
    pub z_hit: f64,
    /// Weight of the short (unexpected object) exponential.
    pub z_short: f64,
    /// Weight of the max-range point mass.
    pub z_max: f64,
    /// Weight of the uniform random reading.
    pub z_rand: f64,
    /// Standard deviation of the hit Gaussian, metres.
    pub sigma_hit: f64,
    /// Rate of the short exponential, 1/metre.
    pub lambda_short: f64,
    /// Number of evenly spaced beams used per scan.
    pub max_beams: usize,
}

impl Default for BeamModelParams {
    fn default() -> Self {
        Self {
            z_hit: 0.5,
            z_short: 0.05,
            z_max: 0.05,
            z_rand: 0.4,
            sigma_hit: 0.2,
            lambda_short: 0.1,
            max_beams: 60,
        }
    }
}

/// Checks a mixture's weights are each in [0, 1] and sum to 1 (within 1e-9), naming them.
pub fn check_mixture_sum(weights: &[(&str, f64)]) -> Result<(), LocalizerError> {
    for (n, w) in weights {
        check_weight(n, *w)?;
    }
    let s: f64 = weights.iter().map(|(_, w)| w).sum();
    if (s - 1.0).abs() > 1e-9 {
        let names: Vec<&str> = weights.iter().map(|(n, _)| *n).collect();
        return Err(LocalizerError::invalid(
            names.join(" + "),
            "a sum of exactly 1",
            s,
        ));
    }
    Ok(())
}

impl BeamModelParams {
    /// Refuses bad values; the four weights must sum to 1.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        check_mixture_sum(&[
            ("z_hit", self.z_hit),
            ("z_short", self.z_short),
            ("z_max", self.z_max),
            ("z_rand", self.z_rand),
        ])?;
        check_positive("sigma_hit", self.sigma_hit)?;
        check_positive("lambda_short", self.lambda_short)?;
        if self.max_beams == 0 {
            return Err(LocalizerError::invalid("max_beams", "at least 1 beam", 0));
        }
        Ok(())
    }
}

/// The four weighted components `z_* p_*(z | z*)` of one reading.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BeamTerms {
    /// `z_hit * p_hit`.
    pub hit: f64,
    /// `z_short * p_short`.
    pub short: f64,
    /// `z_max * p_max`.
    pub max: f64,
    /// `z_rand * p_rand`.
    pub rand: f64,
}

impl BeamTerms {
    /// The mixture density p(z | x, m) of the reading.
    pub fn total(&self) -> f64 {
        self.hit + self.short + self.max + self.rand
    }
}

/// The beam model for one map and one sensor mount.
#[derive(Debug, Clone)]
pub struct BeamModel {
    params: BeamModelParams,
    mount: SensorMount,
    map: Arc<OccupancyGrid>,
}

impl BeamModel {
    /// A beam model casting rays in `map`.
    pub fn new(
        map: Arc<OccupancyGrid>,
        mount: SensorMount,
        params: BeamModelParams,
    ) -> Result<Self, LocalizerError> {
        params.validate()?;
        Ok(Self { params, mount, map })
    }

    /// The parameters.
    pub fn params(&self) -> &BeamModelParams {
        &self.params
    }

    /// The weighted components of reading `z` given expected range `z_star`, for a sensor
    /// with maximum range `z_max_range` (metres). Table 6.1 with its normalizers: the hit
    /// Gaussian truncated to [0, z_max_range], the short exponential truncated to [0, z_star].
    pub fn terms(&self, z: f64, z_star: f64, z_max_range: f64) -> BeamTerms {
        let p = &self.params;
        let mut t = BeamTerms::default();
        if (0.0..=z_max_range).contains(&z) {
            let s = p.sigma_hit;
            let mass = normal_cdf((z_max_range - z_star) / s) - normal_cdf(-z_star / s);
            if mass > 0.0 {
                t.hit = p.z_hit * normal_pdf(z - z_star, s * s) / mass;
            }
        }
        if z >= 0.0 && z <= z_star {
            let norm = 1.0 - (-p.lambda_short * z_star).exp();
            if norm > 0.0 {
                t.short = p.z_short * p.lambda_short * (-p.lambda_short * z).exp() / norm;
            }
        }
        if z >= z_max_range {
            t.max = p.z_max;
        }
        if (0.0..z_max_range).contains(&z) {
            t.rand = p.z_rand / z_max_range;
        }
        t
    }

    /// The expected range along base-frame bearing `bearing` from a robot at `pose`
    /// (`range_max` when nothing is hit).
    pub fn expected_range(&self, scan: &PreparedScan, pose: &Pose2, cos_b: f64, sin_b: f64) -> f64 {
        let (s, c) = pose.theta.sin_cos();
        let sx = pose.x + c * scan.sensor_x - s * scan.sensor_y;
        let sy = pose.y + s * scan.sensor_x + c * scan.sensor_y;
        // Direction theta + bearing without another atan2/sin_cos per beam: rotate (cos_b, sin_b).
        let dx = c * cos_b - s * sin_b;
        let dy = s * cos_b + c * sin_b;
        cast(&self.map, sx, sy, dy.atan2(dx), scan.range_max).unwrap_or(scan.range_max)
    }
}

impl SensorModel for BeamModel {
    fn prepare(&self, scan: &LaserScan) -> PreparedScan {
        PreparedScan::new(scan, &self.mount, self.params.max_beams)
    }

    fn log_likelihood(&self, scan: &PreparedScan, pose: &Pose2) -> f64 {
        let mut sum = 0.0;
        for b in scan.scored_beams() {
            let z_star = self.expected_range(scan, pose, b.cos, b.sin);
            let z = if b.kind == BeamKind::MaxRange {
                scan.range_max
            } else {
                b.range
            };
            sum += self.terms(z, z_star, scan.range_max).total().ln();
        }
        sum
    }

    fn used_beams(&self, scan: &PreparedScan) -> usize {
        scan.scored_beams().count()
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.map.cells())
    }
}
