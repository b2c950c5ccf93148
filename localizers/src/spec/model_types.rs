//! The spec's choices of model: the measurement model, the motion model and Augmented MCL's
//! injector, spelled as Nav2 AMCL spells them where Nav2 has the choice.

use serde::{Deserialize, Serialize};

/// Which measurement model weights the particles (Nav2's `laser_model_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LaserModelType {
    /// The likelihood field with the proper product over beams (Nav2 `likelihood_field_prob`).
    #[default]
    LikelihoodFieldProb,
    /// The likelihood field with Nav2's ad-hoc `1 + sum pz^3` (Nav2 `likelihood_field`).
    LikelihoodField,
    /// The beam model with grid ray casting (Nav2 `beam`).
    Beam,
}

/// Where Augmented MCL's injected particles come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InjectorKind {
    /// Uniform over free space (Table 8.3 as written).
    #[default]
    Uniform,
    /// Measurement-driven proposals (the sensor proposal, [`crate::FromSensor`]).
    FromSensor,
}

/// The motion model (Nav2's `robot_model_type`; Nav2's plugin names are accepted too).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotModelType {
    /// The differential odometry model (Tables 5.5/5.6; `nav2_amcl::DifferentialMotionModel`).
    #[default]
    #[serde(alias = "nav2_amcl::DifferentialMotionModel")]
    Differential,
    /// Nav2's omnidirectional model with strafe noise `alpha5` (`nav2_amcl::OmniMotionModel`).
    #[serde(alias = "nav2_amcl::OmniMotionModel", alias = "omnidirectional")]
    Omni,
}
