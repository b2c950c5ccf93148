//! `LocalizerSpec`: the serde configuration of every localizer kind, internally tagged by
//! `type` and refusing unknown fields, and [`build`], the one factory the harness calls.
//!
//! ```yaml
//! {type: amcl, max_particles: 2000, alpha1: 0.2, recovery_alpha_fast: 0.1, injector: uniform}
//! ```
//! Every field has a default (Nav2 AMCL's where Nav2 has the parameter; see each config).
//! Other localizer kinds add one variant here and one arm in [`build`].

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::core::error::LocalizerError;
use crate::core::grid_map::OccupancyGrid;
use crate::core::localizer::Localizer;
use crate::core::scan::SensorMount;
use crate::mixture::{KdeConfig, MixtureParams, MixtureRecovery};
use crate::models::beam_model::{BeamModel, BeamModelParams};
use crate::models::beam_skip::BeamSkipParams;
use crate::models::likelihood_field::{Aggregation, LikelihoodField, LikelihoodFieldParams};
use crate::models::motion_odometry::OdometryMotionParams;
use crate::models::sensor_model::SensorModel;
use crate::pf::{
    AugmentedRecovery, ClusterParams, FilterConfig, FreeSpace, Injector, KldParams, NoRecovery,
    ParticleFilter, PfZKind, RangeTestParams, Recovery, SurpriseDetector, UniformFree,
};
use crate::proposal::{FromSensorConfig, FromSensorInjector};

/// Which measurement model weights the particles (Nav2's `laser_model_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LaserModelType {
    /// The likelihood field with the proper product over beams (Nav2 `likelihood_field_prob`).
    #[default]
    LikelihoodFieldProb,
    /// The likelihood field with Nav2's ad-hoc `1 + sum pz^3` (Nav2 `likelihood_field`).
    LikelihoodField,
    /// The beam model with grid ray casting (Nav2 `beam`).
    Beam,
}

/// Where Augmented MCL's injected particles come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InjectorKind {
    /// Uniform over free space (Table 8.3 as written).
    #[default]
    Uniform,
    /// Measurement-driven proposals (the `proposal` module).
    FromSensor,
}

/// The motion model (Nav2's `robot_model_type`; Nav2's plugin names are accepted too).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotModelType {
    /// The differential odometry model (Tables 5.5/5.6; `nav2_amcl::DifferentialMotionModel`).
    #[default]
    #[serde(alias = "nav2_amcl::DifferentialMotionModel")]
    Differential,
    /// Nav2's omnidirectional model with strafe noise `alpha5` (`nav2_amcl::OmniMotionModel`).
    #[serde(alias = "nav2_amcl::OmniMotionModel", alias = "omnidirectional")]
    Omni,
}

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
    /// [`crate::nav2`]): the same fields as [`AmclConfig`].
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

macro_rules! shared_defaults {
    ($kld:expr, { $($field:ident : $v:expr,)* }) => {
        Self {
            max_particles: 2000,
            min_particles: 500,
            kld: $kld,
            pf_err: 0.05,
            pf_z: 0.99,
            pf_z_kind: PfZKind::Probability,
            kld_bin_xy: 0.5,
            kld_bin_theta: 10f64.to_radians(),
            resample_ess_ratio: None,
            resample_interval: 1,
            robot_model_type: RobotModelType::Differential,
            alpha1: 0.2,
            alpha2: 0.2,
            alpha3: 0.2,
            alpha4: 0.2,
            alpha5: 0.2,
            laser_model_type: LaserModelType::LikelihoodFieldProb,
            z_hit: 0.5,
            z_short: 0.05,
            z_max: 0.05,
            z_rand: 0.4,
            sigma_hit: 0.2,
            lambda_short: 0.1,
            laser_likelihood_max_dist: 2.0,
            laser_max_range: 12.0,
            laser_min_range: -1.0,
            max_beams: 60,
            do_beamskip: false,
            beam_skip_distance: 0.5,
            beam_skip_threshold: 0.3,
            beam_skip_error_threshold: 0.9,
            kappa: 1.0,
            update_min_d: 0.25,
            update_min_a: 0.2,
            chi_rej: None,
            range_test_sample_size: 48,
            parallel: true,
            cluster_bin_xy: 0.5,
            cluster_bin_theta: 30f64.to_radians(),
            $($field: $v,)*
        }
    };
}

