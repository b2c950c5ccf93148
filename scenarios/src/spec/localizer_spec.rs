//! Reading a localizer's `spec: {type: ..., ...}` so that a bad value is reported at its own
//! line and field.
//!
//! `localizers::LocalizerSpec` is internally tagged by `type`; serde buffers such a mapping
//! before it knows the variant, and the buffer has no YAML locations, so a wrong type
//! (`max_particles: lots`) would be reported at the mapping's first line with the path
//! `localizers[i].spec`. Here the tag is read first and the rest of the mapping is handed,
//! unbuffered, to [`LocalizerSpec::deserialize_kind`] (the concrete config type of one of
//! [`LocalizerSpec::KINDS`]): every value is then read straight from the YAML deserializer,
//! which knows its line, and `serde_path_to_error` (wrapping that deserializer) sees every key.
//!
//! When `type` is not the first key (or is not a kind), the mapping is kept with each
//! top-level value's location ([`serde_saphyr::Spanned`]) as a [`BufferedSpec`]. It is read
//! at once when it reads cleanly; otherwise, and always for `nav2_params`, it waits in
//! [`super::LocalizerEntry::pending`] until [`BufferedSpec::resolve`] reads it, outside
//! serde, so that its error comes back as a plain value with the offending entry's location
//! and inner path ([`Located`]), and a Nav2 file's notes come back beside the spec.
//!
//! `nav2_params: FILE` (with `type: nav2_amcl` or no `type`) reads a Nav2 parameter file
//! ([`super::nav2_file`]) into `type: nav2_amcl`; the spec's other keys override the file's
//! values. A relative FILE is resolved against the base directory `resolve` is given (the
//! scenario file's).

use std::fmt;
use std::path::{Path, PathBuf};

use localizers::{LocalizerSpec, Nav2AmclConfig};
use serde::Deserialize;
use serde::de::value::MapAccessDeserializer;
use serde::de::{self, MapAccess, Visitor};
use serde_saphyr::{Location, Spanned};

/// The kind `nav2_amcl` may carry `nav2_params`, which no config has, so it is always
/// buffered.
const NAV2_AMCL: &str = "nav2_amcl";

/// Where a buffered spec's error lies: the path inside the `spec` mapping
/// (`max_particles`, `from_sensor.cell_m`, `type`) and the location of its top-level entry.
#[derive(Debug, Clone, PartialEq)]
pub struct BufferedDetail {
    /// Dotted path below `spec`.
    pub inner_path: String,
    /// Location of the top-level value the path starts in.
    pub at: Location,
}

/// A `spec` mapping as read: a configuration, or the mapping kept for [`BufferedSpec::resolve`].
#[derive(Debug, Clone, PartialEq)]
pub enum SpecInput {
    /// Read (the tag came first, or the buffered mapping read cleanly). Boxed: a
    /// configuration is large beside a list of entries.
    Ready(Box<LocalizerSpec>),
    /// Kept, with its locations, to be resolved outside serde.
    Buffered(BufferedSpec),
}

/// A `spec` mapping's top-level entries with their locations, in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct BufferedSpec {
    entries: Vec<(String, Spanned<serde_json::Value>)>,
}

/// Why a buffered spec could not be read: the message and, where known, where it lies.
#[derive(Debug, Clone, PartialEq)]
pub struct Located {
    /// What is wrong.
    pub message: String,
    /// The inner path and the location of the top-level entry it starts in.
    pub detail: Option<BufferedDetail>,
}

impl Located {
    /// An error with no better place than the mapping.
    fn plain(message: impl fmt::Display) -> Self {
        Self {
            message: message.to_string(),
            detail: None,
        }
    }

    /// An error at `inner_path` below `spec`, in the top-level entry at `at`.
    fn at(inner_path: impl Into<String>, at: Location, message: impl fmt::Display) -> Self {
        Self {
            message: message.to_string(),
            detail: Some(BufferedDetail {
                inner_path: inner_path.into(),
                at,
            }),
        }
    }
}

