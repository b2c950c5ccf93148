//! Reading URDF XML as tolerantly as ROS does, and no more.
//!
//! urdfdom reads the URDF elements it knows and skips the rest; urdf-rs's serde mapping is
//! stricter (stray text `0` inside a `<geometry>` fails the whole file). So the XML is walked
//! here first, with its line numbers: the elements [`super::schema`] names are written out
//! again for urdf-rs, everything else is dropped, and whatever is dropped that is not a known
//! extension becomes a warning (once per kind, [`super::notes`]). The attributes the loader
//! uses are checked here too, by their line, so a malformed value is refused where it stands
//! instead of being reported without a place (or read as a default); leftover xacro is refused
//! only where it is used ([`super::xacro`]).

use quick_xml::Reader;
use quick_xml::escape::escape;
use quick_xml::events::{BytesStart, Event};

use super::error::UrdfError;
use super::notes::Notes;
use super::schema::{ChildRole, ValueKind, check_value, child_role, used_attribute};
use super::xacro::{is_xacro_element, leftover};

/// The URDF elements of a file, re-serialized, and what was left out of them.
#[derive(Debug)]
pub struct UrdfXml {
    /// XML with only the URDF elements and attributes, for urdf-rs.
    pub text: String,
    /// One line per kind of content that was ignored (`line N: ...`).
    pub warnings: Vec<String>,
}

/// An element still open during the walk.
struct Open {
    name: String,
    /// Whether it is a URDF element being written out.
    kept: bool,
}

/// Byte offset to 1-based line.
struct Lines(Vec<usize>);

impl Lines {
    fn new(text: &str) -> Lines {
        Lines(text.match_indices('\n').map(|(i, _)| i).collect())
    }

    fn at(&self, offset: usize) -> usize {
        self.0.partition_point(|&n| n < offset) + 1
    }
}

/// Walks `text` (see the module docs).
pub fn read_urdf_xml(text: &str, source_name: &str) -> Result<UrdfXml, UrdfError> {
    let lines = Lines::new(text);
    let mut reader = Reader::from_str(text);
    let mut out = String::with_capacity(text.len());
    let mut notes = Notes::default();
    let mut stack: Vec<Open> = Vec::new();
    loop {
        // Whitespace is its own text event, so this is where the next tag starts.
        let line = lines.at(reader.buffer_position() as usize);
        let event = reader.read_event().map_err(|e| UrdfError::Xml {
            source_name: source_name.to_string(),
            line: lines.at(reader.error_position() as usize),
            message: e.to_string(),
        })?;
        match event {
            Event::Start(e) => {
                let open = element(&e, &stack, line, source_name, &mut notes, &mut out)?;
                if open.kept {
                    out.push('>');
                }
                stack.push(open);
            }
            Event::Empty(e) => {
                let open = element(&e, &stack, line, source_name, &mut notes, &mut out)?;
                out.push_str(if open.kept { "/>" } else { "" });
            }
            Event::End(_) => {
                if let Some(open) = stack.pop().filter(|o| o.kept) {
                    out.push_str(&format!("</{}>", open.name));
                }
            }
            Event::Text(t) => {
                let t = t
                    .decode()
                    .map_or_else(|e| e.to_string(), |c| c.into_owned());
                stray_text(&t, &stack, line, &mut notes);
            }
            Event::CData(t) => {
                let t = String::from_utf8_lossy(&t).into_owned();
                stray_text(&t, &stack, line, &mut notes);
            }
            Event::GeneralRef(r) => {
                let t = format!("&{};", String::from_utf8_lossy(&r));
                stray_text(&t, &stack, line, &mut notes);
            }
            Event::Eof => break,
            // Comments, the declaration, processing instructions, a DOCTYPE: nothing URDF.
            _ => {}
        }
    }
    Ok(UrdfXml {
        text: out,
        warnings: notes.finish(),
    })
}

/// `robot/link/collision`, for messages.
fn path(stack: &[Open], name: &str) -> String {
    let mut p: Vec<&str> = stack.iter().map(|o| o.name.as_str()).collect();
    p.push(name);
    p.join("/")
}

