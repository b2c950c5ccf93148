//! The `lidar:` block of a scenario file and its one conversion into the world crate's
//! [`world::LidarSpec`]. The format has its own types so that a change in the world crate
//! cannot silently change what a scenario file means or how its configuration is recorded.

use serde::{Deserialize, Serialize};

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
    pub noise: LidarNoiseSpec,
}

/// The measurement noise, each part switchable (the beam model's mixture, Probabilistic
/// Robotics table 6.1: `p_hit` Gaussian around the true range, `p_rand` uniform, `p_max`
/// max-range; `p_short` needs no term because people and robots are physically there).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct LidarNoiseSpec {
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

impl Default for LidarSpec {
    fn default() -> Self {
        LidarSpec {
            beams: default_beams(),
            angle_min: default_angle_min(),
            angle_max: default_angle_max(),
            range_min: default_range_min(),
            range_max: default_range_max(),
            rate_hz: default_rate(),
            noise: LidarNoiseSpec::default(),
        }
    }
}

impl LidarSpec {
    /// The world crate's LiDAR with these values. Every field is named on both sides, so a
    /// field added to either type does not compile until it is mapped here.
    pub fn to_world(&self) -> world::LidarSpec {
        let LidarSpec {
            beams,
            angle_min,
            angle_max,
            range_min,
            range_max,
            rate_hz,
            noise:
                LidarNoiseSpec {
                    sigma_hit,
                    p_rand,
                    p_max,
                },
        } = *self;
        world::LidarSpec {
            beams,
            angle_min,
            angle_max,
            range_min,
            range_max,
            rate_hz,
            noise: world::LidarNoise {
                sigma_hit,
                p_rand,
                p_max,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_format_s_own() {
        let j = serde_json::to_string(&LidarSpec::default()).unwrap();
        assert_eq!(
            j,
            "{\"beams\":360,\"angle_min\":-3.141592653589793,\"angle_max\":3.141592653589793,\
             \"range_min\":0.12,\"range_max\":12.0,\"rate_hz\":10.0,\
             \"noise\":{\"sigma_hit\":0.0,\"p_rand\":0.0,\"p_max\":0.0}}"
        );
        let parsed: LidarSpec = serde_saphyr::from_str("{}").unwrap();
        assert_eq!(parsed, LidarSpec::default());
    }

    #[test]
    fn every_value_reaches_the_world() {
        let s: LidarSpec = serde_saphyr::from_str(
            "{beams: 180, angle_min: -1.5, angle_max: 1.25, range_min: 0.2, range_max: 8.0, \
             rate_hz: 5.0, noise: {sigma_hit: 0.02, p_rand: 0.05, p_max: 0.03}}",
        )
        .unwrap();
        assert_eq!(
            s.to_world(),
            world::LidarSpec {
                beams: 180,
                angle_min: -1.5,
                angle_max: 1.25,
                range_min: 0.2,
                range_max: 8.0,
                rate_hz: 5.0,
                noise: world::LidarNoise {
                    sigma_hit: 0.02,
                    p_rand: 0.05,
                    p_max: 0.03,
                },
            }
        );
    }

    #[test]
    fn unknown_keys_are_refused() {
        assert!(serde_saphyr::from_str::<LidarSpec>("{beam: 3}").is_err());
        assert!(serde_saphyr::from_str::<LidarSpec>("{noise: {sigma: 0.1}}").is_err());
    }
}
