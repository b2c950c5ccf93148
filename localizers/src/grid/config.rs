//! The grid localizer's parameters, with Nav2 AMCL's names where the concept is shared.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::core::{LocalizerError, check_non_negative, check_positive};

/// Configuration of [`super::GridLocalizer`]. Every field has a default (the chapter's fine
/// operating point, 0.15 m x 5 deg, with Nav2's sensor and motion defaults), so a YAML spec
/// only names what it changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GridConfig {
    /// Edge of a planar cell, metres (the chapter's operating points: 0.8, 0.3, 0.15).
    pub xy_resolution: f64,
    /// Width of a heading bin, radians; 2 pi must be an integer multiple of it within 1e-6
    /// rad (45, 15 and 5 degrees are).
    pub yaw_resolution: f64,
    /// Rotation noise from rotation (variance per rad^2 of rotation), Nav2 `alpha1`.
    pub alpha1: f64,
    /// Rotation noise from translation (rad^2 per m^2), Nav2 `alpha2`.
    pub alpha2: f64,
    /// Translation noise from translation (m^2 per m^2), Nav2 `alpha3`.
    pub alpha3: f64,
    /// Translation noise from rotation (m^2 per rad^2), Nav2 `alpha4`.
    pub alpha4: f64,
    /// Delayed motion update: predict (and correct) once the odometry has moved this far,
    /// metres (Nav2 `update_min_d`; 0 predicts on every scan). `None` (the default) is half a
    /// cell but at least 0.2 m: every prediction blurs by half a cell (the coarsening
    /// correction), so a coarse grid must predict less often or drown in its own blur.
    pub update_min_d: Option<f64>,
    /// Delayed motion update: or once it has turned this much, radians (Nav2
    /// `update_min_a`). `None` (the default) is one heading bin but at least 10 degrees.
    pub update_min_a: Option<f64>,
    /// Weight of the hit (Gaussian) component of the likelihood field, Nav2 `z_hit`.
    pub z_hit: f64,
    /// Weight of the uniform random component, divided by the scan's `range_max`, Nav2
    /// `z_rand`.
    pub z_rand: f64,
    /// Standard deviation of the hit component, metres, Nav2 `sigma_hit` (before the
    /// coarsening correction inflates it).
    pub sigma_hit: f64,
    /// Distance at which the distance field is clamped, metres, Nav2
    /// `laser_likelihood_max_dist`.
    pub laser_likelihood_max_dist: f64,
    /// Number of beams used per correction, evenly subsampled as Nav2 does, Nav2 `max_beams`.
    /// Each beam multiplies the correction's cost (|G| x beams lookups when lost).
    pub max_beams: usize,
    /// The chapter's coarsening correction on both sides: motion noise in quadrature with half
    /// the cell (xy and yaw), and `sigma_hit` in quadrature with half the cell diameter seen
    /// by each beam. Off reproduces Table 8.1's centre-to-centre failure (a coarse belief that
    /// freezes).
    pub coarsening_correction: bool,
    /// Half-width of the bounded motion kernel in standard deviations.
    pub kernel_sigmas: f64,
    /// Selective updating: after a correction, a pose cell whose normalized mass is below
    /// `prune_below / N` (N free pose cells, so 1 = the uniform mass) is dropped and costs
    /// nothing until motion or the floor brings mass back.
    pub prune_below: f64,
    /// Probability floor for kidnap recovery: before every correction the belief is mixed with
    /// a uniform belief of this total mass (Thrun's reactivation). 0 disables it, and then a
    /// kidnapped grid cannot recover.
    pub kidnap_floor: f64,
    /// Cost control of the floor: each correction evaluates one in `floor_sweep_stride` of the
    /// dropped (background) cells, rotating, so the floor costs about N / stride lookups per
    /// update on top of the live cells. 1 evaluates every cell every update (the exact floor).
    pub floor_sweep_stride: usize,
    /// The estimate's core: connected (x, y) cells holding at least this fraction of the
    /// largest marginal cell of the dominant basin (cells above 1 % of the largest); the pose
    /// is the core's mean, mass and covariance are the basin's.
    pub mode_threshold: f64,
    /// `lost_signal` is raised when the dominant mode holds less than this mass...
    pub lost_mode_mass: f64,
    /// ... or when its planar standard deviation sqrt(var_x + var_y) exceeds this, metres;
    /// and only with evidence that the scans fit worse than they used to (below). An
    /// ambiguous belief alone is not lost: on a map of similar corridors the mass splits
    /// between look-alike places while every scan still fits.
    pub lost_mode_spread: f64,
    /// Gain of the short-term average of the per-beam evidence (Table 8.3's `w_fast`; the
    /// role of Nav2's `recovery_alpha_fast`, but the grid's recovery is its floor, so this
    /// average only feeds the lost signal), in (0, 1].
    pub surprise_alpha_fast: f64,
    /// Gain of the long-term average (`w_slow`), in [0, `surprise_alpha_fast`].
    pub surprise_alpha_slow: f64,
    /// The evidence the lost signal needs: a shortfall `1 - w_fast / w_slow` above this, in
    /// [0, 1).
    pub lost_evidence_drop: f64,
}

