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
//! When `type` is not the first key (or is not a kind), the mapping is buffered with each
//! top-level value's location ([`serde_saphyr::Spanned`]); reading it returns the error with
//! a [`BufferedDetail`]: the offending top-level entry's location and the inner path. Serde's
//! error type has no room for it, so the one place that turns the reading into a serde error
//! ([`deserialize`]) hands the detail to [`crate::spec::ScenarioSpec::from_yaml_str`] through
//! [`take_buffered_detail`].
//!
//! `nav2_params: FILE` (with `type: nav2_amcl` or no `type`) reads a Nav2 parameter file
//! ([`super::nav2_file`]) into `type: nav2_amcl`; the spec's other keys override the file's
//! values. A relative FILE is resolved against the directory [`with_params_base`] names (the
//! scenario file's, set by [`super::load`]); the file's notes are kept for
//! [`take_nav2_notes`].

use std::cell::RefCell;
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

thread_local! {
    static DETAIL: RefCell<Option<BufferedDetail>> = const { RefCell::new(None) };
    static PARAMS_BASE: RefCell<Option<PathBuf>> = const { RefCell::new(None) };
    static NAV2_NOTES: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// Runs `f` (a parse) with relative `nav2_params` paths resolved against `base`.
pub fn with_params_base<T>(base: Option<&Path>, f: impl FnOnce() -> T) -> T {
    let old = PARAMS_BASE.with(|b| b.replace(base.map(Path::to_path_buf)));
    let out = f();
    PARAMS_BASE.with(|b| *b.borrow_mut() = old);
    out
}

/// Takes (and clears) the notes of the Nav2 parameter files read on this thread.
pub fn take_nav2_notes() -> Vec<String> {
    NAV2_NOTES.with(|n| std::mem::take(&mut *n.borrow_mut()))
}

/// Takes (and clears) the detail of the last buffered-spec error on this thread.
pub fn take_buffered_detail() -> Option<BufferedDetail> {
    DETAIL.with(|d| d.borrow_mut().take())
}

/// A reading error and, for a buffered spec, where it lies: what reading a buffered spec
/// returns, so the location travels with the error as a plain value.
struct Located<E> {
    error: E,
    detail: Option<BufferedDetail>,
}

impl<E: de::Error> Located<E> {
    /// An error serde locates by itself.
    fn plain(error: E) -> Self {
        Self {
            error,
            detail: None,
        }
    }

    /// An error at `inner_path` below `spec`, in the top-level entry at `at`.
    fn at(inner_path: impl Into<String>, at: Location, message: impl fmt::Display) -> Self {
        Self {
            error: E::custom(message),
            detail: Some(BufferedDetail {
                inner_path: inner_path.into(),
                at,
            }),
        }
    }

    /// The serde error, its detail handed to [`take_buffered_detail`] (serde's error type
    /// has no room for it; this is the one place it leaves the return value).
    fn into_serde(self) -> E {
        if let Some(detail) = self.detail {
            DETAIL.with(|d| *d.borrow_mut() = Some(detail));
        }
        self.error
    }
}

/// `deserialize_with` for `LocalizerEntry::spec` (an optional field: present means `Some`).
pub fn deserialize_some<'de, D: de::Deserializer<'de>>(
    d: D,
) -> Result<Option<LocalizerSpec>, D::Error> {
    deserialize(d).map(Some)
}

/// Reads one localizer spec mapping, tag first.
pub fn deserialize<'de, D: de::Deserializer<'de>>(d: D) -> Result<LocalizerSpec, D::Error> {
    d.deserialize_map(SpecVisitor)
}

struct SpecVisitor;

impl<'de> Visitor<'de> for SpecVisitor {
    type Value = LocalizerSpec;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "a localizer spec mapping with a `type` key ({})",
            LocalizerSpec::KINDS.join(", ")
        )
    }

    fn visit_map<M: MapAccess<'de>>(self, mut map: M) -> Result<LocalizerSpec, M::Error> {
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
                    );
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
        buffered(entries).map_err(Located::into_serde)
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
fn from_nav2_params<E: de::Error>(
    entries: &[(String, Spanned<serde_json::Value>)],
    file: &Spanned<serde_json::Value>,
) -> Result<LocalizerSpec, Located<E>> {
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
    let path = PARAMS_BASE.with(|b| match &*b.borrow() {
        Some(base) if Path::new(rel).is_relative() => base.join(rel),
        _ => PathBuf::from(rel),
    });
    let params = super::nav2_file::read_nav2_params(&path)
        .map_err(|e| Located::at("nav2_params", file_at, e))?;
    // The file's configuration, then the spec's own keys on top, read as `type: nav2_amcl`.
    let mut obj = match serde_json::to_value(&params.config) {
        Ok(serde_json::Value::Object(o)) => o,
        _ => {
            return Err(Located::plain(E::custom(
                "internal: a Nav2 config did not serialize to a mapping",
            )));
        }
    };
    for (k, v) in entries {
        if k != "type" && k != "nav2_params" {
            obj.insert(k.clone(), v.value.clone());
        }
    }
    let config: Nav2AmclConfig =
        typed(serde_json::Value::Object(obj)).map_err(|e| located(e, entries))?;
    NAV2_NOTES.with(|n| n.borrow_mut().extend(params.note_lines()));
    Ok(LocalizerSpec::Nav2Amcl(config))
}

/// Where a typed error lies: its inner path and the location of the top-level entry it
/// starts in.
fn located<E: de::Error>(
    e: PathError,
    entries: &[(String, Spanned<serde_json::Value>)],
) -> Located<E> {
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

fn buffered<E: de::Error>(
    entries: Vec<(String, Spanned<serde_json::Value>)>,
) -> Result<LocalizerSpec, Located<E>> {
    if let Some((_, file)) = entries.iter().find(|(k, _)| k == "nav2_params") {
        return from_nav2_params(&entries, file);
    }
    let Some(tag) = entries.iter().find(|(k, _)| k == "type").map(|(_, v)| v) else {
        return Err(Located::plain(E::missing_field("type")));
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
                Located::plain(E::custom(m))
            }
        });
    };
    let rest: serde_json::Map<_, _> = entries
        .iter()
        .filter(|(k, _)| k != "type")
        .map(|(k, v)| (k.clone(), v.value.clone()))
        .collect();
    typed_kind(kind, serde_json::Value::Object(rest)).map_err(|e| located(e, &entries))
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn buffered_error_records_the_inner_path_and_line() {
        let _ = take_buffered_detail();
        let text = "spec:\n  min_particles: 3\n  max_particles: lots\n  type: mcl\n";
        let e = serde_saphyr::from_str::<Entry>(text).unwrap_err();
        assert!(e.to_string().contains("expected usize"), "{e}");
        let d = take_buffered_detail().unwrap();
        assert_eq!(d.inner_path, "max_particles");
        assert_eq!(d.at.line(), 3);
        assert_eq!(take_buffered_detail(), None);
    }

    #[test]
    fn missing_type_is_refused() {
        let e = serde_saphyr::from_str::<Entry>("spec: {max_particles: 5}\n").unwrap_err();
        assert!(e.to_string().contains("missing field `type`"), "{e}");
    }
}
