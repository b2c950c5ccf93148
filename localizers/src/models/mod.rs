//! The motion and sensor models the particle filter plugs together: the odometry motion model
//! (Probabilistic Robotics, Tables 5.5/5.6) and the range-finder models behind one
//! [`SensorModel`] trait (the likelihood field, Table 6.3, and the beam model, Table 6.1).

pub mod beam_model;
pub mod beam_skip;
pub mod lf_kernel;
pub mod likelihood_field;
pub mod motion_odometry;
pub mod motion_omni;
pub mod normal;
pub mod prepared_scan;
pub mod sensor_model;

pub use beam_model::{BeamModel, BeamModelParams, BeamTerms};
pub use beam_skip::{BeamSkipOutcome, BeamSkipParams, nav2_converged};
pub use likelihood_field::{Aggregation, LikelihoodField, LikelihoodFieldParams};
pub use motion_odometry::{
    OdometryMotionParams, log_motion_model_odometry, motion_model_odometry,
    sample_motion_model_odometry, sample_with_std_devs,
};
pub use motion_omni::{omni_std_devs, sample_omni};
pub use prepared_scan::{BeamKind, PreparedBeam, PreparedScan, RangeLimits};
pub use sensor_model::SensorModel;
