//! The route a trial drives: its start pose (given, jittered, or drawn), its path (waypoints,
//! looped or not, or a random tour), and the follower's limits from the scenario.

use rand::RngExt;
use rand_xoshiro::Xoshiro256PlusPlus;
use world::NavGrid;
use world::Pose2;

use crate::runner::prepare::SimError;
use crate::spec::{Route, Scenario};

/// Laps of a looped route at most, whatever its length.
const MAX_LAPS: usize = 10_000;

/// The start pose and the path of a trial. A given start is moved within its jitter by
/// `start_rng` (a stream of its own, made only when there is a jitter, so that other
/// scenarios' streams are unchanged); a random tour draws from `route_rng`.
pub(super) fn plan_route(
    s: &Scenario,
    nav: &NavGrid,
    reach: f64,
    start_rng: impl FnOnce() -> Xoshiro256PlusPlus,
    route_rng: &mut Xoshiro256PlusPlus,
) -> Result<(Pose2, Vec<(f64, f64)>), SimError> {
    let given_start = s.start.as_ref().map(|sp| {
        let (x, y, yaw) = if sp.jitter_xy_m > 0.0 || sp.jitter_yaw_deg > 0.0 {
            let mut rng = start_rng();
            sp.jittered([rng.random(), rng.random(), rng.random()])
        } else {
            (sp.x, sp.y, sp.yaw_deg.to_radians())
        };
        Pose2::new(x, y, yaw)
    });
    match &s.route {
        Route::Waypoints(pts) => {
            // Without a start, the robot stands on the first waypoint facing the second
            // (validation requires two waypoints then).
            let start = match (given_start, pts.as_slice()) {
                (Some(p), _) => p,
                (None, [a, b, ..]) => Pose2::new(a.0, a.1, (b.1 - a.1).atan2(b.0 - a.0)),
                (None, _) => {
                    return Err(SimError::Setup(
                        "a route of fewer than two waypoints needs a start".into(),
                    ));
                }
            };
            Ok((start, pts.clone()))
        }
        Route::RandomTour { goals, clearance_m } => {
            let r = clearance_m.max(reach);
            let tour = robots::random_tour(nav, r, *goals, given_start, route_rng)?;
            Ok((tour.start, tour.waypoints))
        }
    }
}

/// A looped route is the waypoint list repeated for as long as the run could drive it.
pub(super) fn looped(s: &Scenario, path: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if !s.looped || path.len() < 2 {
        return path;
    }
    let lap: f64 = path
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum::<f64>()
        + (path[0].0 - path[path.len() - 1].0).hypot(path[0].1 - path[path.len() - 1].1);
    let laps = ((s.limits.max_speed_mps * s.duration_s) / lap.max(0.1)).ceil() as usize + 1;
    path.iter()
        .copied()
        .cycle()
        .take(path.len() * laps.min(MAX_LAPS))
        .collect()
}

/// The route follower's limits: the scenario's speed, acceleration and turn rate, braking at
/// least 1 m/s^2 and turning up at least 3 rad/s^2 so the follower can always stop and turn.
pub(super) fn follower_config(s: &Scenario) -> robots::FollowerConfig {
    let l = &s.limits;
    robots::FollowerConfig {
        max_speed: l.max_speed_mps,
        max_accel: l.max_accel_mps2,
        max_decel: l.max_accel_mps2.max(1.0),
        max_yaw_rate: l.max_omega_radps,
        max_yaw_accel: (2.0 * l.max_omega_radps).max(3.0),
        ..robots::FollowerConfig::default()
    }
}
