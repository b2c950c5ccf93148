//! Mixture-MCL (Thrun, Fox, Burgard & Dellaert 2001): a fraction phi of every update's
//! particle mass is proposed by the sensor and weighted by a kernel density estimate of the
//! predicted belief; the rest is the ordinary motion stream weighted by the likelihood.

mod bandwidth;
mod kde;
mod recovery;
mod weights;

pub use bandwidth::{Bandwidth, KdeConfig};
pub use kde::{PoseKde, truncated_mass_3d};
pub use recovery::{MixtureParams, MixtureRecovery};
pub use weights::{log_sum_exp, mix_streams, sensor_log_weight};
