//! Localizers that see only what a real robot's localizer sees: odometry poses, laser scans
//! in `sensor_msgs/LaserScan` form with the sensor's mount pose, and the occupancy map they
//! were given. This crate depends on none of the simulator's crates; that boundary is what
//! keeps the suite's scores honest.
//!
//! The surface is flat: everything is used from the crate root (`localizers::Pose2`,
//! `localizers::ParticleFilter`); the modules only organize the source. `README.md` states
//! the [`Localizer`] contract and shows how to add a localizer.

mod core;
mod grid;
mod mixture;
mod models;
mod nav2;
mod pf;
mod proposal;
mod spec;

// The contract and the vocabulary every localizer shares.
pub use core::{
    CellState, Diagnostics, DistanceField, Estimate, FilterRng, Initialization, LaserScan,
    Localizer, LocalizerError, OccupancyGrid, OdometryControl, Pose2, SensorMount, WeightedPose,
    cast, filter_rng, normalize_angle, substream_seed,
};

// Configuration of every kind, the one factory, and Nav2 parameter names.
pub use nav2::{Nav2Note, Nav2ParamError, Nav2Value, apply_nav2_parameter, finish_nav2};
pub use spec::{
    AmclConfig, InjectorKind, LaserModelType, LocalizerSpec, MclConfig, MixtureMclConfig,
    Nav2AmclConfig, RobotModelType, build,
};

// Grid localization (Table 8.1).
pub use grid::{GridConfig, GridLocalizer};

// The particle filter (Tables 8.2, 8.3) and its parts.
pub use pf::{
    AliasTable, AugmentedRecovery, ClusterParams, FilterConfig, FreeSpace, Injector, KldDraw,
    KldParams, NoRecovery, ParticleFilter, PfZKind, RangeTest, RangeTestParams, RangeVerdict,
    Recovery, RecoveryPlan, SurpriseDetector, UniformFree, WeightingContext, dominant_cluster,
    effective_sample_size, kld_bound, kld_resample, kld_resample_with, low_variance_resample,
    test_range_measurement,
};

// Motion and measurement models (Tables 5.5/5.6, 6.1, 6.3).
pub use models::{
    Aggregation, BeamKind, BeamModel, BeamModelParams, BeamSkipOutcome, BeamSkipParams, BeamTerms,
    LikelihoodField, LikelihoodFieldParams, OdometryMotionParams, PreparedBeam, PreparedScan,
    RangeLimits, SensorModel, log_motion_model_odometry, motion_model_odometry, nav2_converged,
    omni_std_devs, sample_motion_model_odometry, sample_normal, sample_omni,
    sample_standard_normal, sample_with_std_devs,
};

// Mixture-MCL's parts.
pub use mixture::{
    Bandwidth, KdeConfig, MixtureParams, MixtureRecovery, PoseKde, log_sum_exp, mix_streams,
    sensor_log_weight, truncated_mass_3d,
};

// The sensor proposal (Mixture-MCL's sensor stream, Augmented MCL's `from_sensor` injector).
pub use proposal::{
    BaseBeam, BaseScan, FeatureTransform, FromSensor, FromSensorConfig, FromSensorInjector,
    LikelihoodScorer, ProposalBatch,
};
