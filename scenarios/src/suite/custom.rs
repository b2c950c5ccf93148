//! Localizers built by the user's Rust code: a factory registered under a name, called once
//! per run with what a localizer may know.

use std::sync::Arc;

use localizers::{Localizer, LocalizerError, OccupancyGrid, SensorMount};

use crate::results::RunKey;

/// What a custom localizer's factory is given for one run: the map and mount a localizer may
/// see, its seed, and which run it is (never the truth, the doors or the people).
#[derive(Debug, Clone)]
pub struct LocalizerContext {
    /// The map the localizer is given.
    pub map: Arc<OccupancyGrid>,
    /// The LiDAR's mount on the robot.
    pub mount: SensorMount,
    /// The seed for the localizer's random stream, derived from the master seed, the
    /// scenario and the trial (the same one the built-in localizers get).
    pub seed: u64,
    /// The run.
    pub run: RunKey,
}

/// The factory of a custom localizer.
pub type LocalizerFactory =
    dyn Fn(&LocalizerContext) -> Result<Box<dyn Localizer>, LocalizerError> + Send + Sync;

/// A localizer registered from Rust (see [`crate::Suite::localizer`]). In results and
/// `config.json` it appears as `custom: "<version>"`; a resumed run reuses a finished custom
/// run only when that version string matches, so bump it when the code changes.
#[derive(Clone)]
pub struct CustomLocalizer {
    /// The user's version label, recorded in the configuration.
    pub version: String,
    factory: Arc<LocalizerFactory>,
}

impl CustomLocalizer {
    /// A custom localizer from its factory.
    pub fn new<F>(version: &str, factory: F) -> Self
    where
        F: Fn(&LocalizerContext) -> Result<Box<dyn Localizer>, LocalizerError>
            + Send
            + Sync
            + 'static,
    {
        Self {
            version: version.to_string(),
            factory: Arc::new(factory),
        }
    }

    /// Builds the localizer for one run.
    pub fn build(&self, ctx: &LocalizerContext) -> Result<Box<dyn Localizer>, LocalizerError> {
        (self.factory)(ctx)
    }
}

impl std::fmt::Debug for CustomLocalizer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CustomLocalizer({:?})", self.version)
    }
}

impl PartialEq for CustomLocalizer {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.factory, &other.factory) && self.version == other.version
    }
}

impl serde::Serialize for CustomLocalizer {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.version)
    }
}
