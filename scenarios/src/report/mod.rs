//! Reports: `summary.json`, the terminal scorecard, CSV and TUM files, compare.

pub mod summary;

pub use summary::{Aggregate, SCHEMA_VERSION, Summary, aggregate};
