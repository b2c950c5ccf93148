//! The motion and sensor models the particle filter plugs together: the odometry motion model
//! (Probabilistic Robotics, Tables 5.5/5.6) and the range-finder models behind one
//! [`SensorModel`] trait (the likelihood field, Table 6.3, and the beam model, Table 6.1).

pub mod beam_model;
pub mod lf_kernel;
pub mod likelihood_field;
pub mod motion_odometry;
pub mod normal;
pub mod prepared_scan;
pub mod sensor_model;

pub use beam_model::{BeamModel, BeamModelParams, BeamTerms};
pub use likelihood_field::{Aggregation, LikelihoodField, LikelihoodFieldParams};
pub use motion_odometry::{
    OdometryMotionParams, log_motion_model_odometry, motion_model_odometry,
    sample_motion_model_odometry, sample_with_std_devs,
};
pub use prepared_scan::{BeamKind, PreparedBeam, PreparedScan};
pub use sensor_model::SensorModel;
