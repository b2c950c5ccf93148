//! The particle-filter kinds' configurations (plain MCL, Augmented MCL, its Nav2 preset,
//! Mixture-MCL) and their defaults, taken from the filter's and the models' own `Default`s so
//! every default value is stated once, beside the code it configures.

use serde::{Deserialize, Serialize};

use crate::mixture::{KdeConfig, MixtureParams};
use crate::models::{BeamModelParams, BeamSkipParams, DEFAULT_ALPHA5, LikelihoodFieldParams};
use crate::pf::{FilterConfig, KldParams, PfZKind, RangeTestParams};
use crate::proposal::FromSensorConfig;

use super::model_types::{InjectorKind, LaserModelType, RobotModelType};
use super::pf_config::pf_config;

pf_config! {
    /// Plain MCL (Table 8.2). Defaults: fixed M = 2000 (no KLD), Nav2's noise and sensor values
    /// except `z_rand` 0.4 so the four weights sum to 1, the proper product likelihood.
    MclConfig {}
}

pf_config! {
    /// Augmented MCL (Table 8.3) with Nav2 AMCL's defaults where Nav2 has them (KLD on,
    /// 500..2000 particles) and recovery *on*: `recovery_alpha_slow` 0.001,
    /// `recovery_alpha_fast` 0.1 (the values ROS AMCL's documentation suggests; Nav2 ships
    /// 0.0 / 0.0, i.e. recovery off), uniform injection.
    AmclConfig, twin
    /// Augmented MCL with Nav2 AMCL's documented defaults (`type: nav2_amcl`, see
    /// `nav2`): the same fields as [`AmclConfig`].
    Nav2AmclConfig {
        /// Long-term gain (Nav2 `recovery_alpha_slow`).
        recovery_alpha_slow: f64,
        /// Short-term gain (Nav2 `recovery_alpha_fast`).
        recovery_alpha_fast: f64,
        /// Where injected particles come from.
        injector: InjectorKind,
        /// The sensor proposal's parameters (used with `injector: from_sensor`).
        from_sensor: FromSensorConfig,
    }
}

pf_config! {
    /// Mixture-MCL (Thrun et al. 2001): the MCL filter with a share `phi` of every update's
    /// mass proposed by the sensor and weighted by a KDE of the predicted belief (`mixture/`).
    /// Defaults: MCL's, fixed M = 2000, phi = 0.05.
    MixtureMclConfig {
        /// Share of each update's mass from the sensor proposal, in [0, 1).
        phi: f64,
        /// Uniform kidnap component of the predicted belief, in [0, 1).
        kidnap_prior: f64,
        /// Bandwidth limits of the predicted-belief KDE.
        kde: KdeConfig,
        /// The sensor proposal's parameters.
        from_sensor: FromSensorConfig,
    }
}

/// `Self { .. }` of a `pf_config!` struct with the shared fields at the filter's and the
/// models' defaults, `kld` as given, and `$field: $v` for the kind's own fields.
macro_rules! shared_defaults {
    ($kld:expr, { $($field:ident : $v:expr,)* }) => {{
        let filter = FilterConfig::default();
        let kld = KldParams::default();
        let lf = LikelihoodFieldParams::default();
        let beam = BeamModelParams::default();
        let skip = BeamSkipParams::default();
        Self {
            max_particles: filter.max_particles,
            min_particles: filter.min_particles,
            kld: $kld,
            pf_err: kld.pf_err,
            pf_z: kld.pf_z,
            pf_z_kind: kld.pf_z_kind,
            kld_bin_xy: kld.bin_xy,
            kld_bin_theta: kld.bin_theta,
            resample_ess_ratio: filter.resample_ess_ratio,
            resample_interval: filter.resample_interval,
            robot_model_type: RobotModelType::default(),
            alpha1: filter.motion.alpha1,
            alpha2: filter.motion.alpha2,
            alpha3: filter.motion.alpha3,
            alpha4: filter.motion.alpha4,
            alpha5: DEFAULT_ALPHA5,
            laser_model_type: LaserModelType::default(),
            z_hit: lf.z_hit,
            z_short: beam.z_short,
            z_max: beam.z_max,
            z_rand: lf.z_rand,
            sigma_hit: lf.sigma_hit,
            lambda_short: beam.lambda_short,
            laser_likelihood_max_dist: lf.laser_likelihood_max_dist,
            laser_max_range: lf.laser_max_range,
            laser_min_range: lf.laser_min_range,
            max_beams: lf.max_beams,
            do_beamskip: lf.beam_skip.is_some(),
            beam_skip_distance: skip.beam_skip_distance,
            beam_skip_threshold: skip.beam_skip_threshold,
            beam_skip_error_threshold: skip.beam_skip_error_threshold,
            kappa: filter.kappa,
            update_min_d: filter.update_min_d,
            update_min_a: filter.update_min_a,
            chi_rej: filter.range_test.map(|r| r.chi_rej),
            range_test_sample_size: RangeTestParams::CHAPTER_SAMPLE_SIZE,
            parallel: filter.parallel,
            cluster_bin_xy: filter.cluster.bin_xy,
            cluster_bin_theta: filter.cluster.bin_theta,
            $($field: $v,)*
        }
    }};
}

impl Default for MclConfig {
    fn default() -> Self {
        shared_defaults!(false, {})
    }
}

impl Default for AmclConfig {
    /// Recovery on with the gains ROS AMCL's documentation suggests (the detector has no
    /// default of its own: Nav2's 0 / 0 is recovery off, see [`Nav2AmclConfig`]).
    fn default() -> Self {
        shared_defaults!(true, {
            recovery_alpha_slow: 0.001,
            recovery_alpha_fast: 0.1,
            injector: InjectorKind::default(),
            from_sensor: FromSensorConfig::default(),
        })
    }
}

impl Default for MixtureMclConfig {
    fn default() -> Self {
        let m = MixtureParams::default();
        shared_defaults!(false, {
            phi: m.phi,
            kidnap_prior: m.kidnap_prior,
            kde: m.kde,
            from_sensor: m.from_sensor,
        })
    }
}

impl AmclConfig {
    /// Nav2's gains 0 / 0 (its defaults): no recovery at all. Only `type: nav2_amcl` means
    /// that; `type: amcl` refuses `recovery_alpha_fast` 0.
    pub(super) fn recovery_off(&self) -> bool {
        self.recovery_alpha_fast == 0.0 && self.recovery_alpha_slow == 0.0
    }
}