impl BufferedSpec {
    /// The location of the mapping's first value (where an error with no entry of its own,
    /// such as a missing `type`, is reported).
    pub fn first_location(&self) -> Location {
        self.entries
            .first()
            .map_or(Location::UNKNOWN, |(_, v)| v.referenced)
    }

    /// Reads the spec: relative `nav2_params` paths resolve against `base`. Returns the
    /// configuration and the notes of any Nav2 parameter file read, or where it went wrong.
    pub fn resolve(&self, base: Option<&Path>) -> Result<(LocalizerSpec, Vec<String>), Located> {
        if let Some((_, file)) = self.entries.iter().find(|(k, _)| k == "nav2_params") {
            return from_nav2_params(&self.entries, file, base);
        }
        buffered(&self.entries).map(|s| (s, Vec::new()))
    }
}

impl<'de> Deserialize<'de> for SpecInput {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<SpecInput, D::Error> {
        d.deserialize_map(SpecVisitor)
    }
}

struct SpecVisitor;

impl<'de> Visitor<'de> for SpecVisitor {
    type Value = SpecInput;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "a localizer spec mapping with a `type` key ({})",
            LocalizerSpec::KINDS.join(", ")
        )
    }

    fn visit_map<M: MapAccess<'de>>(self, mut map: M) -> Result<SpecInput, M::Error> {
        let mut entries: Vec<(String, Spanned<serde_json::Value>)> = Vec::new();
        match map.next_key::<String>()? {
            None => return Err(de::Error::missing_field("type")),
            Some(k) if k == "type" => {
                let tag: Spanned<String> = map.next_value()?;
                if is_streamed(&tag.value) {
                    // The common case: stream the rest into the concrete config.
                    return LocalizerSpec::deserialize_kind(
                        &tag.value,
                        MapAccessDeserializer::new(map),
                    )
                    .map(|s| SpecInput::Ready(Box::new(s)));
                }
                entries.push((k, tag.map_value(serde_json::Value::String)));
            }
            Some(k) => {
                let v = map.next_value()?;
                entries.push((k, v));
            }
        }
        while let Some(k) = map.next_key::<String>()? {
            let v = map.next_value()?;
            entries.push((k, v));
        }
        // Read now when it reads cleanly (the common case for JSON, whose keys come sorted);
        // otherwise keep it for `resolve`, which knows where each entry lies.
        let spec = BufferedSpec { entries };
        let nav2 = spec.entries.iter().any(|(k, _)| k == "nav2_params");
        match (nav2, buffered(&spec.entries)) {
            (false, Ok(s)) => Ok(SpecInput::Ready(Box::new(s))),
            _ => Ok(SpecInput::Buffered(spec)),
        }
    }
}

/// Whether a spec with this tag first is read without buffering: every kind but
/// [`NAV2_AMCL`].
fn is_streamed(tag: &str) -> bool {
    LocalizerSpec::KINDS.contains(&tag) && tag != NAV2_AMCL
}

/// A `Spanned` with its value mapped (serde-saphyr's `Spanned` has no `map`).
trait MapValue<T> {
    fn map_value<U>(self, f: impl FnOnce(T) -> U) -> Spanned<U>;
}

impl<T> MapValue<T> for Spanned<T> {
    fn map_value<U>(self, f: impl FnOnce(T) -> U) -> Spanned<U> {
        Spanned::new(f(self.value), self.referenced, self.defined)
    }
}

type PathError = serde_path_to_error::Error<serde_json::Error>;

fn typed<T: de::DeserializeOwned>(v: serde_json::Value) -> Result<T, PathError> {
    serde_path_to_error::deserialize(v)
}

/// The config of kind `kind` from `v`, with the path of any error (as [`typed`]).
fn typed_kind(kind: &str, v: serde_json::Value) -> Result<LocalizerSpec, PathError> {
    let mut track = serde_path_to_error::Track::new();
    let d = serde_path_to_error::Deserializer::new(v, &mut track);
    LocalizerSpec::deserialize_kind(kind, d)
        .map_err(|e| serde_path_to_error::Error::new(track.path(), e))
}

