//! The harness of locbench: scenario files, the runner that simulates each (scenario, seed)
//! once and feeds the identical sensor log to every localizer, the scoring, and the reports.

pub mod bridge;
pub mod events;
pub mod external;
pub mod imported;
pub mod log;
pub mod real_material;
pub mod report;
pub mod results;
pub mod rosbag;
pub mod runner;
pub mod scene;
pub mod scoring;
pub mod seed;
pub mod spec;
pub mod suite;
pub mod trajectory;
pub mod visual;

pub use seed::{derive_seed, splitmix64, stable_hash};
pub use suite::{LocalizerContext, Suite, SuiteError};
