//! Nav2 AMCL compatibility: the `type: nav2_amcl` preset (Nav2's documented defaults) and the
//! one table from Nav2's AMCL parameter names to this crate's configuration. Reading a Nav2
//! YAML file is the harness's job; it hands each `amcl` parameter here as a [`Nav2Value`].

mod params;
mod preset;

pub use params::{Nav2Note, Nav2ParamError, Nav2Value, apply_nav2_parameter, finish_nav2};
