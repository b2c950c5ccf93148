//! The particle filter's own parameters (those of the sensor model live with the model).

use crate::core::LocalizerError;
use crate::models::OdometryMotionParams;

use super::cluster::ClusterParams;
use super::kld::KldParams;

/// Parameters of `test_range_measurement` as the filter runs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeTestParams {
    /// Reject a beam when p(short | z) exceeds this, in (0, 1].
    pub chi_rej: f64,
    /// Size of the representative sample of predicted particles (48 in the chapter).
    pub sample_size: usize,
}

impl RangeTestParams {
    /// The chapter's size of the representative sample (Table 8.4 is run over 48 particles).
    pub const CHAPTER_SAMPLE_SIZE: usize = 48;
}

/// Filter parameters, Nav2 names where Nav2 has the notion.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterConfig {
    /// Particle count M without KLD; the upper bound with KLD (Nav2 `max_particles`).
    pub max_particles: usize,
    /// Lower bound with KLD (Nav2 `min_particles`); ignored without KLD.
    pub min_particles: usize,
    /// KLD-sampling for an adaptive particle count; `None` keeps M fixed (low-variance comb).
    pub kld: Option<KldParams>,
    /// Selective resampling: resample only when ESS < ratio * N. `None` resamples every update.
    pub resample_ess_ratio: Option<f64>,
    /// Odometry motion noise.
    pub motion: OdometryMotionParams,
    /// Tempering exponent kappa >= 1: weights are p(z | x)^(1/kappa).
    pub kappa: f64,
    /// Minimum translation since the last correction before correcting again, metres
    /// (Nav2 `update_min_d`).
    pub update_min_d: f64,
    /// Minimum rotation since the last correction, radians (Nav2 `update_min_a`).
    pub update_min_a: f64,
    /// Dynamic-environment beam rejection; `None` turns it off.
    pub range_test: Option<RangeTestParams>,
    /// Weight and propagate with rayon (results are bit-identical to single-threaded).
    pub parallel: bool,
    /// Bins of the estimate's clustering.
    pub cluster: ClusterParams,
    /// Resample only every n-th correction (Nav2 `resample_interval`; 1 = every one). Between
    /// resamplings the weights accumulate, as in Nav2's `amcl_node.cpp`.
    pub resample_interval: usize,
    /// `Some(alpha5)` propagates with Nav2's omnidirectional motion model
    /// ([`crate::sample_omni`]); `None` with the differential odometry model.
    pub omni_alpha5: Option<f64>,
}

impl Default for FilterConfig {
    fn default() -> Self {
        Self {
            max_particles: 2000,
            min_particles: 500,
            kld: None,
            resample_ess_ratio: None,
            motion: OdometryMotionParams::default(),
            kappa: 1.0,
            update_min_d: 0.25,
            update_min_a: 0.2,
            range_test: None,
            parallel: true,
            cluster: ClusterParams::default(),
            resample_interval: 1,
            omni_alpha5: None,
        }
    }
}

impl FilterConfig {
    /// Refuses bad values, naming the parameter.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        self.validate_particle_counts()?;
        self.motion.validate()?;
        self.validate_gating()?;
        self.validate_range_test_and_resampling()?;
        self.validate_cluster()
    }

    /// `max_particles`, KLD's bounds and `min_particles`, and the ESS ratio.
    fn validate_particle_counts(&self) -> Result<(), LocalizerError> {
        if self.max_particles == 0 {
            return Err(LocalizerError::invalid(
                "max_particles",
                "at least 1 particle",
                0,
            ));
        }
        if let Some(k) = &self.kld {
            k.validate()?;
            if self.min_particles == 0 {
                return Err(LocalizerError::invalid(
                    "min_particles",
                    "at least 1 particle",
                    0,
                ));
            }
            if self.min_particles > self.max_particles {
                return Err(LocalizerError::invalid(
                    "min_particles",
                    format!("at most max_particles = {}", self.max_particles),
                    self.min_particles,
                ));
            }
        }
        if let Some(r) = self.resample_ess_ratio
            && !(r > 0.0 && r <= 1.0)
        {
            return Err(LocalizerError::invalid(
                "resample_ess_ratio",
                "a ratio in (0, 1]",
                r,
            ));
        }
        Ok(())
    }

    /// The tempering exponent and the update thresholds.
    fn validate_gating(&self) -> Result<(), LocalizerError> {
        if !(self.kappa.is_finite() && self.kappa >= 1.0) {
            return Err(LocalizerError::invalid(
                "kappa",
                "a finite tempering exponent >= 1",
                self.kappa,
            ));
        }
        if !(self.update_min_d.is_finite() && self.update_min_d >= 0.0) {
            return Err(LocalizerError::invalid(
                "update_min_d",
                "a finite distance >= 0 m",
                self.update_min_d,
            ));
        }
        if !(self.update_min_a.is_finite() && self.update_min_a >= 0.0) {
            return Err(LocalizerError::invalid(
                "update_min_a",
                "a finite angle >= 0 rad",
                self.update_min_a,
            ));
        }
        Ok(())
    }

    /// The range test's threshold and sample, the resampling interval and `alpha5`.
    fn validate_range_test_and_resampling(&self) -> Result<(), LocalizerError> {
        if let Some(rt) = &self.range_test {
            if !(rt.chi_rej > 0.0 && rt.chi_rej <= 1.0) {
                return Err(LocalizerError::invalid(
                    "chi_rej",
                    "a threshold in (0, 1]",
                    rt.chi_rej,
                ));
            }
            if rt.sample_size == 0 {
                return Err(LocalizerError::invalid(
                    "range_test_sample_size",
                    "at least 1 particle",
                    0,
                ));
            }
        }
        if self.resample_interval == 0 {
            return Err(LocalizerError::invalid(
                "resample_interval",
                "at least 1 correction",
                0,
            ));
        }
        if let Some(a5) = self.omni_alpha5
            && !(a5.is_finite() && a5 >= 0.0)
        {
            return Err(LocalizerError::invalid("alpha5", "a finite value >= 0", a5));
        }
        Ok(())
    }

    /// The estimate's cluster bins.
    fn validate_cluster(&self) -> Result<(), LocalizerError> {
        let c = &self.cluster;
        if !(c.bin_xy.is_finite() && c.bin_xy > 0.0) {
            return Err(LocalizerError::invalid(
                "cluster_bin_xy",
                "a finite bin size > 0 m",
                c.bin_xy,
            ));
        }
        if !(c.bin_theta.is_finite() && c.bin_theta > 0.0) {
            return Err(LocalizerError::invalid(
                "cluster_bin_theta",
                "a finite bin size > 0 rad",
                c.bin_theta,
            ));
        }
        Ok(())
    }

    /// The number of particles after initialization and the resampler's target (M, or
    /// `max_particles` with KLD).
    pub fn target_count(&self) -> usize {
        self.max_particles
    }
}
