//! [`validate_values`]: the pass that needs nothing but the file.

use super::events::validate_events;
use super::localizer_entries::validate_localizers;
use super::route::validate_route;
use super::task::validate_task;
use crate::spec::error::{At, SpecError, invalid};
use crate::spec::scenario::ScenarioSpec;

use super::common::{at, is_valid_label, positive, rect_ok};

/// Checks every value that can be checked without the world.
pub fn validate_values(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let none = At::default();
    if !is_valid_label(&s.name) || s.name.contains(['[', ']', '=', ',']) {
        return Err(invalid(
            file,
            none,
            "name",
            "a name of letters, digits, `_`, `-`, `.`",
            format!("{:?}", s.name),
        ));
    }
    if s.trials.value == 0 {
        return Err(invalid(file, at(&s.trials), "trials", "at least 1", "0"));
    }
    let dur = s.duration_s.value;
    positive(file, at(&s.duration_s), "duration_s", dur)?;
    validate_route(s, file)?;
    validate_task(s, file)?;
    validate_events(s, file)?;
    // Above 0.02 s the fastest approach per step (robot 2 m/s head-on to a person at 1.3 m/s)
    // outruns the world's 8 cm speculative-contact margin; the 1 ms floor keeps a typo from
    // making every run 20x slower.
    let dt = s.physics.dt_s.value;
    if !(dt.is_finite() && (0.001..=0.02).contains(&dt)) {
        return Err(invalid(
            file,
            at(&s.physics.dt_s),
            "physics.dt_s",
            "a physics step in [0.001, 0.02] seconds",
            dt.to_string(),
        ));
    }
    validate_sensing_and_robot(s, file)?;
    validate_areas_and_criterion(s, file)?;
    validate_localizers(s, file)?;
    Ok(())
}

/// The LiDAR, the crowd's speed and the odometry's calibration.
fn validate_sensing_and_robot(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let none = At::default();
    if let Err(e) = s.lidar.to_world().validate(file) {
        return Err(invalid(file, none, "lidar", "a valid LiDAR", e.to_string()));
    }
    positive(file, none, "crowd.speed_mps", s.crowd.speed_mps)?;
    positive(
        file,
        none,
        "odometry.wheel_radius_factor",
        s.odometry.wheel_radius_factor,
    )?;
    positive(
        file,
        none,
        "odometry.wheel_separation_factor",
        s.odometry.wheel_separation_factor,
    )?;
    if s.odometry.ticks_per_rev == 0 {
        return Err(invalid(
            file,
            none,
            "odometry.ticks_per_rev",
            "at least 1",
            "0",
        ));
    }
    Ok(())
}

/// Friction zones and regions are rectangles, frictions >= 0, the localizer's map
/// resolution and the localized criterion positive.
fn validate_areas_and_criterion(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let none = At::default();
    for (i, z) in s.friction_zones.iter().enumerate() {
        rect_ok(file, &format!("friction_zones[{i}].rect"), z.rect)?;
        if !(z.friction.is_finite() && z.friction >= 0.0) {
            return Err(invalid(
                file,
                none,
                &format!("friction_zones[{i}].friction"),
                "a friction coefficient >= 0",
                z.friction.to_string(),
            ));
        }
    }
    positive(
        file,
        none,
        "localizer_map.resolution_m",
        s.localizer_map.resolution_m,
    )?;
    for (i, r) in s.regions.iter().enumerate() {
        rect_ok(file, &format!("regions[{i}].rect"), r.rect)?;
    }
    let c = &s.criterion;
    positive(
        file,
        none,
        "criterion.max_position_error_m",
        c.max_position_error_m,
    )?;
    positive(
        file,
        none,
        "criterion.max_heading_error_deg",
        c.max_heading_error_deg,
    )?;
    positive(file, none, "criterion.hold_s", c.hold_s)?;
    Ok(())
}
