//! Errors of the localizers crate.

use thiserror::Error;

/// What can go wrong when configuring or running a localizer.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LocalizerError {
    /// A parameter is outside its valid range.
    #[error("invalid parameter `{name}`: expected {expected}, got {got}")]
    InvalidParameter {
        /// The parameter's name (Nav2 AMCL's where one exists, e.g. `alpha1`).
        name: String,
        /// What a valid value looks like.
        expected: String,
        /// The offending value.
        got: String,
    },
    /// The map has no free cell to place particles in.
    #[error("the map has no free cell")]
    NoFreeSpace,
    /// The filter state became invalid (NaN weights, all weights zero and unrecoverable).
    #[error("filter diverged: {0}")]
    Diverged(String),
}

impl LocalizerError {
    /// The one constructor of [`LocalizerError::InvalidParameter`]: the parameter as the
    /// spec spells it (`kappa`, `from_sensor.band_cells`), what a valid value looks like, and
    /// the offending value.
    pub fn invalid(
        name: impl Into<String>,
        expected: impl Into<String>,
        got: impl ToString,
    ) -> Self {
        LocalizerError::InvalidParameter {
            name: name.into(),
            expected: expected.into(),
            got: got.to_string(),
        }
    }
}

/// `v` is finite and > 0, or the error naming `name`.
pub(crate) fn check_positive(name: &str, v: f64) -> Result<(), LocalizerError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(LocalizerError::invalid(name, "a finite value > 0", v))
    }
}

/// `v` is finite and >= 0, or the error naming `name`.
pub(crate) fn check_non_negative(name: &str, v: f64) -> Result<(), LocalizerError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(LocalizerError::invalid(name, "a finite value >= 0", v))
    }
}

/// `v` is a weight in [0, 1], or the error naming `name`.
pub(crate) fn check_weight(name: &str, v: f64) -> Result<(), LocalizerError> {
    if v.is_finite() && (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(LocalizerError::invalid(name, "a weight in [0, 1]", v))
    }
}
