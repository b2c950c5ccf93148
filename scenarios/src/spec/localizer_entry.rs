//! One localizer of a scenario: its label and where it comes from (a built-in `spec`, an
//! `external` process, or a `custom` factory registered from Rust).

use serde::{Deserialize, Serialize};

use super::localizer_spec::{BufferedSpec, SpecInput};

/// One localizer of a scenario: a label for reports and where it comes from. Exactly one of
/// `spec` (a built-in localizer), `external` (a process speaking the external-localizer
/// protocol) or, from Rust only, `custom` (a factory registered through [`crate::Suite`]) is
/// set; [`LocalizerEntry::source`] says which.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(from = "RawEntry")]
pub struct LocalizerEntry {
    /// Label in reports and result paths (letters, digits, `_`, `-`, `.`, `[`, `]`, `=`, `,`).
    pub name: String,
    /// The localizers crate's configuration, tagged by `type` (read by
    /// [`super::localizer_spec`] so that bad values keep their line and field).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spec: Option<localizers::LocalizerSpec>,
    /// A localizer process in any language (see `docs/EXTERNAL_PROTOCOL.md`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub external: Option<crate::external::ExternalSpec>,
    /// A localizer built by Rust code (never read from a file).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub custom: Option<crate::suite::CustomLocalizer>,
    /// A `spec` mapping read but not yet turned into `spec`: one whose `type` was not its first
    /// key and that did not read, or that names a Nav2 parameter file. Resolved by
    /// [`super::ScenarioSpec::resolve_localizers`], which reports its error at its line.
    #[serde(skip)]
    pub pending: Option<BufferedSpec>,
}

/// [`LocalizerEntry`] as the file has it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEntry {
    name: String,
    #[serde(default)]
    spec: Option<SpecInput>,
    #[serde(default)]
    external: Option<crate::external::ExternalSpec>,
}

impl From<RawEntry> for LocalizerEntry {
    fn from(r: RawEntry) -> LocalizerEntry {
        let (spec, pending) = match r.spec {
            Some(SpecInput::Ready(s)) => (Some(*s), None),
            Some(SpecInput::Buffered(b)) => (None, Some(b)),
            None => (None, None),
        };
        LocalizerEntry {
            name: r.name,
            spec,
            external: r.external,
            custom: None,
            pending,
        }
    }
}

/// Where a localizer entry's localizer comes from.
#[derive(Debug, Clone, Copy)]
pub enum LocalizerSource<'a> {
    /// One of the localizers crate's kinds.
    Builtin(&'a localizers::LocalizerSpec),
    /// A process speaking the external-localizer protocol.
    External(&'a crate::external::ExternalSpec),
    /// A factory registered from Rust.
    Custom(&'a crate::suite::CustomLocalizer),
}

impl LocalizerEntry {
    /// A built-in localizer entry.
    pub fn builtin(name: &str, spec: localizers::LocalizerSpec) -> Self {
        Self {
            name: name.to_string(),
            spec: Some(spec),
            ..Self::default()
        }
    }

    /// An external localizer process.
    pub fn external(name: &str, spec: crate::external::ExternalSpec) -> Self {
        Self {
            name: name.to_string(),
            external: Some(spec),
            ..Self::default()
        }
    }

    /// A localizer built by Rust code.
    pub fn custom(name: &str, custom: crate::suite::CustomLocalizer) -> Self {
        Self {
            name: name.to_string(),
            custom: Some(custom),
            ..Self::default()
        }
    }

    /// Where the localizer comes from, or `None` when not exactly one source is given (the
    /// scenario validation refuses such an entry before anything runs).
    pub fn source(&self) -> Option<LocalizerSource<'_>> {
        match (&self.spec, &self.external, &self.custom, &self.pending) {
            (Some(s), None, None, None) => Some(LocalizerSource::Builtin(s)),
            (None, Some(e), None, None) => Some(LocalizerSource::External(e)),
            (None, None, Some(c), None) => Some(LocalizerSource::Custom(c)),
            _ => None,
        }
    }

    /// The kind recorded in results: the built-in `type` tag, `external` or `custom`.
    pub fn kind(&self) -> &'static str {
        match self.source() {
            Some(LocalizerSource::Builtin(s)) => s.kind(),
            Some(LocalizerSource::External(_)) => "external",
            Some(LocalizerSource::Custom(_)) => "custom",
            None => "invalid",
        }
    }
}
