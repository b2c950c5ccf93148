//! Values that parse but cannot run are refused here, before anything is simulated, with
//! the file, the line and the field. Two passes: [`validate_values`] needs nothing but the
//! file; [`validate_geometry`] checks poses and routes against the world's free space.

use serde_saphyr::Spanned;

use super::error::{At, SpecError, invalid};
use super::scenario::ScenarioSpec;
use super::types::{Seeding, TaskKind};

/// Default minimum kidnap distance when a kidnapped task names none, metres.
pub const DEFAULT_MIN_KIDNAP_DISTANCE_M: f64 = 3.0;

fn at<T>(s: &Spanned<T>) -> At {
    s.referenced.into()
}

/// True for a name usable as a path component and run key.
pub fn is_valid_label(s: &str) -> bool {
    !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.[]=,".contains(c))
        && s != "."
        && s != ".."
}

fn positive(file: &str, a: At, field: &str, v: f64) -> Result<(), SpecError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(file, a, field, "a finite value > 0", v.to_string()))
    }
}

fn rect_ok(file: &str, field: &str, r: [f64; 4]) -> Result<(), SpecError> {
    if r.iter().all(|v| v.is_finite()) && r[2] > r[0] && r[3] > r[1] {
        Ok(())
    } else {
        Err(invalid(
            file,
            At::default(),
            field,
            "[x0, y0, x1, y1] with x1 > x0 and y1 > y0",
            format!("{r:?}"),
        ))
    }
}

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
    if let Err(e) = s.lidar.validate(file) {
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
    if let Some(ls) = &s.localizers {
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
            if ls[..i].iter().any(|o| o.name == l.name) {
                return Err(invalid(
                    file,
                    none,
                    &format!("localizers[{i}].name"),
                    "a name no other localizer of this scenario uses",
                    format!("{:?} twice", l.name),
                ));
            }
        }
    }
    Ok(())
}

fn validate_route(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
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
        (Some(w), None) => {
            let need = if s.start.is_some() { 1 } else { 2 };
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
        }
        (None, Some(t)) => {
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
        }
    }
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
    )?;
    if let Some(p) = &s.start
        && !(p.value.x.is_finite() && p.value.y.is_finite() && p.value.yaw_deg.is_finite())
    {
        return Err(invalid(
            file,
            at(p),
            "start",
            "a finite pose",
            format!("{:?}", p.value),
        ));
    }
    Ok(())
}