/// Handles one start tag: decides whether it is kept, checks and writes its attributes (the
/// caller closes the tag).
fn element(
    e: &BytesStart<'_>,
    stack: &[Open],
    line: usize,
    source_name: &str,
    notes: &mut Notes,
    out: &mut String,
) -> Result<Open, UrdfError> {
    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let name = name.as_str();
    if is_xacro_element(name) {
        return Err(UrdfError::UnexpandedXacro {
            source_name: source_name.to_string(),
            line,
            snippet: format!("<{name}>"),
            place: format!("element {}", path(stack, name)),
        });
    }
    let (parent, parent_kept) = stack
        .last()
        .map_or(("", true), |o| (o.name.as_str(), o.kept));
    let role = child_role(parent, name);
    let kept = parent_kept && role == ChildRole::Keep;
    if parent_kept && role == ChildRole::Foreign {
        notes.warn(format!("element {parent}/{name}"), line, || {
            format!("ignored <{name}> inside <{parent}>: not URDF (urdfdom ignores it too)")
        });
    }
    if kept {
        out.push('<');
        out.push_str(name);
    }
    for attr in e.attributes().with_checks(false) {
        let attr = attr.map_err(|err| UrdfError::Xml {
            source_name: source_name.to_string(),
            line,
            message: err.to_string(),
        })?;
        let key = String::from_utf8_lossy(attr.key.as_ref()).into_owned();
        let value = attr
            .unescape_value()
            .map_err(|err| UrdfError::Xml {
                source_name: source_name.to_string(),
                line,
                message: format!("attribute {key}: {err}"),
            })?
            .into_owned();
        let used = kept.then(|| used_attribute(name, &key)).flatten();
        attribute(
            &path(stack, name),
            &key,
            &value,
            used,
            line,
            source_name,
            notes,
        )?;
        if kept {
            out.push_str(&format!(" {key}=\"{}\"", escape(value.as_str())));
        }
    }
    Ok(Open {
        name: name.to_string(),
        kept,
    })
}

/// Checks one attribute of the element at path `at`: leftover xacro is refused where the
/// loader uses the value (`used`) and a warning elsewhere; a used value must have its kind
/// ([`super::schema::check_value`]).
fn attribute(
    at: &str,
    key: &str,
    value: &str,
    used: Option<ValueKind>,
    line: usize,
    source_name: &str,
    notes: &mut Notes,
) -> Result<(), UrdfError> {
    if let Some(snippet) = leftover(value) {
        if used.is_some() {
            return Err(UrdfError::UnexpandedXacro {
                source_name: source_name.to_string(),
                line,
                snippet,
                place: format!("{at}@{key}"),
            });
        }
        notes.warn(format!("xacro {at}@{key}"), line, || {
            format!("ignored unexpanded xacro {snippet:?} in {at}@{key} (not read by this loader)")
        });
    }
    if let Some(kind) = used {
        check_value(kind, value).map_err(|expected| UrdfError::BadValue {
            source_name: source_name.to_string(),
            line,
            element: at.to_string(),
            attribute: key.to_string(),
            expected,
            found: value.to_string(),
        })?;
    }
    Ok(())
}

/// Text between tags: whitespace is layout; anything else is not URDF (no URDF element has
/// text content). Leftover xacro in it is never read either.
fn stray_text(t: &str, stack: &[Open], line: usize, notes: &mut Notes) {
    let trimmed = t.trim();
    if trimmed.is_empty() {
        return;
    }
    // Text begins right after the previous tag: its first non-blank character is lower.
    let line = line + t[..t.find(trimmed).unwrap_or(0)].matches('\n').count();
    let at = stack
        .iter()
        .map(|o| o.name.as_str())
        .collect::<Vec<_>>()
        .join("/");
    if let Some(snippet) = leftover(trimmed) {
        notes.warn(format!("xacro text {at}"), line, || {
            format!(
                "ignored unexpanded xacro {snippet:?} in the text of {at} (not read by this loader)"
            )
        });
    } else if stack.last().is_some_and(|o| o.kept) {
        let shown: String = trimmed.chars().take(40).collect();
        notes.warn(format!("text {at}"), line, || {
            format!("ignored stray text {shown:?} inside {at}: URDF elements have no text (urdfdom ignores it too)")
        });
    }
}