/// `nav2_params: FILE` with the spec's other keys as overrides (see the module docs).
fn from_nav2_params(
    entries: &[(String, Spanned<serde_json::Value>)],
    file: &Spanned<serde_json::Value>,
    base: Option<&Path>,
) -> Result<(LocalizerSpec, Vec<String>), Located> {
    let file_at = file.referenced;
    if let Some((_, tag)) = entries.iter().find(|(k, _)| k == "type")
        && tag.value.as_str() != Some(NAV2_AMCL)
    {
        return Err(Located::at(
            "type",
            tag.referenced,
            format!(
                "`nav2_params` makes a `type: nav2_amcl` localizer; remove `type: {}` or make it nav2_amcl",
                tag.value.as_str().unwrap_or("?")
            ),
        ));
    }
    let Some(rel) = file.value.as_str() else {
        return Err(Located::at(
            "nav2_params",
            file_at,
            "expected the path of a Nav2 parameter file (a string)",
        ));
    };
    let path = match base {
        Some(base) if Path::new(rel).is_relative() => base.join(rel),
        _ => PathBuf::from(rel),
    };
    let params = super::nav2_file::read_nav2_params(&path)
        .map_err(|e| Located::at("nav2_params", file_at, e))?;
    // The file's configuration, then the spec's own keys on top, read as `type: nav2_amcl`.
    let mut obj = match serde_json::to_value(&params.config) {
        Ok(serde_json::Value::Object(o)) => o,
        _ => {
            return Err(Located::plain(
                "internal: a Nav2 config did not serialize to a mapping",
            ));
        }
    };
    for (k, v) in entries {
        if k != "type" && k != "nav2_params" {
            obj.insert(k.clone(), v.value.clone());
        }
    }
    let config: Nav2AmclConfig =
        typed(serde_json::Value::Object(obj)).map_err(|e| located(e, entries))?;
    Ok((LocalizerSpec::Nav2Amcl(config), params.note_lines()))
}

/// Where a typed error lies: its inner path and the location of the top-level entry it
/// starts in.
fn located(e: PathError, entries: &[(String, Spanned<serde_json::Value>)]) -> Located {
    let path = e.path().to_string();
    let inner = e.into_inner().to_string();
    // An unknown key: name the key when the path stops at its mapping.
    let path = match inner
        .strip_prefix("unknown field `")
        .and_then(|r| r.split('`').next())
    {
        Some(key) if path == "." => key.to_string(),
        Some(key) if !path.ends_with(key) => format!("{path}.{key}"),
        _ => path,
    };
    let top = path.split(['.', '[']).next().unwrap_or("");
    let at = entries
        .iter()
        .find(|(k, _)| k == top)
        .map_or(Location::UNKNOWN, |(_, v)| v.referenced);
    Located::at(path, at, inner)
}

