//! The one particle filter (Probabilistic Robotics Tables 8.2, 8.3) with pluggable parts:
//! the sensor model, and a [`Recovery`] part that sees the weighted predicted set and decides
//! what to add before or after resampling. Plain MCL, Augmented MCL and Mixture-MCL are the
//! same [`ParticleFilter`] with different recovery parts; the filter has no `if augmented`.

mod augmented;
mod cluster;
mod config;
mod filter;
mod inject_resample;
mod injector;
mod kld;
mod localizer_impl;
mod range_test;
mod recovery;
mod resample;
mod step;
mod surprise;

pub use augmented::AugmentedRecovery;
pub use cluster::{ClusterParams, dominant_cluster};
pub use config::{FilterConfig, RangeTestParams};
pub use filter::ParticleFilter;
pub use injector::{FreeSpace, Injector, UniformFree};
pub use kld::{KldDraw, KldParams, PfZKind, kld_bound, kld_resample, kld_resample_with};
pub use range_test::{RangeTest, RangeVerdict, test_range_measurement};
pub use recovery::{NoRecovery, Recovery, RecoveryPlan, WeightingContext};
pub use resample::{AliasTable, effective_sample_size, low_variance_resample};
pub use surprise::SurpriseDetector;
