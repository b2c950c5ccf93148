//! A parse error pointed at the scenario's text: the field's dotted path as a user reads it,
//! its line and column, and a message that names what was expected and what was found.

use super::error::SpecError;
use super::localizer_spec::BufferedDetail;

/// The error at `path` (serde's, `.value` of located fields included), first placed at
/// `at` (line, column), with `message`. A buffered localizer spec's error (`buffered`) knows
/// its inner path and the line of the entry it lies in; an unknown key is found by name on
/// the following lines; a terse scalar error names the scalar found.
pub(crate) fn parse_error(
    text: &str,
    file: &str,
    path: &str,
    at: (u64, u64),
    message: &str,
    buffered: Option<BufferedDetail>,
) -> SpecError {
    let mut message = strip_location_suffix(message).to_string();
    let (mut line, mut column) = at;
    let mut field = clean_path(path);
    if let Some(d) = buffered {
        field = format!("{field}.{}", d.inner_path);
        if d.at.line() > 0 {
            line = d.at.line();
            column = d.at.column();
        }
        let leaf = d.inner_path.rsplit('.').next().unwrap_or("");
        if d.inner_path.contains('.')
            && let Some((l, c)) = find_key(text, leaf, line)
        {
            line = l;
            column = c;
        }
    }
    // Inside an internally tagged enum (a localizer's `spec: {type: ...}`) serde buffers the
    // mapping and the location falls back to the mapping's start; an unknown key can still be
    // found by name on the following lines.
    if let Some(key) = unknown_key(&message)
        && !field.ends_with(key)
        && let Some((l, c)) = find_key(text, key, line)
    {
        line = l;
        column = c;
        field = format!("{field}.{key}");
    }
    if let Some(m) = explain_scalar(&message, text, line, column) {
        message = m;
    }
    SpecError::Parse {
        file: file.to_string(),
        line,
        column,
        field,
        message,
    }
}

/// The path rendered the way a user reads it: `task.kidnap_at_s`, `localizers[0].spec`,
/// without serde-saphyr's internal `.value` of a `Spanned` field.
fn clean_path(p: &str) -> String {
    let s = p
        .strip_suffix(".value")
        .unwrap_or(p)
        .replace(".value.", ".");
    if s.is_empty() { ".".into() } else { s }
}

/// serde-saphyr's message without its "line L column C: " prefix (we print our own).
pub(crate) fn bare_message(e: &serde_saphyr::Error) -> String {
    let m = e.without_snippet().to_string();
    if let Some(rest) = m.strip_prefix("line ")
        && let Some(idx) = rest.find(": ")
    {
        let head = &rest[..idx];
        if head
            .split(" column ")
            .all(|n| n.chars().all(|c| c.is_ascii_digit()))
        {
            return rest[idx + 2..].to_string();
        }
    }
    m
}

/// `m` without serde-saphyr's trailing " at line L, column C" (we print our own, and for a
/// buffered localizer spec it would name the wrong place).
fn strip_location_suffix(m: &str) -> &str {
    let mut m = m;
    while let Some(idx) = m.rfind(" at line ") {
        let tail = &m[idx + " at line ".len()..];
        let ok = tail.split_once(", column ").is_some_and(|(l, c)| {
            !l.is_empty()
                && l.chars().all(|ch| ch.is_ascii_digit())
                && !c.is_empty()
                && c.chars().all(|ch| ch.is_ascii_digit())
        });
        if !ok {
            break;
        }
        m = &m[..idx];
    }
    m
}

/// serde-saphyr's terse scalar errors ("invalid u64") say what was expected, not what was
/// found: name both, with the scalar read from the text at the error's location.
fn explain_scalar(message: &str, text: &str, line: u64, column: u64) -> Option<String> {
    let ty = message.strip_prefix("invalid ")?;
    let expected = match ty {
        "u8" | "u16" | "u32" | "u64" | "usize" => "an unsigned integer",
        "i8" | "i16" | "i32" | "i64" | "isize" => "an integer",
        "f32" | "f64" => "a number",
        "bool" => "true or false",
        _ => return None,
    };
    let l = text.lines().nth(line.checked_sub(1)? as usize)?;
    let rest: String = l.chars().skip(column.checked_sub(1)? as usize).collect();
    let token = rest.split([',', '}', ']', '#']).next().unwrap_or("").trim();
    Some(format!("expected {expected} ({ty}), found `{token}`"))
}

/// The key of an "unknown field `key`" message.
fn unknown_key(message: &str) -> Option<&str> {
    let rest = message.strip_prefix("unknown field `")?;
    rest.split('`').next()
}

/// The first `key:` at or after line `from` (1-based), as (line, column).
fn find_key(text: &str, key: &str, from: u64) -> Option<(u64, u64)> {
    text.lines()
        .enumerate()
        .skip(from.saturating_sub(1) as usize)
        .find_map(|(i, l)| {
            let pat = format!("{key}:");
            l.find(&pat)
                .filter(|&c| {
                    c == 0
                        || !l.as_bytes()[c - 1].is_ascii_alphanumeric()
                            && l.as_bytes()[c - 1] != b'_'
                })
                .map(|c| (i as u64 + 1, c as u64 + 1))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clean_path_drops_spanned_value() {
        assert_eq!(clean_path("duration_s.value"), "duration_s");
        assert_eq!(clean_path("route.waypoints.value.0"), "route.waypoints.0");
        assert_eq!(clean_path(""), ".");
    }
}
