//! The route section: waypoints or a random tour, with their values, the speed limits and
//! the start pose.

use serde_saphyr::Spanned;

use crate::spec::error::{At, SpecError, invalid};
use crate::spec::scenario::ScenarioSpec;
use crate::spec::types::{RandomTourSpec, RouteSpec};

use super::common::{at, positive};

/// Exactly one of `waypoints` and `random_tour`, with sane values; positive limits; a finite
/// start with bounded jitter. Errors come in that order.
pub(super) fn validate_route(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let r = &s.route;
    match (&r.waypoints, &r.random_tour) {
        (Some(_), Some(_)) | (None, None) => {
            return Err(invalid(
                file,
                At::default(),
                "route",
                "exactly one of `waypoints` and `random_tour`",
                if r.waypoints.is_some() {
                    "both"
                } else {
                    "neither"
                },
            ));
        }
        (Some(w), None) => validate_waypoints(w, s.start.is_some(), file)?,
        (None, Some(t)) => validate_random_tour(t, file)?,
    }
    validate_limits(r, file)?;
    validate_start(s, file)
}

/// Enough waypoints (two, or one after a given start), all finite.
fn validate_waypoints(
    w: &Spanned<Vec<[f64; 2]>>,
    has_start: bool,
    file: &str,
) -> Result<(), SpecError> {
    let need = if has_start { 1 } else { 2 };
    if w.value.len() < need {
        return Err(invalid(
            file,
            at(w),
            "route.waypoints",
            format!("at least {need} waypoints"),
            w.value.len().to_string(),
        ));
    }
    if let Some(p) = w
        .value
        .iter()
        .find(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(invalid(
            file,
            at(w),
            "route.waypoints",
            "finite coordinates",
            format!("{p:?}"),
        ));
    }
    Ok(())
}

/// At least one goal and a clearance >= 0.
fn validate_random_tour(t: &RandomTourSpec, file: &str) -> Result<(), SpecError> {
    if t.goals == 0 {
        return Err(invalid(
            file,
            At::default(),
            "route.random_tour.goals",
            "at least 1",
            "0",
        ));
    }
    if !(t.clearance_m.is_finite() && t.clearance_m >= 0.0) {
        return Err(invalid(
            file,
            At::default(),
            "route.random_tour.clearance_m",
            "a clearance >= 0 m",
            t.clearance_m.to_string(),
        ));
    }
    Ok(())
}

/// The follower's speed, acceleration and turn-rate limits, each positive.
fn validate_limits(r: &RouteSpec, file: &str) -> Result<(), SpecError> {
    positive(
        file,
        at(&r.max_speed_mps),
        "route.max_speed_mps",
        r.max_speed_mps.value,
    )?;
    positive(
        file,
        at(&r.max_accel_mps2),
        "route.max_accel_mps2",
        r.max_accel_mps2.value,
    )?;
    positive(
        file,
        at(&r.max_omega_radps),
        "route.max_omega_radps",
        r.max_omega_radps.value,
    )
}

/// A given start is finite, with its jitter within bounds.
fn validate_start(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let Some(p) = &s.start else {
        return Ok(());
    };
    if !(p.value.x.is_finite() && p.value.y.is_finite() && p.value.yaw_deg.is_finite()) {
        return Err(invalid(
            file,
            at(p),
            "start",
            "a finite pose",
            format!("{:?}", p.value),
        ));
    }
    for (key, v, max) in [
        ("start.jitter_xy_m", p.value.jitter_xy_m, 10.0),
        ("start.jitter_yaw_deg", p.value.jitter_yaw_deg, 180.0),
    ] {
        if !(v.is_finite() && (0.0..=max).contains(&v)) {
            return Err(invalid(
                file,
                at(p),
                key,
                format!("a jitter in [0, {max}]"),
                v.to_string(),
            ));
        }
    }
    Ok(())
}
