//! The motion and sensor models the particle filter plugs together: the odometry motion model
//! (Probabilistic Robotics, Tables 5.5/5.6) and the range-finder models behind one
//! [`SensorModel`] trait (the likelihood field, Table 6.3, and the beam model, Table 6.1).

mod beam_model;
mod beam_skip;
mod lf_kernel;
mod likelihood_field;
mod motion_odometry;
mod motion_omni;
mod normal;
mod prepared_scan;
mod sensor_model;

pub use beam_model::{BeamModel, BeamModelParams, BeamTerms};
pub use beam_skip::{BeamSkipOutcome, BeamSkipParams, nav2_converged};
pub use likelihood_field::{Aggregation, LikelihoodField, LikelihoodFieldParams};
pub use motion_odometry::{
    OdometryMotionParams, log_motion_model_odometry, motion_model_odometry,
    sample_motion_model_odometry, sample_with_std_devs,
};
pub use motion_omni::{omni_std_devs, sample_omni};
pub use normal::{sample_normal, sample_standard_normal};
pub use prepared_scan::{BeamKind, PreparedBeam, PreparedScan, RangeLimits};
pub use sensor_model::SensorModel;

pub(crate) use beam_model::check_mixture_sum;
pub(crate) use motion_omni::DEFAULT_ALPHA5;
pub(crate) use normal::normal_quantile;