impl Default for GridConfig {
    fn default() -> Self {
        Self {
            xy_resolution: 0.15,
            yaw_resolution: 5f64.to_radians(),
            alpha1: 0.2,
            alpha2: 0.2,
            alpha3: 0.2,
            alpha4: 0.2,
            update_min_d: None,
            update_min_a: None,
            z_hit: 0.5,
            z_rand: 0.5,
            sigma_hit: 0.2,
            laser_likelihood_max_dist: 2.0,
            max_beams: 8,
            coarsening_correction: true,
            kernel_sigmas: 2.5,
            prune_below: 0.01,
            kidnap_floor: 0.01,
            floor_sweep_stride: 8,
            mode_threshold: 0.3,
            lost_mode_mass: 0.5,
            lost_mode_spread: 1.0,
            surprise_alpha_fast: 0.5,
            surprise_alpha_slow: 0.001,
            lost_evidence_drop: 0.2,
        }
    }
}

impl GridConfig {
    /// A configuration at the given planar resolution (metres) and heading bin (degrees), the
    /// rest default.
    pub fn with_resolution(xy_resolution: f64, yaw_resolution_deg: f64) -> Self {
        Self {
            xy_resolution,
            yaw_resolution: yaw_resolution_deg.to_radians(),
            ..Self::default()
        }
    }

    /// The delayed-update distance in use, metres (see `update_min_d`).
    pub fn effective_update_min_d(&self) -> f64 {
        self.update_min_d
            .unwrap_or_else(|| (0.5 * self.xy_resolution).max(0.2))
    }

    /// The delayed-update angle in use, radians (see `update_min_a`).
    pub fn effective_update_min_a(&self) -> f64 {
        self.update_min_a
            .unwrap_or_else(|| self.yaw_resolution.max(10f64.to_radians()))
    }

    /// The likelihood field's sigma in use, metres. With the coarsening correction it is
    /// `sigma_hit` in quadrature with half the planar cell's diameter (its diagonal, edge *
    /// sqrt 2), Thrun's "the variance of a range finder model's main Gaussian cone may be
    /// enlarged by half the diameter of the grid cell": sigma_eff^2 = sigma_hit^2 + (d/2)^2.
    pub fn effective_sigma_hit(&self) -> f64 {
        if self.coarsening_correction {
            let half_diameter_sq = 0.5 * self.xy_resolution * self.xy_resolution;
            (self.sigma_hit * self.sigma_hit + half_diameter_sq).sqrt()
        } else {
            self.sigma_hit
        }
    }

    /// Number of heading bins, 2 pi / `yaw_resolution`.
    pub fn yaw_bins(&self) -> usize {
        (2.0 * PI / self.yaw_resolution).round() as usize
    }

