//! The shared part of the particle-filter configs turned into the filter's and the models'
//! own parameters ([`FilterConfig`], [`LikelihoodFieldParams`], [`BeamModelParams`]), for
//! [`super::build`] and [`super::validate`] alike, so the two read a spec the same way.

use crate::models::{BeamModelParams, LikelihoodFieldParams};
use crate::pf::FilterConfig;

use super::model_types::LaserModelType;

/// The shared part of a particle-filter config, as the parts it configures.
pub(super) struct Shared<'a> {
    pub filter: FilterConfig,
    pub model: LaserModelType,
    pub lf: LikelihoodFieldParams,
    pub beam: BeamModelParams,
    pub four: [(&'a str, f64); 4],
}

/// [`Shared`] of a `pf_config!` struct (any of the kinds: they share the field names).
macro_rules! shared_of {
    ($c:expr) => {{
        let c = $c;
        $crate::spec::shared::Shared {
            filter: $crate::pf::FilterConfig {
                max_particles: c.max_particles,
                min_particles: c.min_particles,
                kld: c.kld.then_some($crate::pf::KldParams {
                    pf_err: c.pf_err,
                    pf_z: c.pf_z,
                    bin_xy: c.kld_bin_xy,
                    bin_theta: c.kld_bin_theta,
                    pf_z_kind: c.pf_z_kind,
                }),
                resample_ess_ratio: c.resample_ess_ratio,
                motion: $crate::models::OdometryMotionParams {
                    alpha1: c.alpha1,
                    alpha2: c.alpha2,
                    alpha3: c.alpha3,
                    alpha4: c.alpha4,
                },
                kappa: c.kappa,
                update_min_d: c.update_min_d,
                update_min_a: c.update_min_a,
                range_test: c.chi_rej.map(|chi_rej| $crate::pf::RangeTestParams {
                    chi_rej,
                    sample_size: c.range_test_sample_size,
                }),
                parallel: c.parallel,
                cluster: $crate::pf::ClusterParams {
                    bin_xy: c.cluster_bin_xy,
                    bin_theta: c.cluster_bin_theta,
                },
                resample_interval: c.resample_interval,
                omni_alpha5: (c.robot_model_type == $crate::RobotModelType::Omni)
                    .then_some(c.alpha5),
            },
            model: c.laser_model_type,
            lf: $crate::models::LikelihoodFieldParams {
                z_hit: c.z_hit,
                z_rand: c.z_rand,
                sigma_hit: c.sigma_hit,
                laser_likelihood_max_dist: c.laser_likelihood_max_dist,
                laser_max_range: c.laser_max_range,
                laser_min_range: c.laser_min_range,
                max_beams: c.max_beams,
                beam_skip: c.do_beamskip.then_some($crate::models::BeamSkipParams {
                    beam_skip_distance: c.beam_skip_distance,
                    beam_skip_threshold: c.beam_skip_threshold,
                    beam_skip_error_threshold: c.beam_skip_error_threshold,
                }),
                aggregation: if c.laser_model_type == $crate::LaserModelType::LikelihoodField {
                    $crate::models::Aggregation::Nav2Cubed
                } else {
                    $crate::models::Aggregation::Product
                },
            },
            beam: $crate::models::BeamModelParams {
                z_hit: c.z_hit,
                z_short: c.z_short,
                z_max: c.z_max,
                z_rand: c.z_rand,
                sigma_hit: c.sigma_hit,
                lambda_short: c.lambda_short,
                max_beams: c.max_beams,
            },
            four: [
                ("z_hit", c.z_hit),
                ("z_short", c.z_short),
                ("z_max", c.z_max),
                ("z_rand", c.z_rand),
            ],
        }
    }};
}

pub(super) use shared_of;