/// A buffered mapping without `nav2_params` read as its `type`'s configuration.
fn buffered(entries: &[(String, Spanned<serde_json::Value>)]) -> Result<LocalizerSpec, Located> {
    let Some(tag) = entries.iter().find(|(k, _)| k == "type").map(|(_, v)| v) else {
        return Err(Located::plain("missing field `type`"));
    };
    let tag_at = tag.referenced;
    let Some(kind) = tag
        .value
        .as_str()
        .filter(|t| LocalizerSpec::KINDS.contains(t))
    else {
        // Not a kind: the tagged enum's own error says so (and names the kinds).
        let all: serde_json::Map<_, _> = entries
            .iter()
            .map(|(k, v)| (k.clone(), v.value.clone()))
            .collect();
        return LocalizerSpec::deserialize(serde_json::Value::Object(all)).map_err(|e| {
            let m = e.to_string();
            if m.starts_with("unknown variant") {
                Located::at("type", tag_at, m)
            } else {
                Located::plain(m)
            }
        });
    };
    let rest: serde_json::Map<_, _> = entries
        .iter()
        .filter(|(k, _)| k != "type")
        .map(|(k, v)| (k.clone(), v.value.clone()))
        .collect();
    typed_kind(kind, serde_json::Value::Object(rest)).map_err(|e| located(e, entries))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A localizer spec read on its own: a buffered spec is resolved at once, with no base
    /// directory, and its error becomes a serde error.
    fn deserialize<'de, D: de::Deserializer<'de>>(d: D) -> Result<LocalizerSpec, D::Error> {
        match SpecInput::deserialize(d)? {
            SpecInput::Ready(s) => Ok(*s),
            SpecInput::Buffered(b) => b
                .resolve(None)
                .map(|(s, _)| s)
                .map_err(|l| de::Error::custom(l.message)),
        }
    }

    #[derive(Debug, Deserialize)]
    struct Entry {
        #[serde(deserialize_with = "deserialize")]
        spec: LocalizerSpec,
    }

    /// Every kind reads tag-first and buffered alike, to a spec of that kind.
    #[test]
    fn every_kind_reads_tag_first_and_buffered_alike() {
        for kind in LocalizerSpec::KINDS {
            let first: Entry =
                serde_saphyr::from_str(&format!("spec: {{type: {kind}, max_beams: 7}}\n")).unwrap();
            let last: Entry =
                serde_saphyr::from_str(&format!("spec: {{max_beams: 7, type: {kind}}}\n")).unwrap();
            assert_eq!(first.spec.kind(), *kind);
            assert_eq!(first.spec, last.spec);
        }
    }

    #[test]
    fn streamed_and_buffered_read_the_same_spec() {
        let a: Entry = serde_saphyr::from_str(
            "spec: {type: amcl, max_particles: 700, injector: from_sensor, chi_rej: 0.6}\n",
        )
        .unwrap();
        let b: Entry = serde_saphyr::from_str(
            "spec: {max_particles: 700, injector: from_sensor, type: amcl, chi_rej: 0.6}\n",
        )
        .unwrap();
        let LocalizerSpec::Amcl(c) = &a.spec else {
            panic!("{a:?}")
        };
        assert_eq!(c.max_particles, 700);
        assert_eq!(c.chi_rej, Some(0.6));
        assert_eq!(a.spec, b.spec);
        // And JSON with sorted keys (the sweep's round trip) reads back identically.
        let j = serde_json::to_value(&a.spec).unwrap();
        let back: Entry = serde_json::from_value(serde_json::json!({ "spec": j })).unwrap();
        assert_eq!(back.spec, a.spec);
    }

    /// A buffered spec that does not read waits to be resolved, and its error comes back as a
    /// plain value with the inner path and the line of its entry. It used to travel through a
    /// thread-local beside the serde error.
    #[test]
    fn buffered_error_comes_back_with_the_inner_path_and_line() {
        #[derive(Debug, Deserialize)]
        struct Raw {
            spec: SpecInput,
        }
        let text = "spec:\n  min_particles: 3\n  max_particles: lots\n  type: mcl\n";
        let r: Raw = serde_saphyr::from_str(text).unwrap();
        let SpecInput::Buffered(b) = r.spec else {
            panic!("read though it is wrong: {r:?}")
        };
        assert_eq!(b.first_location().line(), 2);
        let e = b.resolve(None).unwrap_err();
        assert!(e.message.contains("expected usize"), "{e:?}");
        let d = e.detail.unwrap();
        assert_eq!(d.inner_path, "max_particles");
        assert_eq!(d.at.line(), 3);
        // Through serde alone (no place to keep it), the same error is a serde error.
        let e = serde_saphyr::from_str::<Entry>(text).unwrap_err();
        assert!(e.to_string().contains("expected usize"), "{e}");
        // A buffered spec that reads cleanly is read at once.
        let ok: Raw = serde_saphyr::from_str("spec: {max_particles: 30, type: mcl}\n").unwrap();
        assert!(
            matches!(&ok.spec, SpecInput::Ready(s) if matches!(**s, LocalizerSpec::Mcl(_))),
            "{ok:?}"
        );
    }

    #[test]
    fn missing_type_is_refused() {
        let e = serde_saphyr::from_str::<Entry>("spec: {max_particles: 5}\n").unwrap_err();
        assert!(e.to_string().contains("missing field `type`"), "{e}");
    }
}