impl Default for MclConfig {
    fn default() -> Self {
        shared_defaults!(false, {})
    }
}

impl Default for AmclConfig {
    fn default() -> Self {
        shared_defaults!(true, {
            recovery_alpha_slow: 0.001,
            recovery_alpha_fast: 0.1,
            injector: InjectorKind::Uniform,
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

/// The configuration of one localizer, tagged by `type`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum LocalizerSpec {
    /// Plain MCL.
    Mcl(MclConfig),
    /// Augmented MCL.
    Amcl(AmclConfig),
    /// Mixture-MCL.
    MixtureMcl(MixtureMclConfig),
    /// Augmented MCL with Nav2 AMCL's documented defaults (also what a Nav2 params file fills).
    Nav2Amcl(Nav2AmclConfig),
    /// Grid localization (Table 8.1); deterministic, so the seed is unused.
    Grid(crate::grid::GridConfig),
}

impl LocalizerSpec {
    /// The `type` tag of this spec (`mcl`, `amcl`, ...), also the built localizer's name.
    pub fn kind(&self) -> &'static str {
        match self {
            LocalizerSpec::Mcl(_) => "mcl",
            LocalizerSpec::Amcl(_) => "amcl",
            LocalizerSpec::MixtureMcl(_) => "mixture_mcl",
            LocalizerSpec::Nav2Amcl(_) => "nav2_amcl",
            LocalizerSpec::Grid(_) => "grid",
        }
    }
}

/// The shared part of both configs, borrowed field by field.
struct Shared<'a> {
    filter: FilterConfig,
    model: LaserModelType,
    lf: LikelihoodFieldParams,
    beam: BeamModelParams,
    four: [(&'a str, f64); 4],
}

macro_rules! shared_of {
    ($c:expr) => {{
        let c = $c;
        Shared {
            filter: FilterConfig {
                max_particles: c.max_particles,
                min_particles: c.min_particles,
                kld: c.kld.then_some(KldParams {
                    pf_err: c.pf_err,
                    pf_z: c.pf_z,
                    bin_xy: c.kld_bin_xy,
                    bin_theta: c.kld_bin_theta,
                    pf_z_kind: c.pf_z_kind,
                }),
                resample_ess_ratio: c.resample_ess_ratio,
                motion: OdometryMotionParams {
                    alpha1: c.alpha1,
                    alpha2: c.alpha2,
                    alpha3: c.alpha3,
                    alpha4: c.alpha4,
                },
                kappa: c.kappa,
                update_min_d: c.update_min_d,
                update_min_a: c.update_min_a,
                range_test: c.chi_rej.map(|chi_rej| RangeTestParams {
                    chi_rej,
                    sample_size: c.range_test_sample_size,
                }),
                parallel: c.parallel,
                cluster: ClusterParams {
                    bin_xy: c.cluster_bin_xy,
                    bin_theta: c.cluster_bin_theta,
                },
                resample_interval: c.resample_interval,
                omni_alpha5: (c.robot_model_type == RobotModelType::Omni).then_some(c.alpha5),
            },
            model: c.laser_model_type,
            lf: LikelihoodFieldParams {
                z_hit: c.z_hit,
                z_rand: c.z_rand,
                sigma_hit: c.sigma_hit,
                laser_likelihood_max_dist: c.laser_likelihood_max_dist,
                laser_max_range: c.laser_max_range,
                laser_min_range: c.laser_min_range,
                max_beams: c.max_beams,
                beam_skip: c.do_beamskip.then_some(BeamSkipParams {
                    beam_skip_distance: c.beam_skip_distance,
                    beam_skip_threshold: c.beam_skip_threshold,
                    beam_skip_error_threshold: c.beam_skip_error_threshold,
                }),
                aggregation: if c.laser_model_type == LaserModelType::LikelihoodField {
                    Aggregation::Nav2Cubed
                } else {
                    Aggregation::Product
                },
            },
            beam: BeamModelParams {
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

fn assemble<R: Recovery + 'static>(
    name: &str,
    s: Shared<'_>,
    recovery: R,
    map: &Arc<OccupancyGrid>,
    mount: SensorMount,
    free: Arc<FreeSpace>,
    seed: u64,
) -> Result<Box<dyn Localizer>, LocalizerError> {
    validate::check_shared(&s)?;
    let range_model = match s.filter.range_test {
        Some(_) => Some(BeamModel::new(map.clone(), mount, s.beam)?),
        None => None,
    };
    fn boxed<S: SensorModel + 'static, R: Recovery + 'static>(
        name: &str,
        cfg: FilterConfig,
        sensor: S,
        recovery: R,
        range_model: Option<BeamModel>,
        free: Arc<FreeSpace>,
        seed: u64,
    ) -> Result<Box<dyn Localizer>, LocalizerError> {
        Ok(Box::new(ParticleFilter::new(
            name,
            cfg,
            sensor,
            recovery,
            range_model,
            free,
            seed,
        )?))
    }
    match s.model {
        LaserModelType::Beam => {
            let sensor = BeamModel::new(map.clone(), mount, s.beam)?;
            boxed(name, s.filter, sensor, recovery, range_model, free, seed)
        }
        _ => {
            let sensor = LikelihoodField::new(map, mount, s.lf)?;
            boxed(name, s.filter, sensor, recovery, range_model, free, seed)
        }
    }
}

/// The injector for `kind`. The `FromSensor` arm belongs to the sensor-proposal engineer.
fn make_injector(
    c: &AmclConfig,
    map: &Arc<OccupancyGrid>,
    free: &Arc<FreeSpace>,
) -> Result<Box<dyn Injector>, LocalizerError> {
    match c.injector {
        InjectorKind::Uniform => Ok(Box::new(UniformFree::new(free.clone()))),
        InjectorKind::FromSensor => Ok(Box::new(FromSensorInjector::new(
            map,
            c.laser_max_range,
            c.from_sensor.clone(),
            free.clone(),
        )?)),
    }
}

/// Builds the localizer `spec` describes for `map` and a sensor at `mount`, seeded by `seed`.
/// Refuses bad parameters with an error naming the parameter.
pub fn build(
    spec: &LocalizerSpec,
    map: Arc<OccupancyGrid>,
    mount: SensorMount,
    seed: u64,
) -> Result<Box<dyn Localizer>, LocalizerError> {
    spec.validate()?;
    let free = Arc::new(FreeSpace::new(&map)?);
    match spec {
        LocalizerSpec::Grid(c) => Ok(Box::new(crate::grid::GridLocalizer::new(
            map,
            mount,
            c.clone(),
        )?)),
        LocalizerSpec::Mcl(c) => {
            assemble("mcl", shared_of!(c), NoRecovery, &map, mount, free, seed)
        }
        LocalizerSpec::Amcl(c) => {
            let detector =
                SurpriseDetector::validated(c.recovery_alpha_fast, c.recovery_alpha_slow)?;
            let injector = make_injector(c, &map, &free)?;
            let recovery = AugmentedRecovery::new(detector, injector);
            assemble("amcl", shared_of!(c), recovery, &map, mount, free, seed)
        }
        LocalizerSpec::Nav2Amcl(n) => {
            let c = &AmclConfig::from(n.clone());
            // Nav2's recovery gains 0 / 0 (its defaults) mean no recovery at all.
            if c.recovery_alpha_fast == 0.0 && c.recovery_alpha_slow == 0.0 {
                return assemble(
                    "nav2_amcl",
                    shared_of!(c),
                    NoRecovery,
                    &map,
                    mount,
                    free,
                    seed,
                );
            }
            let detector =
                SurpriseDetector::validated(c.recovery_alpha_fast, c.recovery_alpha_slow)?;
            let injector = make_injector(c, &map, &free)?;
            let recovery = AugmentedRecovery::new(detector, injector);
            assemble(
                "nav2_amcl",
                shared_of!(c),
                recovery,
                &map,
                mount,
                free,
                seed,
            )
        }
        LocalizerSpec::MixtureMcl(c) => {
            let params = MixtureParams {
                phi: c.phi,
                kidnap_prior: c.kidnap_prior,
                kde: c.kde.clone(),
                from_sensor: c.from_sensor.clone(),
            };
            let recovery = MixtureRecovery::new(&map, c.laser_max_range, params)?;
            assemble(
                "mixture_mcl",
                shared_of!(c),
                recovery,
                &map,
                mount,
                free,
                seed,
            )
        }
    }
}

mod validate;
