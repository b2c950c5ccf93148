//! The map_server YAML (`nav2_map_server` map_io: image, resolution, origin, negate,
//! occupied_thresh, free_thresh, mode).

use serde::{Deserialize, Serialize};

use crate::error::WorldError;

/// How pixel values become cell values (map_server's `mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum MapMode {
    /// Occupied / free / unknown by the two thresholds (the default).
    #[default]
    Trinary,
    /// Like trinary, but values between the thresholds scale linearly to 0..100.
    Scale,
    /// The pixel value is the cell value (0..100; anything else unknown).
    Raw,
}

/// `negate` appears as 0/1 in real files and sometimes as true/false.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Flag {
    /// `0` / `1`.
    Int(i64),
    /// `false` / `true`.
    Bool(bool),
}

/// A map_server YAML document. Unknown keys are refused.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RosMapYaml {
    /// Image file, relative to the YAML's directory (or absolute).
    pub image: String,
    /// Metres per pixel.
    pub resolution: f64,
    /// Pose of the lower-left pixel's corner: `[x, y, yaw]`.
    pub origin: Vec<f64>,
    /// 1 = white is occupied.
    #[serde(default = "default_negate")]
    pub negate: Flag,
    /// Occupancy probability above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Occupancy probability below which a cell is free.
    pub free_thresh: f64,
    /// Interpretation of pixel values.
    #[serde(default)]
    pub mode: MapMode,
}

fn default_negate() -> Flag {
    Flag::Int(0)
}

impl RosMapYaml {
    /// True for `negate: 1` / `true`.
    pub fn negated(&self) -> bool {
        matches!(self.negate, Flag::Int(1) | Flag::Bool(true))
    }

    /// Checks the numbers; `file` names the YAML in errors.
    pub fn validate(&self, file: &str) -> Result<(), WorldError> {
        let bad = |item: &str, expected: &str, found: String| {
            Err(WorldError::invalid(file, item, expected, found))
        };
        if !(self.resolution.is_finite() && self.resolution > 0.0) {
            return bad(
                "resolution",
                "a cell size > 0 metres",
                self.resolution.to_string(),
            );
        }
        if self.origin.len() != 3 || self.origin.iter().any(|v| !v.is_finite()) {
            return bad(
                "origin",
                "three finite numbers [x, y, yaw]",
                format!("{:?}", self.origin),
            );
        }
        if let Flag::Int(n) = self.negate
            && n != 0
            && n != 1
        {
            return bad("negate", "0 or 1", n.to_string());
        }
        for (item, v) in [
            ("occupied_thresh", self.occupied_thresh),
            ("free_thresh", self.free_thresh),
        ] {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return bad(item, "a probability in [0, 1]", v.to_string());
            }
        }
        if self.free_thresh > self.occupied_thresh {
            return bad(
                "free_thresh",
                "free_thresh <= occupied_thresh",
                format!("{} > {}", self.free_thresh, self.occupied_thresh),
            );
        }
        if self.image.is_empty() {
            return bad("image", "an image file name", "\"\"".into());
        }
        Ok(())
    }
}
