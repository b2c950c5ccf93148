//! Reports: `summary.json`, the terminal scorecard, CSV and TUM files, compare.

pub mod compare;
pub mod files;
pub mod merge;
pub mod scorecard;
pub mod summary;

pub use compare::{Comparison, Tolerances, compare};
pub use merge::merge;
pub use scorecard::scorecard;
pub use summary::{Aggregate, SCHEMA_VERSION, Summary, aggregate};
