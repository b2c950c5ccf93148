//! The one particle filter (Probabilistic Robotics Tables 8.2, 8.3) with pluggable parts:
//! the sensor model, and a [`Recovery`] part that sees the weighted predicted set and decides
//! what to add before or after resampling. Plain MCL, Augmented MCL and Mixture-MCL are the
//! same [`ParticleFilter`] with different recovery parts; the filter has no `if augmented`.

pub mod augmented;
pub mod cluster;
pub mod config;
pub mod filter;
pub mod inject_resample;
pub mod injector;
pub mod kld;
pub mod localizer_impl;
pub mod range_test;
pub mod recovery;
pub mod resample;
pub mod surprise;

pub use augmented::AugmentedRecovery;
pub use cluster::{ClusterParams, dominant_cluster};
pub use config::{FilterConfig, RangeTestParams};
pub use filter::ParticleFilter;
pub use injector::{FreeSpace, Injector, UniformFree};
pub use kld::{KldDraw, KldParams, PfZKind, kld_bound};
pub use range_test::{RangeTest, RangeVerdict, test_range_measurement};
pub use recovery::{NoRecovery, Recovery, RecoveryPlan, WeightingContext};
pub use resample::{AliasTable, effective_sample_size, low_variance_resample};
pub use surprise::SurpriseDetector;
