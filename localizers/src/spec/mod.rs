//! `LocalizerSpec`: the serde configuration of every localizer kind, internally tagged by
//! `type` and refusing unknown fields, and [`build`], the one factory the harness calls.
//!
//! ```yaml
//! {type: amcl, max_particles: 2000, alpha1: 0.2, recovery_alpha_fast: 0.1, injector: uniform}
//! ```
//! Every field has a default (Nav2 AMCL's where Nav2 has the parameter; see each config).
//! Another localizer kind adds one row to the kinds table (`localizer_spec.rs`) and one arm
//! in [`build`].

mod build;
mod configs;
mod localizer_spec;
mod model_types;
mod pf_config;
mod shared;
mod validate;

pub use build::build;
pub use configs::{AmclConfig, MclConfig, MixtureMclConfig, Nav2AmclConfig};
pub use localizer_spec::LocalizerSpec;
pub use model_types::{InjectorKind, LaserModelType, RobotModelType};
