//! The `localizers:` block: labels, one source per entry, and every built-in localizer's
//! parameters checked by the localizer itself ([`localizers::LocalizerSpec::validate`]), so
//! a value the localizer would refuse at build time is refused before the first simulation.

use crate::external::ExternalSpec;
use crate::spec::error::{At, SpecError, invalid};
use crate::spec::scenario::ScenarioSpec;

use super::common::is_valid_label;

/// Checks the scenario's localizer entries (none: the defaults, checked by a test).
pub(super) fn validate_localizers(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let none = At::default();
    let Some(ls) = &s.localizers else {
        return Ok(());
    };
    if ls.is_empty() {
        return Err(invalid(
            file,
            none,
            "localizers",
            "at least one localizer",
            "[]",
        ));
    }
    for (i, l) in ls.iter().enumerate() {
        if !is_valid_label(&l.name) {
            return Err(invalid(
                file,
                none,
                &format!("localizers[{i}].name"),
                "a label of letters, digits, `_`, `-`, `.`",
                format!("{:?}", l.name),
            ));
        }
        if l.pending.is_some() {
            return Err(invalid(
                file,
                none,
                &format!("localizers[{i}].spec"),
                "a localizer spec that reads (resolved by ScenarioSpec::resolve_localizers)",
                "a spec not yet resolved",
            ));
        }
        if l.source().is_none() {
            return Err(invalid(
                file,
                none,
                &format!("localizers[{i}]"),
                "exactly one of `spec` (a built-in localizer) and `external` (a process)",
                if l.spec.is_some() { "both" } else { "neither" },
            ));
        }
        if let Some(x) = &l.external {
            validate_external(x, i, file)?;
        }
        if ls[..i].iter().any(|o| o.name == l.name) {
            return Err(invalid(
                file,
                none,
                &format!("localizers[{i}].name"),
                "a name no other localizer of this scenario uses",
                format!("{:?} twice", l.name),
            ));
        }
        if let Some(spec) = &l.spec
            && let Err(e) = spec.validate()
        {
            // Located by the loader, which has the text (`spec::locate`).
            let (field, expected, found) = match e {
                ::localizers::LocalizerError::InvalidParameter {
                    name,
                    expected,
                    got,
                } => (format!("localizers[{i}].spec.{name}"), expected, got),
                other => (
                    format!("localizers[{i}].spec"),
                    "parameters the localizer accepts".to_string(),
                    other.to_string(),
                ),
            };
            return Err(invalid(file, none, &field, &expected, found));
        }
    }
    Ok(())
}

/// An external localizer's command names a program, and its time limits are in (0, 1 day].
fn validate_external(x: &ExternalSpec, i: usize, file: &str) -> Result<(), SpecError> {
    let none = At::default();
    if x.command.is_empty() || x.command[0].is_empty() {
        return Err(invalid(
            file,
            none,
            &format!("localizers[{i}].external.command"),
            "a program and its arguments, e.g. [python3, my_loc.py]",
            format!("{:?}", x.command),
        ));
    }
    for (key, v) in [
        ("timeout_s", x.timeout_s),
        ("startup_timeout_s", x.startup_timeout_s),
    ] {
        if !(v.is_finite() && v > 0.0 && v <= 86_400.0) {
            return Err(invalid(
                file,
                none,
                &format!("localizers[{i}].external.{key}"),
                "a time limit in (0, 86400] seconds",
                v.to_string(),
            ));
        }
    }
    Ok(())
}
