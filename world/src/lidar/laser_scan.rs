//! `LaserScan`: the same fields as `sensor_msgs/LaserScan` (and as `localizers::LaserScan`, so
//! the scenario runner converts field by field).

use serde::{Deserialize, Serialize};

/// One scan. Beam `i` points at `angle_min + i * angle_increment` in the sensor frame
/// (counter-clockwise for an upright sensor). A reading with no return within `range_max` is
/// `+inf`, never a fake number; a return nearer than `range_min` is reported as measured and
/// is for the consumer to discard (as a real driver would leave it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaserScan {
    /// Bearing of the first beam in the sensor frame, radians.
    pub angle_min: f64,
    /// Angle between consecutive beams, radians.
    pub angle_increment: f64,
    /// Minimum valid range, metres.
    pub range_min: f64,
    /// Maximum range, metres.
    pub range_max: f64,
    /// Ranges, metres; `+inf` = no return.
    pub ranges: Vec<f32>,
}

impl LaserScan {
    /// Bearing of beam `i` in the sensor frame, radians.
    pub fn bearing(&self, i: usize) -> f64 {
        self.angle_min + i as f64 * self.angle_increment
    }

    /// The last beam's bearing (`sensor_msgs/LaserScan::angle_max`).
    pub fn angle_max(&self) -> f64 {
        self.bearing(self.ranges.len().saturating_sub(1))
    }

    /// True when reading `i` is a usable return in `[range_min, range_max)`.
    pub fn is_valid_return(&self, i: usize) -> bool {
        let r = self.ranges[i] as f64;
        r.is_finite() && r >= self.range_min && r < self.range_max
    }

    /// JSON with the `sensor_msgs/LaserScan` field names. JSON has no infinity, so a reading
    /// with no return (`+inf`) is written `null` (serde_json's convention for non-finite floats).
    pub fn to_json(&self) -> String {
        let ranges: Vec<String> = self
            .ranges
            .iter()
            .map(|r| {
                if r.is_finite() {
                    format!("{r}")
                } else {
                    "null".into()
                }
            })
            .collect();
        format!(
            "{{\"angle_min\":{},\"angle_increment\":{},\"range_min\":{},\"range_max\":{},\"ranges\":[{}]}}",
            self.angle_min,
            self.angle_increment,
            self.range_min,
            self.range_max,
            ranges.join(",")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::LaserScan;

    #[test]
    fn short_range_null_in_json() {
        let s = LaserScan {
            angle_min: 0.0,
            angle_increment: 0.5,
            range_min: 0.1,
            range_max: 2.0,
            ranges: vec![1.5, f32::INFINITY],
        };
        assert_eq!(
            s.to_json(),
            "{\"angle_min\":0,\"angle_increment\":0.5,\"range_min\":0.1,\"range_max\":2,\"ranges\":[1.5,null]}"
        );
    }
}