    /// Checks every field; the error names the field and what was expected.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        self.validate_grid_and_models()?;
        self.validate_beams_and_lost_signal()
    }

    /// The cell sizes (headings an integer division of the circle), the motion and beam
    /// mixture parameters and the thresholds, non-negative where they may be 0.
    fn validate_grid_and_models(&self) -> Result<(), LocalizerError> {
        check_positive("xy_resolution", self.xy_resolution)?;
        check_positive("yaw_resolution", self.yaw_resolution)?;
        let bins = 2.0 * PI / self.yaw_resolution;
        if bins.round() < 1.0 || (2.0 * PI / bins.round() - self.yaw_resolution).abs() > 1e-6 {
            return Err(LocalizerError::invalid(
                "yaw_resolution",
                "2 pi / an integer number of bins (e.g. 45, 15 or 5 degrees in radians)",
                self.yaw_resolution,
            ));
        }
        for (n, v) in [
            ("alpha1", self.alpha1),
            ("alpha2", self.alpha2),
            ("alpha3", self.alpha3),
            ("alpha4", self.alpha4),
            ("update_min_d", self.effective_update_min_d()),
            ("update_min_a", self.effective_update_min_a()),
            ("z_hit", self.z_hit),
            ("z_rand", self.z_rand),
            ("prune_below", self.prune_below),
            ("mode_threshold", self.mode_threshold),
        ] {
            check_non_negative(n, v)?;
        }
        if self.z_hit + self.z_rand <= 0.0 || self.z_rand <= 0.0 {
            return Err(LocalizerError::invalid(
                "z_rand",
                "z_rand > 0 (the product of beam likelihoods must never vanish)",
                self.z_rand,
            ));
        }
        Ok(())
    }

    /// The likelihood field's kernel, the beam subsample, the kidnap floor and the lost
    /// signal's mode parameters.
    fn validate_beams_and_lost_signal(&self) -> Result<(), LocalizerError> {
        check_positive("sigma_hit", self.sigma_hit)?;
        check_positive("laser_likelihood_max_dist", self.laser_likelihood_max_dist)?;
        check_positive("kernel_sigmas", self.kernel_sigmas)?;
        if self.max_beams < 2 {
            return Err(LocalizerError::invalid(
                "max_beams",
                "at least 2 beams",
                self.max_beams,
            ));
        }
        if !(self.kidnap_floor.is_finite() && (0.0..1.0).contains(&self.kidnap_floor)) {
            return Err(LocalizerError::invalid(
                "kidnap_floor",
                "a mass in [0, 1)",
                self.kidnap_floor,
            ));
        }
        if self.floor_sweep_stride == 0 {
            return Err(LocalizerError::invalid(
                "floor_sweep_stride",
                "a stride >= 1",
                0,
            ));
        }
        if self.mode_threshold > 1.0 {
            return Err(LocalizerError::invalid(
                "mode_threshold",
                "a fraction in [0, 1]",
                self.mode_threshold,
            ));
        }
        check_positive("lost_mode_spread", self.lost_mode_spread)?;
        if !(self.surprise_alpha_fast > 0.0 && self.surprise_alpha_fast <= 1.0) {
            return Err(LocalizerError::invalid(
                "surprise_alpha_fast",
                "a gain in (0, 1]",
                self.surprise_alpha_fast,
            ));
        }
        if !(self.surprise_alpha_slow >= 0.0
            && self.surprise_alpha_slow <= self.surprise_alpha_fast)
        {
            return Err(LocalizerError::invalid(
                "surprise_alpha_slow",
                format!(
                    "a gain in [0, surprise_alpha_fast = {}]",
                    self.surprise_alpha_fast
                ),
                self.surprise_alpha_slow,
            ));
        }
        if !(self.lost_evidence_drop.is_finite() && (0.0..1.0).contains(&self.lost_evidence_drop)) {
            return Err(LocalizerError::invalid(
                "lost_evidence_drop",
                "a shortfall in [0, 1)",
                self.lost_evidence_drop,
            ));
        }
        if !(self.lost_mode_mass.is_finite() && (0.0..=1.0).contains(&self.lost_mode_mass)) {
            return Err(LocalizerError::invalid(
                "lost_mode_mass",
                "a mass in [0, 1]",
                self.lost_mode_mass,
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn operating_points_have_integer_bins() {
        assert_eq!(GridConfig::with_resolution(0.8, 45.0).yaw_bins(), 8);
        assert_eq!(GridConfig::with_resolution(0.3, 15.0).yaw_bins(), 24);
        assert_eq!(GridConfig::default().yaw_bins(), 72);
        assert!(GridConfig::default().validate().is_ok());
        // Delayed updates default to half a cell / one bin, but at least 0.2 m / 10 deg.
        let coarse = GridConfig::with_resolution(0.8, 45.0);
        assert_eq!(coarse.effective_update_min_d(), 0.4);
        assert!((coarse.effective_update_min_a() - 45f64.to_radians()).abs() < 1e-15);
        let fine = GridConfig::default();
        assert_eq!(fine.effective_update_min_d(), 0.2);
        assert!((fine.effective_update_min_a() - 10f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn refuses_bad_fields_by_name() {
        let bad = GridConfig::with_resolution(0.3, 7.0);
        match bad.validate() {
            Err(LocalizerError::InvalidParameter { name, .. }) => {
                assert_eq!(name, "yaw_resolution")
            }
            other => panic!("expected yaw_resolution error, got {other:?}"),
        }
        let bad = GridConfig {
            kidnap_floor: 1.0,
            ..GridConfig::default()
        };
        assert!(matches!(bad.validate(),
            Err(LocalizerError::InvalidParameter { name, .. }) if name == "kidnap_floor"));
        let bad = GridConfig {
            sigma_hit: f64::NAN,
            ..GridConfig::default()
        };
        assert!(bad.validate().is_err());
    }
}
