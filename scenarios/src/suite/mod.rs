//! locbench as a library: [`Suite`] runs scenarios with localizers registered from Rust.

mod builder;
mod custom;

pub use builder::{Suite, SuiteError, add_localizers};
pub use custom::{CustomLocalizer, LocalizerContext, LocalizerFactory};
