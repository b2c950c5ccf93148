//! locbench as a library: run the suite (or your own scenario files) with a localizer of your
//! own, in Rust, and get the same scores, scorecard and results directory as the command line.
//!
//! ```no_run
//! use locbench::{LocalizerContext, Suite};
//! use locbench::localizers::{Localizer, LocalizerError};
//!
//! fn build_mine(ctx: &LocalizerContext) -> Result<Box<dyn Localizer>, LocalizerError> {
//!     // Any type implementing `Localizer`; here a built-in one stands in for it.
//!     let spec = locbench::localizers::LocalizerSpec::Mcl(Default::default());
//!     locbench::localizers::build(&spec, ctx.map.clone(), ctx.mount, ctx.seed)
//! }
//!
//! let summary = Suite::builtin()?
//!     .only(&["tracking"])
//!     .localizer("mine", build_mine)
//!     .run()?;
//! print!("{}", locbench::scenarios::report::scorecard(&summary));
//! # Ok::<(), locbench::SuiteError>(())
//! ```
//!
//! The crates behind it are re-exported whole: [`localizers`] (the `Localizer` trait and the
//! built-in algorithms) and [`scenarios`] (specs, the runner, scoring, reports).

pub use localizers;
pub use scenarios;
pub use scenarios::external::ExternalSpec;
pub use scenarios::{LocalizerContext, Suite, SuiteError};
