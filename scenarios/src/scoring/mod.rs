//! Scoring: pure functions from a trace of filter steps to metrics with units.

pub mod cost;
pub mod criterion;
pub mod global;
pub mod kidnapped;
pub mod stats;
pub mod trace;
pub mod tracking;

pub use cost::{CostScore, score_cost};
pub use criterion::{LocalizedCriterion, first_held};
pub use global::{GlobalScore, bimodal_duration, score_global};
pub use kidnapped::{KidnapScore, score_kidnap};
pub use stats::{Rate, Spread, Z_95, quantile, wilson_interval};
pub use trace::{FilterTelemetry, StepRecord, corrections_between, step_duration, trace_digest};
pub use tracking::{TRACKING_SUCCESS_SHARE, TrackingScore, score_tracking};
