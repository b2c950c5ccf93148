//! The task section: tracking, global (with twin-pair seeding) or kidnapped.

use crate::results::TaskKind;
use crate::spec::error::{At, SpecError, invalid};
use crate::spec::scenario::ScenarioSpec;
use crate::spec::types::{Seeding, TaskSpec};

use super::common::at;

/// A twin-pair seeding needs a real symmetry and at least one pair.
pub(super) fn validate_seeding(file: &str, a: At, sd: Seeding) -> Result<(), SpecError> {
    let pairs_ok = |field: &str, particles: u32| {
        if particles >= 2 {
            Ok(())
        } else {
            Err(invalid(
                file,
                a,
                field,
                "at least 2 particles (one pair)",
                particles.to_string(),
            ))
        }
    };
    match sd {
        Seeding::Uniform => Ok(()),
        Seeding::MirroredPairs { axis_x, particles } => {
            if !axis_x.is_finite() {
                return Err(invalid(
                    file,
                    a,
                    "task.seeding.mirrored_pairs.axis_x",
                    "a finite x, metres",
                    axis_x.to_string(),
                ));
            }
            pairs_ok("task.seeding.mirrored_pairs.particles", particles)
        }
        Seeding::TranslatedPairs { dx, dy, particles } => {
            if !(dx.is_finite() && dy.is_finite() && (dx != 0.0 || dy != 0.0)) {
                return Err(invalid(
                    file,
                    a,
                    "task.seeding.translated_pairs",
                    "a finite, non-zero shift (dx, dy), metres",
                    format!("({dx}, {dy})"),
                ));
            }
            pairs_ok("task.seeding.translated_pairs.particles", particles)
        }
    }
}

/// The task's times, distances and seeding fit the run.
pub(super) fn validate_task(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let t = &s.task;
    let none = At::default();
    if !(t.initial_sigma_xy_m.is_finite() && t.initial_sigma_xy_m >= 0.0) {
        return Err(invalid(
            file,
            none,
            "task.initial_sigma_xy_m",
            "a sigma >= 0 m",
            t.initial_sigma_xy_m.to_string(),
        ));
    }
    if !(t.initial_sigma_yaw_deg.is_finite() && t.initial_sigma_yaw_deg >= 0.0) {
        return Err(invalid(
            file,
            none,
            "task.initial_sigma_yaw_deg",
            "a sigma >= 0 deg",
            t.initial_sigma_yaw_deg.to_string(),
        ));
    }
    let only_for = |present: bool, field: &str, kind: &str| {
        if present {
            Err(invalid(
                file,
                none,
                field,
                format!("no `{field}` unless task.type is {kind}"),
                format!("{:?}", t.kind),
            ))
        } else {
            Ok(())
        }
    };
    if t.kind != TaskKind::Global {
        only_for(t.seeding.is_some(), "task.seeding", "global")?;
    }
    if let Some(sd) = &t.seeding {
        validate_seeding(file, at(sd), sd.value)?;
    }
    if t.kind != TaskKind::Kidnapped {
        only_for(t.kidnap_at_s.is_some(), "task.kidnap_at_s", "kidnapped")?;
        only_for(
            t.kidnap_window_s.is_some(),
            "task.kidnap_window_s",
            "kidnapped",
        )?;
        only_for(
            t.min_distance_m.is_some(),
            "task.min_distance_m",
            "kidnapped",
        )?;
        return Ok(());
    }
    validate_kidnap(t, s.duration_s.value, file)
}

/// A kidnapped task: exactly one of a kidnap time and a window, inside the run, and a
/// distance >= 0.
fn validate_kidnap(t: &TaskSpec, dur: f64, file: &str) -> Result<(), SpecError> {
    match (&t.kidnap_at_s, &t.kidnap_window_s) {
        (Some(k), None) => {
            if !(k.value.is_finite() && k.value > 0.0 && k.value < dur) {
                return Err(invalid(
                    file,
                    at(k),
                    "task.kidnap_at_s",
                    format!("a time inside the run, 0 < t < duration_s = {dur}"),
                    k.value.to_string(),
                ));
            }
        }
        (None, Some(w)) => {
            let [a, b] = w.value;
            if !(a.is_finite() && b.is_finite() && a > 0.0 && a <= b && b < dur) {
                return Err(invalid(
                    file,
                    at(w),
                    "task.kidnap_window_s",
                    format!("[a, b] with 0 < a <= b < duration_s = {dur}"),
                    format!("[{a}, {b}]"),
                ));
            }
        }
        _ => {
            return Err(invalid(
                file,
                At::default(),
                "task",
                "exactly one of `kidnap_at_s` and `kidnap_window_s` for a kidnapped task",
                if t.kidnap_at_s.is_some() {
                    "both"
                } else {
                    "neither"
                },
            ));
        }
    }
    if let Some(d) = &t.min_distance_m
        && !(d.value.is_finite() && d.value >= 0.0)
    {
        return Err(invalid(
            file,
            at(d),
            "task.min_distance_m",
            "a distance >= 0 m",
            d.value.to_string(),
        ));
    }
    Ok(())
}
