//! Reports: `summary.json`, the terminal scorecard, CSV and TUM files, compare, merge.

pub mod compare;
mod compare_paired;
pub mod files;
pub mod merge;
pub mod merge_error;
pub mod paired;
pub mod parts;
pub mod scorecard;

pub use crate::results::{Aggregate, SCHEMA_VERSION, Summary, aggregate};
pub use compare::{Comparison, Tolerances, TolerancesError, compare};
pub use merge::merge;
pub use parts::{MergeError, Part, check_out, find_parts, merge_parts, read_part};
pub use scorecard::scorecard;
