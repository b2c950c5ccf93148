//! Nav2 AMCL's beam skipping (`do_beamskip`), as `likelihood_field_model_prob.cpp` in
//! `nav2_amcl/src/sensors/laser/` does it: once the filter has converged, a beam whose end
//! point lies within `beam_skip_distance` of an obstacle for no more than a share
//! `beam_skip_threshold` of the particles is left out for *every* particle. Most particles
//! cannot explain such a beam, so it probably hit something the map does not have (a person),
//! and leaving it out keeps it from pulling weight away from the right particles.
//!
//! Two safeguards, both Nav2's:
//! - skipping only runs while the filter is converged ([`nav2_converged`], Nav2's
//!   `pf_update_converged` in `nav2_amcl/src/pf/pf.c`: every particle within 0.5 m of the
//!   unweighted mean in x and in y), because a spread filter has no majority to trust;
//! - when at least a share `beam_skip_error_threshold` of the beams would be skipped, the
//!   filter has probably converged to a wrong pose, and every beam is used instead.
//!
//! As in Nav2, a selected beam that is not a return (max range, NaN, too short) has no
//! particle agreeing with it and counts as skipped in that share; an end point off the map
//! agrees with nothing.

use crate::core::DistanceField;
use crate::core::LocalizerError;
use crate::core::Pose2;

use super::prepared_scan::{BeamKind, PreparedScan};

/// Nav2's convergence radius (`dist_threshold` in `pf.c`), metres.
pub const NAV2_CONVERGED_DISTANCE: f64 = 0.5;

/// Beam skipping's parameters, Nav2 names and defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSkipParams {
    /// An end point closer than this to an obstacle agrees with the map, metres (0.5).
    pub beam_skip_distance: f64,
    /// Keep a beam when more than this share of the particles agree with it (0.3).
    pub beam_skip_threshold: f64,
    /// Use every beam when at least this share would be skipped (0.9).
    pub beam_skip_error_threshold: f64,
}

impl Default for BeamSkipParams {
    fn default() -> Self {
        Self {
            beam_skip_distance: 0.5,
            beam_skip_threshold: 0.3,
            beam_skip_error_threshold: 0.9,
        }
    }
}

/// What beam skipping decided for one scan.
#[derive(Debug, Clone, PartialEq)]
pub enum BeamSkipOutcome {
    /// Not converged: nothing was tested.
    NotConverged,
    /// Too many beams disagreed with the map: every beam is used.
    Fallback {
        /// How many of the selected beams would have been skipped.
        would_skip: usize,
    },
    /// `mask[i]` is true for the skipped `scan.beams[i]`.
    Skip {
        /// One entry per selected beam.
        mask: Vec<bool>,
    },
}

impl BeamSkipParams {
    /// Refuses values outside their ranges, naming the Nav2 parameter.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        if !(self.beam_skip_distance.is_finite() && self.beam_skip_distance > 0.0) {
            return Err(LocalizerError::invalid(
                "beam_skip_distance",
                "a finite distance > 0 m",
                self.beam_skip_distance,
            ));
        }
        if !(0.0..=1.0).contains(&self.beam_skip_threshold) {
            return Err(LocalizerError::invalid(
                "beam_skip_threshold",
                "a share in [0, 1]",
                self.beam_skip_threshold,
            ));
        }
        if !(0.0..=1.0).contains(&self.beam_skip_error_threshold) {
            return Err(LocalizerError::invalid(
                "beam_skip_error_threshold",
                "a share in [0, 1]",
                self.beam_skip_error_threshold,
            ));
        }
        Ok(())
    }

    /// Counts, for every selected beam of `scan`, the particles in `poses` whose end point for
    /// it lies on the map within `beam_skip_distance` of an obstacle, and decides.
    pub fn decide(
        &self,
        scan: &PreparedScan,
        poses: &[Pose2],
        field: &DistanceField,
        converged: bool,
    ) -> BeamSkipOutcome {
        if !converged || poses.is_empty() || scan.beams.is_empty() {
            return BeamSkipOutcome::NotConverged;
        }
        let mut agree = vec![0usize; scan.beams.len()];
        for p in poses {
            let (s, c) = p.theta.sin_cos();
            for (k, b) in scan.beams.iter().enumerate() {
                if b.kind != BeamKind::Return {
                    continue;
                }
                // The end point in the base frame, then in the map frame.
                let ex = scan.sensor_x + b.range * b.cos;
                let ey = scan.sensor_y + b.range * b.sin;
                let wx = p.x + c * ex - s * ey;
                let wy = p.y + s * ex + c * ey;
                if let Some(d) = field.distance_on_map(wx, wy)
                    && (d as f64) < self.beam_skip_distance
                {
                    agree[k] += 1;
                }
            }
        }
        let n = poses.len() as f64;
        let mask: Vec<bool> = agree
            .iter()
            .map(|&a| a as f64 / n <= self.beam_skip_threshold)
            .collect();
        let would_skip = mask.iter().filter(|&&m| m).count();
        if would_skip as f64 >= scan.beams.len() as f64 * self.beam_skip_error_threshold {
            BeamSkipOutcome::Fallback { would_skip }
        } else {
            BeamSkipOutcome::Skip { mask }
        }
    }
}

/// Nav2's convergence test (`pf_update_converged`): every particle within
/// `NAV2_CONVERGED_DISTANCE` of the set's unweighted mean, in x and in y separately (the
/// heading is not read). False for an empty set.
pub fn nav2_converged(poses: &[Pose2]) -> bool {
    if poses.is_empty() {
        return false;
    }
    let n = poses.len() as f64;
    let mx = poses.iter().map(|p| p.x).sum::<f64>() / n;
    let my = poses.iter().map(|p| p.y).sum::<f64>() / n;
    poses.iter().all(|p| {
        (p.x - mx).abs() <= NAV2_CONVERGED_DISTANCE && (p.y - my).abs() <= NAV2_CONVERGED_DISTANCE
    })
}
