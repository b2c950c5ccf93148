//! `pf_config!`: the fields every particle-filter kind shares (Nav2 AMCL's names and
//! defaults), declared once for [`super::MclConfig`], [`super::AmclConfig`],
//! [`super::Nav2AmclConfig`] and [`super::MixtureMclConfig`], which add their own.

/// Declares a config struct with the particle filter's shared fields plus `$extra`; with
/// `twin`, also a second struct with the same fields (other defaults) and conversions both
/// ways.
macro_rules! pf_config {
    ($(#[$meta:meta])* $name:ident, twin $(#[$tmeta:meta])* $twin:ident
        { $($(#[$fm:meta])* $field:ident : $ty:ty,)* }) => {
        pf_config! { $(#[$meta])* $name { $($(#[$fm])* $field: $ty,)* } }
        pf_config! { $(#[$tmeta])* $twin { $($(#[$fm])* $field: $ty,)* } }
        pf_config!(@convert $name, $twin, $($field)*);
        pf_config!(@convert $twin, $name, $($field)*);
    };
    (@convert $from:ident, $to:ident, $($field:ident)*) => {
        impl From<$from> for $to {
            fn from(c: $from) -> Self {
                Self {
                    max_particles: c.max_particles,
                    min_particles: c.min_particles,
                    kld: c.kld,
                    pf_err: c.pf_err,
                    pf_z: c.pf_z,
                    pf_z_kind: c.pf_z_kind,
                    kld_bin_xy: c.kld_bin_xy,
                    kld_bin_theta: c.kld_bin_theta,
                    resample_ess_ratio: c.resample_ess_ratio,
                    resample_interval: c.resample_interval,
                    robot_model_type: c.robot_model_type,
                    alpha1: c.alpha1,
                    alpha2: c.alpha2,
                    alpha3: c.alpha3,
                    alpha4: c.alpha4,
                    alpha5: c.alpha5,
                    laser_model_type: c.laser_model_type,
                    z_hit: c.z_hit,
                    z_short: c.z_short,
                    z_max: c.z_max,
                    z_rand: c.z_rand,
                    sigma_hit: c.sigma_hit,
                    lambda_short: c.lambda_short,
                    laser_likelihood_max_dist: c.laser_likelihood_max_dist,
                    laser_max_range: c.laser_max_range,
                    laser_min_range: c.laser_min_range,
                    max_beams: c.max_beams,
                    do_beamskip: c.do_beamskip,
                    beam_skip_distance: c.beam_skip_distance,
                    beam_skip_threshold: c.beam_skip_threshold,
                    beam_skip_error_threshold: c.beam_skip_error_threshold,
                    kappa: c.kappa,
                    update_min_d: c.update_min_d,
                    update_min_a: c.update_min_a,
                    chi_rej: c.chi_rej,
                    range_test_sample_size: c.range_test_sample_size,
                    parallel: c.parallel,
                    cluster_bin_xy: c.cluster_bin_xy,
                    cluster_bin_theta: c.cluster_bin_theta,
                    $($field: c.$field,)*
                }
            }
        }
    };
    ($(#[$meta:meta])* $name:ident { $($(#[$fm:meta])* $field:ident : $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[serde(default, deny_unknown_fields)]
        pub struct $name {
            /// Particle count M, or the upper bound with KLD (Nav2 `max_particles`).
            pub max_particles: usize,
            /// Lower bound with KLD (Nav2 `min_particles`).
            pub min_particles: usize,
            /// KLD-sampling on (adaptive particle count, Fox 2003).
            pub kld: bool,
            /// KLD bound on the KL divergence (Nav2 `pf_err`).
            pub pf_err: f64,
            /// KLD confidence (Nav2 `pf_z`): a probability 1 - delta turned into its normal
            /// quantile, or with `pf_z_kind: z_value` the z-value itself, as Nav2 uses it.
            pub pf_z: f64,
            /// What `pf_z` is: `probability` or `z_value` (Nav2's meaning).
            pub pf_z_kind: PfZKind,
            /// KLD histogram bin in x and y, metres.
            pub kld_bin_xy: f64,
            /// KLD histogram bin in heading, radians.
            pub kld_bin_theta: f64,
            /// Selective resampling: resample only when ESS < ratio * N (`null` = always).
            pub resample_ess_ratio: Option<f64>,
            /// Resample every n-th correction (Nav2 `resample_interval`, 1 = every one).
            pub resample_interval: usize,
            /// Motion model (Nav2 `robot_model_type`): `differential` or `omni`.
            pub robot_model_type: RobotModelType,
            /// Rotation noise from rotation (Nav2 `alpha1`).
            pub alpha1: f64,
            /// Rotation noise from translation (Nav2 `alpha2`).
            pub alpha2: f64,
            /// Translation noise from translation (Nav2 `alpha3`).
            pub alpha3: f64,
            /// Translation noise from rotation (Nav2 `alpha4`).
            pub alpha4: f64,
            /// Strafe noise from translation, omni model only (Nav2 `alpha5`).
            pub alpha5: f64,
            /// Measurement model (Nav2 `laser_model_type`).
            pub laser_model_type: LaserModelType,
            /// Hit weight (Nav2 `z_hit`).
            pub z_hit: f64,
            /// Short-reading weight (Nav2 `z_short`).
            pub z_short: f64,
            /// Max-range weight (Nav2 `z_max`).
            pub z_max: f64,
            /// Random-reading weight (Nav2 `z_rand`).
            pub z_rand: f64,
            /// Hit Gaussian standard deviation, metres (Nav2 `sigma_hit`).
            pub sigma_hit: f64,
            /// Short exponential rate, 1/m (Nav2 `lambda_short`).
            pub lambda_short: f64,
            /// Likelihood field distance clamp, metres (Nav2 `laser_likelihood_max_dist`).
            pub laser_likelihood_max_dist: f64,
            /// Maximum range, metres (Nav2 `laser_max_range`): `min(scan.range_max, this)`, or
            /// the scan's own when <= 0; the uniform random component spans it.
            pub laser_max_range: f64,
            /// Readings at or below this are unused, metres (Nav2 `laser_min_range`; <= 0:
            /// the scan's own `range_min`).
            pub laser_min_range: f64,
            /// Evenly spaced beams per scan (Nav2 `max_beams`).
            pub max_beams: usize,
            /// Nav2's beam skipping (`do_beamskip`); like Nav2, only with
            /// `laser_model_type: likelihood_field_prob`.
            pub do_beamskip: bool,
            /// End points closer than this to an obstacle agree with the map, metres (Nav2
            /// `beam_skip_distance`).
            pub beam_skip_distance: f64,
            /// Keep a beam when more than this share of particles agree (Nav2
            /// `beam_skip_threshold`).
            pub beam_skip_threshold: f64,
            /// Use all beams when at least this share would be skipped (Nav2
            /// `beam_skip_error_threshold`).
            pub beam_skip_error_threshold: f64,
            /// Tempering exponent kappa >= 1 (weights are p(z|x)^(1/kappa)).
            pub kappa: f64,
            /// Correct after this much translation, metres (Nav2 `update_min_d`).
            pub update_min_d: f64,
            /// Correct after this much rotation, radians (Nav2 `update_min_a`).
            pub update_min_a: f64,
            /// Dynamic-environment beam rejection threshold (`null` = off), Table 8.4.
            pub chi_rej: Option<f64>,
            /// Representative predicted particles for the rejection test.
            pub range_test_sample_size: usize,
            /// Use rayon (bit-identical results).
            pub parallel: bool,
            /// Estimate clustering bin in x and y, metres.
            pub cluster_bin_xy: f64,
            /// Estimate clustering bin in heading, radians.
            pub cluster_bin_theta: f64,
            $($(#[$fm])* pub $field: $ty,)*
        }
    };
}

pub(super) use pf_config;
