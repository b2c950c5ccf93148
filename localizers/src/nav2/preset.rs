//! `type: nav2_amcl`: Augmented MCL with Nav2 AMCL's documented defaults, as declared in
//! `nav2_amcl/src/amcl_node.cpp` and shipped in `nav2_bringup/params/nav2_params.yaml`.
//!
//! Where they differ from `type: amcl`: recovery off (`recovery_alpha_slow` and
//! `recovery_alpha_fast` 0.0), `z_rand` 0.5 (so the four weights sum to 1.1, as in Nav2),
//! `laser_model_type: likelihood_field` (Nav2's `1 + sum pz^3`), `laser_max_range` 100 m (so
//! the scan's own `range_max` whenever it is shorter), and `pf_z` 0.99 used as Nav2 uses it:
//! as the z-value of the KLD bound itself (`pf_z_kind: z_value`), not as a probability.
//! Everything else (alphas 0.2, 500..2000 particles, `pf_err` 0.05, 60 beams, `sigma_hit`
//! 0.2, `laser_likelihood_max_dist` 2.0, `update_min_d` 0.25 m, `update_min_a` 0.2 rad,
//! beam skipping off with 0.5 / 0.3 / 0.9, `resample_interval` 1, the differential model)
//! is already Nav2's default in both.
//!
//! Known differences that remain: Nav2's KLD limit for a single occupied bin is
//! `max_particles` (ours is `min_particles`), and its likelihood_field_prob Gaussian is not
//! normalized (ours is, which scales every particle's weight alike).

use crate::pf::PfZKind;
use crate::spec::{AmclConfig, InjectorKind, LaserModelType, Nav2AmclConfig};

impl Default for Nav2AmclConfig {
    fn default() -> Self {
        AmclConfig {
            recovery_alpha_slow: 0.0,
            recovery_alpha_fast: 0.0,
            injector: InjectorKind::Uniform,
            z_rand: 0.5,
            laser_model_type: LaserModelType::LikelihoodField,
            laser_max_range: 100.0,
            laser_min_range: -1.0,
            pf_z: 0.99,
            pf_z_kind: PfZKind::ZValue,
            ..AmclConfig::default()
        }
        .into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::RobotModelType;

    #[test]
    fn preset_is_nav2s_documented_defaults() {
        let c = Nav2AmclConfig::default();
        for a in [c.alpha1, c.alpha2, c.alpha3, c.alpha4, c.alpha5] {
            assert_eq!(a, 0.2);
        }
        assert_eq!(
            (c.min_particles, c.max_particles, c.max_beams),
            (500, 2000, 60)
        );
        assert!(c.kld);
        assert_eq!(
            (c.pf_err, c.pf_z, c.pf_z_kind),
            (0.05, 0.99, PfZKind::ZValue)
        );
        assert_eq!((c.recovery_alpha_fast, c.recovery_alpha_slow), (0.0, 0.0));
        assert_eq!(
            (c.z_hit, c.z_short, c.z_max, c.z_rand),
            (0.5, 0.05, 0.05, 0.5)
        );
        assert_eq!((c.sigma_hit, c.lambda_short), (0.2, 0.1));
        assert_eq!(c.laser_model_type, LaserModelType::LikelihoodField);
        assert_eq!((c.laser_max_range, c.laser_min_range), (100.0, -1.0));
        assert_eq!(c.laser_likelihood_max_dist, 2.0);
        assert_eq!((c.update_min_d, c.update_min_a), (0.25, 0.2));
        assert!(!c.do_beamskip);
        assert_eq!(
            (
                c.beam_skip_distance,
                c.beam_skip_threshold,
                c.beam_skip_error_threshold
            ),
            (0.5, 0.3, 0.9)
        );
        assert_eq!(c.resample_interval, 1);
        assert_eq!(c.robot_model_type, RobotModelType::Differential);
        assert_eq!(c.injector, InjectorKind::Uniform);
    }
}