/// A twin-pair seeding needs a real symmetry and at least one pair.
fn validate_seeding(file: &str, a: At, sd: Seeding) -> Result<(), SpecError> {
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

fn validate_task(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let t = &s.task;
    let dur = s.duration_s.value;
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
                none,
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

fn validate_events(s: &ScenarioSpec, file: &str) -> Result<(), SpecError> {
    let dur = s.duration_s.value;
    let mut people: Vec<&str> = Vec::new();
    let mut order: Vec<usize> = (0..s.events.len()).collect();
    order.sort_by(|&a, &b| s.events[a].at_s.value.total_cmp(&s.events[b].at_s.value));
    for i in order {
        let e = &s.events[i];
        let f = |name: &str| format!("events[{i}].{name}");
        if !(e.at_s.value.is_finite() && e.at_s.value >= 0.0 && e.at_s.value <= dur) {
            return Err(invalid(
                file,
                at(&e.at_s),
                &f("at_s"),
                format!("a time 0 <= t <= duration_s = {dur}"),
                e.at_s.value.to_string(),
            ));
        }
        let actions = [
            e.door.is_some(),
            e.person_appears.is_some(),
            e.person_leaves.is_some(),
        ];
        if actions.iter().filter(|&&a| a).count() != 1 {
            return Err(invalid(
                file,
                at(&e.at_s),
                &format!("events[{i}]"),
                "exactly one of `door`, `person_appears`, `person_leaves`",
                format!("{} of them", actions.iter().filter(|&&a| a).count()),
            ));
        }
        if e.door.is_some() != e.state.is_some() {
            return Err(invalid(
                file,
                at(&e.at_s),
                &f("state"),
                "`door` together with `state`",
                "only one of them",
            ));
        }
        if let Some(p) = &e.person_appears {
            if p.route.is_empty() {
                return Err(invalid(
                    file,
                    at(&e.at_s),
                    &f("person_appears.route"),
                    "at least one waypoint",
                    "[]",
                ));
            }
            positive(
                file,
                at(&e.at_s),
                &f("person_appears.speed_mps"),
                p.speed_mps,
            )?;
            if people.contains(&p.name.as_str()) {
                return Err(invalid(
                    file,
                    at(&e.at_s),
                    &f("person_appears.name"),
                    "a name not already present",
                    p.name.clone(),
                ));
            }
            people.push(&p.name);
        }
        if let Some(n) = &e.person_leaves {
            let Some(pos) = people.iter().position(|p| p == n) else {
                return Err(invalid(
                    file,
                    at(&e.at_s),
                    &f("person_leaves"),
                    "the name of a person who appeared earlier",
                    n.clone(),
                ));
            };
            people.remove(pos);
        }
    }
    Ok(())
}

/// What [`validate_geometry`] needs to know about the world.
pub trait FreeSpace {
    /// True when a disc of radius `clearance` at `(x, y)` touches no static obstacle and lies
    /// inside the map.
    fn is_free(&self, x: f64, y: f64, clearance: f64) -> bool;
    /// True when the map has a door with this id.
    fn has_door(&self, id: &str) -> bool;
}

/// Step along route segments when checking them, metres.
const SEGMENT_STEP_M: f64 = 0.02;

/// Checks poses and routes against the world: the start pose must leave room for the robot
/// (`robot_radius`), every waypoint segment must keep `robot_radius` from every wall and piece
/// of furniture (sampled every 2 cm: the robot could not drive it otherwise), people's routes
/// must not cross solids, and every door named must exist.
pub fn validate_geometry(
    s: &ScenarioSpec,
    file: &str,
    world: &dyn FreeSpace,
    robot_radius: f64,
) -> Result<(), SpecError> {
    if let Some(p) = &s.start
        && !world.is_free(p.value.x, p.value.y, robot_radius)
    {
        return Err(invalid(
            file,
            at(p),
            "start",
            format!("a pose with {robot_radius:.2} m of free space around it"),
            format!(
                "({}, {}) inside or touching an obstacle",
                p.value.x, p.value.y
            ),
        ));
    }
    if let Some(w) = &s.route.waypoints {
        let pts = &w.value;
        for (i, p) in pts.iter().enumerate() {
            if !world.is_free(p[0], p[1], 0.0) {
                return Err(invalid(
                    file,
                    at(w),
                    &format!("route.waypoints[{i}]"),
                    "a waypoint in free space",
                    format!("{p:?} inside an obstacle"),
                ));
            }
        }
        let mut segs: Vec<([f64; 2], [f64; 2], usize)> = pts
            .windows(2)
            .enumerate()
            .map(|(i, w)| (w[0], w[1], i))
            .collect();
        if let Some(p) = &s.start {
            segs.insert(0, ([p.value.x, p.value.y], pts[0], usize::MAX));
        }
        for (a, b, i) in segs {
            if let Some(hit) = first_blocked(world, a, b, robot_radius) {
                let field = if i == usize::MAX {
                    "route.waypoints[0]".to_string()
                } else {
                    format!("route.waypoints[{}]", i + 1)
                };
                return Err(invalid(
                    file,
                    at(w),
                    &field,
                    "a straight segment from the previous point through free space",
                    format!(
                        "{a:?} -> {b:?} passes through a wall or obstacle near ({:.2}, {:.2})",
                        hit[0], hit[1]
                    ),
                ));
            }
        }
    }
    for (i, e) in s.events.iter().enumerate() {
        if let Some(d) = &e.door
            && !world.has_door(d)
        {
            return Err(invalid(
                file,
                at(&e.at_s),
                &format!("events[{i}].door"),
                "a door of the map",
                d.clone(),
            ));
        }
        if let Some(p) = &e.person_appears {
            for (j, w) in p.route.windows(2).enumerate() {
                if let Some(hit) = first_blocked(world, w[0], w[1], 0.0) {
                    return Err(invalid(
                        file,
                        at(&e.at_s),
                        &format!("events[{i}].person_appears.route[{}]", j + 1),
                        "a route through free space",
                        format!("blocked near ({:.2}, {:.2})", hit[0], hit[1]),
                    ));
                }
            }
        }
    }
    for (field, doors) in [
        ("doors", &s.doors),
        ("localizer_map.doors", &s.localizer_map.doors),
    ] {
        if let Some(id) = doors.keys().find(|id| !world.has_door(id)) {
            return Err(invalid(
                file,
                At::default(),
                &format!("{field}.{id}"),
                "a door of the map",
                id.clone(),
            ));
        }
    }
    Ok(())
}

/// The first sampled point of segment `a -> b` that is not free, if any.
fn first_blocked(
    world: &dyn FreeSpace,
    a: [f64; 2],
    b: [f64; 2],
    clearance: f64,
) -> Option<[f64; 2]> {
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    let n = (len / SEGMENT_STEP_M).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let u = k as f64 / n as f64;
            [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]
        })
        .find(|p| !world.is_free(p[0], p[1], clearance))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 10 x 10 m box with a wall at x = 5 from y = 0 to 6 and a door `d`.
    struct Boxed;
    impl FreeSpace for Boxed {
        fn is_free(&self, x: f64, y: f64, c: f64) -> bool {
            let inside = x - c > 0.0 && x + c < 10.0 && y - c > 0.0 && y + c < 10.0;
            let wall = (x - 5.0).abs() < 0.05 + c && y < 6.0 + c;
            inside && !wall
        }
        fn has_door(&self, id: &str) -> bool {
            id == "d"
        }
    }

    fn spec(extra: &str, task: &str) -> ScenarioSpec {
        let text = format!(
            "name: v\nduration_s: 30\nroute:\n  waypoints: [[1, 1], [4, 1], [4, 8]]\ntask:\n{task}\n{extra}"
        );
        ScenarioSpec::from_yaml_str(&text, "v.yaml").unwrap()
    }

    fn check(s: &ScenarioSpec) -> Result<(), SpecError> {
        validate_values(s, "v.yaml")?;
        validate_geometry(s, "v.yaml", &Boxed, 0.2)
    }

    #[test]
    fn a_sane_scenario_passes() {
        check(&spec("", "  type: tracking")).unwrap();
        check(&spec(
            "",
            "  type: kidnapped\n  kidnap_at_s: 10\n  min_distance_m: 2",
        ))
        .unwrap();
    }

    #[test]
    fn negative_duration_is_refused_with_its_line() {
        let mut s = spec("", "  type: tracking");
        s.duration_s.value = -5.0;
        let e = check(&s).unwrap_err();
        assert_eq!(e.field(), Some("duration_s"));
        assert_eq!(e.line(), Some(2));
    }

    #[test]
    fn kidnap_after_the_end_is_refused() {
        let s = spec("", "  type: kidnapped\n  kidnap_at_s: 45");
        let e = check(&s).unwrap_err();
        assert_eq!(e.field(), Some("task.kidnap_at_s"), "{e}");
        assert_eq!(e.line(), Some(7), "{e}");
        assert!(e.to_string().contains("duration_s = 30"), "{e}");
        let s = spec("", "  type: kidnapped\n  kidnap_window_s: [20, 31]");
        assert_eq!(check(&s).unwrap_err().field(), Some("task.kidnap_window_s"));
    }

    #[test]
    fn twin_seedings_parse_and_impossible_ones_are_refused_with_their_line() {
        let ok = spec(
            "",
            "  type: global\n  seeding: {translated_pairs: {dx: 8.0, particles: 100}}",
        );
        check(&ok).unwrap();
        assert_eq!(
            ok.task.seeding.unwrap().value,
            Seeding::TranslatedPairs {
                dx: 8.0,
                dy: 0.0,
                particles: 100
            }
        );
        let zero = spec(
            "",
            "  type: global\n  seeding: {translated_pairs: {dx: 0, dy: 0, particles: 100}}",
        );
        let e = check(&zero).unwrap_err();
        assert_eq!(e.field(), Some("task.seeding.translated_pairs"), "{e}");
        assert_eq!(e.line(), Some(7), "{e}");
        let one = spec(
            "",
            "  type: global\n  seeding:\n    mirrored_pairs: {axis_x: 6, particles: 1}",
        );
        let e = check(&one).unwrap_err();
        assert_eq!(
            e.field(),
            Some("task.seeding.mirrored_pairs.particles"),
            "{e}"
        );
        assert!(e.line().is_some_and(|l| (7..=8).contains(&l)), "{e}");
        let tracking = spec(
            "",
            "  type: tracking\n  seeding: {translated_pairs: {dx: 8, particles: 10}}",
        );
        assert_eq!(check(&tracking).unwrap_err().field(), Some("task.seeding"));
    }

    #[test]
    fn kidnap_fields_on_a_tracking_task_are_refused() {
        let s = spec("", "  type: tracking\n  kidnap_at_s: 5");
        assert_eq!(check(&s).unwrap_err().field(), Some("task.kidnap_at_s"));
    }

    #[test]
    fn route_through_a_wall_is_refused() {
        let mut s = spec("", "  type: tracking");
        s.route.waypoints.as_mut().unwrap().value = vec![[1.0, 1.0], [8.0, 1.0]];
        let e = check(&s).unwrap_err();
        assert_eq!(e.field(), Some("route.waypoints[1]"), "{e}");
        assert_eq!(e.line(), Some(4), "{e}");
        assert!(e.to_string().contains("near (4.7"), "{e}");
    }

    #[test]
    fn start_inside_a_wall_is_refused() {
        let s = spec("start: {x: 5.0, y: 2.0}\n", "  type: tracking");
        let e = check(&s).unwrap_err();
        assert_eq!(e.field(), Some("start"), "{e}");
        assert_eq!(e.line(), Some(7), "{e}");
    }

    #[test]
    fn unknown_door_and_orphan_person_leaves_are_refused() {
        let s = spec(
            "events:\n  - {at_s: 3, door: nope, state: closed}\n",
            "  type: tracking",
        );
        assert_eq!(check(&s).unwrap_err().field(), Some("events[0].door"));
        let s = spec(
            "events:\n  - {at_s: 3, person_leaves: bob}\n",
            "  type: tracking",
        );
        assert_eq!(
            check(&s).unwrap_err().field(),
            Some("events[0].person_leaves")
        );
        let s = spec(
            "events:\n  - {at_s: 31, door: d, state: open}\n",
            "  type: tracking",
        );
        assert_eq!(check(&s).unwrap_err().field(), Some("events[0].at_s"));
    }
}
