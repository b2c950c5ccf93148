//! Errors of the robot simulation (configuration and world interaction; URDF errors are
//! [`crate::UrdfError`]).

use thiserror::Error;

/// Why a robot could not be spawned, driven or queried.
#[derive(Debug, Error)]
pub enum RobotError {
    /// A configuration value is out of range.
    #[error("{source_name}: {field} = {got}: expected {expected}")]
    InvalidConfig {
        /// Which configuration (e.g. `<drive config>`, `<route follower>`).
        source_name: String,
        /// The field.
        field: &'static str,
        /// What is allowed.
        expected: &'static str,
        /// The value given.
        got: String,
    },
    /// The world refused an operation (e.g. a teleport to a non-finite pose).
    #[error(transparent)]
    World(#[from] world::WorldError),
    /// The robot's body is no longer in the world it was spawned in.
    #[error("the robot's rigid body {0} is not in this world (was it spawned in another one?)")]
    BodyMissing(String),
}

impl RobotError {
    /// Shorthand for [`RobotError::InvalidConfig`].
    pub fn invalid(
        source_name: &str,
        field: &'static str,
        expected: &'static str,
        got: impl ToString,
    ) -> RobotError {
        RobotError::InvalidConfig {
            source_name: source_name.to_string(),
            field,
            expected,
            got: got.to_string(),
        }
    }
}
