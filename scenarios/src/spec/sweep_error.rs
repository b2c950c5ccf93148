//! Why a sweep (`--set key=v1,v2,...` or a file's `sweep:` block) could not be expanded.
//! Each message names the argument or the scenario and the key, and says what was expected.

use super::error::SpecError;

/// A sweep that cannot be parsed or applied.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// `--set` without `=`.
    #[error("--set {arg:?}: expected key=value[,value...]")]
    NoEquals {
        /// The argument as given.
        arg: String,
    },
    /// An empty key or an empty component of a dotted key.
    #[error("--set {arg:?}: the key must be a dotted name like mcl.max_particles")]
    BadKey {
        /// The argument as given.
        arg: String,
    },
    /// A value that is not a YAML scalar.
    #[error("--set {arg:?}: value {value:?}: {reason}")]
    BadValue {
        /// The argument as given.
        arg: String,
        /// The value that did not parse.
        value: String,
        /// The YAML parser's reason.
        reason: String,
    },
    /// `key=` with nothing after it.
    #[error("--set {arg:?}: no values")]
    NoValues {
        /// The argument as given.
        arg: String,
    },
    /// A localizer's name as the whole key, without a parameter.
    #[error("--set {key}: name a parameter, e.g. {key}.max_particles")]
    NoParameter {
        /// The key as given.
        key: String,
    },
    /// A key goes through a value that is not a mapping.
    #[error("`{path}` is not a mapping")]
    NotMapping {
        /// The dotted path up to the value that is not a mapping.
        path: String,
    },
    /// A sweep of an external localizer, whose parameters locbench does not know.
    #[error(
        "localizer `{localizer}`: cannot set `{key}`: only a built-in localizer's `spec` can be swept"
    )]
    NotBuiltin {
        /// The localizer's name.
        localizer: String,
        /// The parameter key.
        key: String,
    },
    /// The changed value does not fit the field (an unknown parameter or a wrong type).
    #[error("{what} `{name}`: cannot set `{key}` = {value}: {reason}")]
    Rejected {
        /// `localizer` or `scenario`.
        what: &'static str,
        /// The localizer's or the scenario's name.
        name: String,
        /// The key.
        key: String,
        /// The value, as the label shows it.
        value: String,
        /// Why serde refused it.
        reason: String,
    },
    /// A scenario variant that reads but does not validate (e.g. `duration_s=-1`).
    #[error(transparent)]
    Invalid(#[from] Box<SpecError>),
    /// A built-in scenario that does not load (a defect of locbench itself).
    #[error("built-in scenario {name}: {source}")]
    Builtin {
        /// The built-in's name.
        name: String,
        /// What is wrong with it.
        source: Box<SpecError>,
    },
    /// A spec that cannot be written as JSON to be changed (not expected of a parsed spec).
    #[error("cannot write the spec to change it: {0}")]
    Serialize(String),
}
