//! Parameters of the sensor proposal, with defaults for every field and validation that names
//! the offending field.

use serde::{Deserialize, Serialize};

use crate::core::{LocalizerError, check_non_negative, check_positive, check_weight};

/// How the [`FromSensor`](super::from_sensor::FromSensor) proposal samples, scores and keeps
/// candidate poses. All lengths in metres, angles in radians.
///
/// The sweep defaults (`coarse_beams` 12, `band_cells` 1.0, `fine_candidates` 128) were chosen
/// on 200 noisy World scans of the Apartment at random free poses (60 prepared beams, 20 poses
/// asked): the truth was among the proposals for 197 of 200 with both rooms A and C proposed
/// for 18 of 18 scans taken in A; 8 coarse beams gave 192/200 and 16/18, a 1.5-cell band
/// 198/200 at 1.5x the swept cells; 4 refinement iterations matched 6 (197/200, 18/18) at
/// 12% less time, and no refinement lost 2 scans and one A/C pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FromSensorConfig {
    /// Weight of the Gaussian hit component of the scoring likelihood field (Nav2 `z_hit`).
    pub z_hit: f64,
    /// Weight of the uniform component (Nav2 `z_rand`).
    pub z_rand: f64,
    /// Standard deviation of the hit component, m (Nav2 `sigma_hit`).
    pub sigma_hit: f64,
    /// Distance at which the field is clamped, m (Nav2 `laser_likelihood_max_dist`).
    pub laser_likelihood_max_dist: f64,
    /// Beams used to score a candidate, evenly spaced over the valid returns.
    pub max_beams: usize,
    /// Beams used in the coarse sweep of the band (a cheap subset).
    pub coarse_beams: usize,
    /// Beams used to pick a candidate's heading in the fine stage.
    pub heading_beams: usize,
    /// Shortest local range minima used as anchors (more than one survives a person standing
    /// closer than any wall).
    pub anchor_beams: usize,
    /// A neighbour shorter by more than this (m) is an occluding object and does not stop a
    /// beam from being a local minimum of its own surface.
    pub occlusion_jump: f64,
    /// Half-width, in cells, of the band of free cells whose distance to the nearest obstacle
    /// matches the anchor's range.
    pub band_cells: f64,
    /// Headings tried on either side of the anchor-aligned heading.
    pub heading_steps: usize,
    /// Spacing of those headings, rad.
    pub heading_step: f64,
    /// Most band cells swept per anchor per call; a larger band is swept with an even stride
    /// from a random offset, so the work per update is bounded whatever the map.
    pub coarse_budget: usize,
    /// Best coarse candidates passed to the fine stage (heading search and full score).
    pub fine_candidates: usize,
    /// Distinct best candidates polished by a local pattern search before the importance
    /// draw.
    pub refine_top: usize,
    /// Pattern-search iterations per polished candidate.
    pub refine_iterations: usize,
    /// Share of each subset's worst beams left out of a candidate's score (least-trimmed
    /// sum), in [0, 0.5): robustness to people and unmapped objects.
    pub trim_fraction: f64,
    /// Temperature of the importance draw: candidates are kept with probability proportional
    /// to `exp(score / kappa)` (score = summed log-likelihood over `max_beams` beams).
    pub kappa: f64,
    /// Standard deviation of the Gaussian jitter added to each kept pose, m.
    pub jitter_xy: f64,
    /// Standard deviation of the heading jitter, rad.
    pub jitter_theta: f64,
}

impl Default for FromSensorConfig {
    fn default() -> Self {
        Self {
            z_hit: 0.95,
            z_rand: 0.05,
            sigma_hit: 0.2,
            laser_likelihood_max_dist: 2.0,
            max_beams: 60,
            coarse_beams: 12,
            heading_beams: 16,
            anchor_beams: 2,
            occlusion_jump: 0.3,
            band_cells: 1.0,
            heading_steps: 2,
            heading_step: 1.5f64.to_radians(),
            coarse_budget: 8192,
            fine_candidates: 128,
            refine_top: 16,
            refine_iterations: 4,
            trim_fraction: 0.1,
            kappa: 3.0,
            jitter_xy: 0.02,
            jitter_theta: 0.5f64.to_radians(),
        }
    }
}

impl FromSensorConfig {
    /// Refuses parameters outside their valid range, naming the parameter.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        check_weight("z_hit", self.z_hit)?;
        check_weight("z_rand", self.z_rand)?;
        if ((self.z_hit + self.z_rand) - 1.0).abs() > 1e-9 {
            return Err(LocalizerError::invalid(
                "z_hit + z_rand",
                "weights summing to 1",
                self.z_hit + self.z_rand,
            ));
        }
        check_positive("sigma_hit", self.sigma_hit)?;
        check_positive("laser_likelihood_max_dist", self.laser_likelihood_max_dist)?;
        check_positive("band_cells", self.band_cells)?;
        check_positive("occlusion_jump", self.occlusion_jump)?;
        check_non_negative("heading_step", self.heading_step)?;
        check_positive("kappa", self.kappa)?;
        if !(0.0..0.5).contains(&self.trim_fraction) {
            return Err(LocalizerError::invalid(
                "trim_fraction",
                "a share in [0, 0.5)",
                self.trim_fraction,
            ));
        }
        check_non_negative("jitter_xy", self.jitter_xy)?;
        check_non_negative("jitter_theta", self.jitter_theta)?;
        for (name, v) in [
            ("max_beams", self.max_beams),
            ("heading_beams", self.heading_beams),
            ("anchor_beams", self.anchor_beams),
            ("coarse_beams", self.coarse_beams),
            ("coarse_budget", self.coarse_budget),
            ("fine_candidates", self.fine_candidates),
        ] {
            if v == 0 {
                return Err(LocalizerError::invalid(name, "at least 1", v));
            }
        }
        Ok(())
    }
}
