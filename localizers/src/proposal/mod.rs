//! Poses proposed by the measurement: the FromSensor proposal that Mixture-MCL samples its
//! sensor stream from and that Augmented MCL can inject from instead of the uniform.

mod base_scan;
mod config;
mod feature_transform;
mod fine;
mod from_sensor;
mod injector;
mod scorer;

pub use base_scan::{BaseBeam, BaseScan};
pub use config::FromSensorConfig;
pub use feature_transform::FeatureTransform;
pub use from_sensor::{FromSensor, ProposalBatch};
pub use injector::FromSensorInjector;
pub use scorer::LikelihoodScorer;
