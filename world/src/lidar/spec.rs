//! LiDAR configuration: beam layout, range limits, rate and noise.

use serde::{Deserialize, Serialize};

use crate::error::WorldError;

fn default_beams() -> usize {
    360
}
fn default_angle_min() -> f64 {
    -std::f64::consts::PI
}
fn default_angle_max() -> f64 {
    std::f64::consts::PI
}
fn default_range_min() -> f64 {
    0.12
}
fn default_range_max() -> f64 {
    12.0
}
fn default_rate() -> f64 {
    10.0
}

/// A 2D LiDAR. Defaults: 360 beams over 360 degrees, 0.12-12 m, 10 Hz, no noise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LidarSpec {
    /// Number of beams.
    #[serde(default = "default_beams")]
    pub beams: usize,
    /// First bearing, radians (sensor frame).
    #[serde(default = "default_angle_min")]
    pub angle_min: f64,
    /// Last bearing, radians. For a full circle (`angle_max - angle_min = 2 pi`) the beams are
    /// spaced `2 pi / beams` so the last beam does not repeat the first; otherwise the first and
    /// last beams sit exactly at `angle_min` and `angle_max`.
    #[serde(default = "default_angle_max")]
    pub angle_max: f64,
    /// Minimum range, metres.
    #[serde(default = "default_range_min")]
    pub range_min: f64,
    /// Maximum range, metres.
    #[serde(default = "default_range_max")]
    pub range_max: f64,
    /// Scan rate, Hz (the scenario runner takes a scan every `1 / rate_hz` seconds).
    #[serde(default = "default_rate")]
    pub rate_hz: f64,
    /// Noise model; everything off by default.
    #[serde(default)]
    pub noise: LidarNoise,
}

/// The measurement noise, each part switchable (the beam model's mixture, Probabilistic
/// Robotics table 6.1: `p_hit` Gaussian around the true range, `p_rand` uniform, `p_max`
/// max-range; `p_short` needs no term because people and robots are physically there).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct LidarNoise {
    /// Standard deviation of the Gaussian range noise on a true return, metres (0 = off).
    #[serde(default)]
    pub sigma_hit: f64,
    /// Probability that a beam returns a uniformly random range in `[range_min, range_max)`.
    #[serde(default)]
    pub p_rand: f64,
    /// Probability that a beam returns nothing (`+inf`) regardless of what is there.
    #[serde(default)]
    pub p_max: f64,
}

impl LidarNoise {
    /// No noise at all.
    pub fn off() -> Self {
        LidarNoise::default()
    }

    /// A typical low-cost LiDAR: 1 cm Gaussian noise, 1% random readings, 1% dropouts.
    pub fn typical() -> Self {
        LidarNoise {
            sigma_hit: 0.01,
            p_rand: 0.01,
            p_max: 0.01,
        }
    }

    /// True when every part is off.
    pub fn is_off(&self) -> bool {
        self.sigma_hit == 0.0 && self.p_rand == 0.0 && self.p_max == 0.0
    }
}

impl Default for LidarSpec {
    fn default() -> Self {
        LidarSpec {
            beams: default_beams(),
            angle_min: default_angle_min(),
            angle_max: default_angle_max(),
            range_min: default_range_min(),
            range_max: default_range_max(),
            rate_hz: default_rate(),
            noise: LidarNoise::default(),
        }
    }
}

impl LidarSpec {
    /// Angle between beams, radians (see `angle_max`).
    pub fn angle_increment(&self) -> f64 {
        let span = self.angle_max - self.angle_min;
        if (span - std::f64::consts::TAU).abs() < 1e-9 || self.beams < 2 {
            span / self.beams.max(1) as f64
        } else {
            span / (self.beams - 1) as f64
        }
    }

    /// Checks the configuration; `source` names it in errors.
    pub fn validate(&self, source: &str) -> Result<(), WorldError> {
        let bad = |item: &str, expected: &str, found: String| {
            Err(WorldError::invalid(source, item, expected, found))
        };
        if self.beams == 0 {
            return bad("beams", "at least 1 beam", "0".into());
        }
        if !(self.angle_min.is_finite() && self.angle_max.is_finite())
            || self.angle_max <= self.angle_min
        {
            return bad(
                "angle_max",
                "finite angles with angle_max > angle_min",
                format!("{} .. {}", self.angle_min, self.angle_max),
            );
        }
        if self.angle_max - self.angle_min > std::f64::consts::TAU + 1e-9 {
            return bad(
                "angle_max",
                "a field of view of at most 2 pi",
                format!("{}", self.angle_max - self.angle_min),
            );
        }
        if !(self.range_min.is_finite() && self.range_min >= 0.0) {
            return bad(
                "range_min",
                "a finite range >= 0",
                self.range_min.to_string(),
            );
        }
        if !(self.range_max.is_finite() && self.range_max > self.range_min) {
            return bad(
                "range_max",
                "a finite range > range_min",
                self.range_max.to_string(),
            );
        }
        if !(self.rate_hz.is_finite() && self.rate_hz > 0.0) {
            return bad("rate_hz", "a rate > 0", self.rate_hz.to_string());
        }
        let n = &self.noise;
        if !(n.sigma_hit.is_finite() && n.sigma_hit >= 0.0) {
            return bad(
                "noise.sigma_hit",
                "a standard deviation >= 0",
                n.sigma_hit.to_string(),
            );
        }
        for (item, p) in [("noise.p_rand", n.p_rand), ("noise.p_max", n.p_max)] {
            if !(0.0..=1.0).contains(&p) {
                return bad(item, "a probability in [0, 1]", p.to_string());
            }
        }
        if n.p_rand + n.p_max > 1.0 {
            return bad(
                "noise",
                "p_rand + p_max <= 1",
                (n.p_rand + n.p_max).to_string(),
            );
        }
        Ok(())
    }
}
