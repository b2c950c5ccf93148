//! The world/robot stepping loop: simulate one (scenario, trial) into a [`SensorLog`].
//!
//! Per physics step (the world's `dt`, 20 ms by default): due events (doors, people, the
//! kidnap) are applied, a scan is recorded when a scan period starts, the robots crate's
//! route `Driver` (pure pursuit from the TRUE pose at 50 Hz, so the route is the same for every
//! localizer) sets the twist, then `robot.pre_step`, `world.step`, `robot.post_step`. Every
//! random stream is seeded by [`derive_seed`] from the master seed, the scenario, the trial
//! and a purpose: `world` (people), `lidar` (noise), `route` (random tour and start), `kidnap`
//! (time and target), `init` (initial belief).

use std::sync::Arc;

use localizers::{Initialization, Pose2 as LPose, SensorMount};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use robots::Robot;
use world::{Behaviour, CrowdSpec as WorldCrowd, NavGrid, PersonId, PersonSpec};
use world::{Pose2, World, WorldConfig};

use super::detour::{BLOCKED_HORIZON_M, DETOUR_AFTER_BACK_OFFS, detour_route, path_blocked_ahead};
use super::rejoin::rejoin_route;
use super::seeding::{mirrored_pairs, translated_pairs};
use crate::log::{LogEvent, SensorLog, StartBelief, Tick};
use crate::seed::derive_seed;
use crate::spec::load::LoadedScenario;
use crate::spec::validate::DEFAULT_MIN_KIDNAP_DISTANCE_M;
use crate::spec::{Seeding, TaskKind};

/// Control rate of the route follower, Hz.
const CONTROL_HZ: f64 = 50.0;
/// Extra clearance around the footprint for random starts, goals and kidnap targets, metres.
pub(super) const PLACEMENT_MARGIN_M: f64 = 0.1;

use super::prepare::{Prepared, SimError, to_localizer_grid};

fn lpose(p: Pose2) -> LPose {
    LPose::new(p.x, p.y, p.yaw)
}

fn gaussian(rng: &mut Xoshiro256PlusPlus) -> f64 {
    // Box-Muller; 1 - u keeps the logarithm finite.
    let u: f64 = rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * (1.0 - u).ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// A uniformly drawn cell centre where a disc of `r` fits, with a uniform heading.
fn random_free_pose(nav: &NavGrid, r: f64, rng: &mut Xoshiro256PlusPlus) -> Option<Pose2> {
    let cells = nav.passable_cells(r);
    if cells.is_empty() {
        return None;
    }
    let (cx, cy) = cells[rng.random_range(0..cells.len())];
    let (x, y) = nav.center(cx, cy);
    Some(Pose2::new(
        x,
        y,
        rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
    ))
}

/// Draws a start (unless `fixed`) and a tour through `goals` goals drawn in the start's own
/// connected free region ([`NavGrid::region`] at clearance `r`), so every goal is reachable
/// by construction. A drawn start whose region is a pocket (smaller than [`MIN_REGION_M2`]
/// m^2, behind furniture) is drawn again, up to [`START_DRAWS`] times: the harness must not
/// hand a localizer a failed simulation. A fixed start in such a pocket is refused before
/// anything runs ([`tour_region_cells`], called by `prepare`).
fn random_tour(
    nav: &NavGrid,
    r: f64,
    goals: u32,
    fixed: Option<Pose2>,
    rng: &mut Xoshiro256PlusPlus,
) -> Result<(Pose2, Vec<(f64, f64)>), SimError> {
    let draws = if fixed.is_some() { 1 } else { START_DRAWS };
    let mut last = None;
    for _ in 0..draws {
        let start = match fixed {
            Some(p) => p,
            None => random_free_pose(nav, r, rng)
                .ok_or_else(|| SimError::Setup("no free start pose for the random tour".into()))?,
        };
        last = Some(start);
        let region = tour_region_cells(nav, (start.x, start.y), r);
        if region_too_small(nav, region.len()) {
            continue;
        }
        let mut path = Vec::new();
        let mut at = (start.x, start.y);
        for _ in 0..goals {
            // The planner's string pulling may cut corners the 4-connected region does not;
            // a goal it cannot plan to is drawn again (never seen in the Apartment).
            let mut leg = None;
            for _ in 0..50 {
                let (cx, cy) = region[rng.random_range(0..region.len())];
                if let Some(l) = world::people::plan_path(nav, at, nav.center(cx, cy), r) {
                    leg = Some(l);
                    break;
                }
            }
            let Some(leg) = leg else {
                return Err(SimError::Setup(format!(
                    "no goal of the random tour could be planned to from ({:.2}, {:.2}), start \
                     ({:.2}, {:.2})",
                    at.0, at.1, start.x, start.y
                )));
            };
            at = *leg.last().unwrap_or(&at);
            path.extend(leg);
        }
        return Ok((start, path));
    }
    let at = last.map_or(String::new(), |p| {
        format!(", the last at ({:.2}, {:.2})", p.x, p.y)
    });
    Err(SimError::Setup(format!(
        "every one of {draws} start pose(s) of the random tour lies in a pocket of less than \
         {MIN_REGION_M2} m^2 of free space at clearance {r:.2} m{at}"
    )))
}

/// The cells of the free region a random tour from `start` can drive at clearance `r`: the
/// region of the start's cell, or, where the tour's clearance does not fit there (it may be
/// wider than the robot), of the nearest cell within 4 cells where it does, as the planner
/// snaps its start; empty when there is none.
pub fn tour_region_cells(nav: &NavGrid, start: (f64, f64), r: f64) -> Vec<(usize, usize)> {
    let Some((cx, cy)) = nav.cell(start.0, start.1) else {
        return Vec::new();
    };
    let mut best: Option<(usize, (usize, usize))> = None;
    for dy in -4i64..=4 {
        for dx in -4i64..=4 {
            let (x, y) = (cx as i64 + dx, cy as i64 + dy);
            if x < 0 || y < 0 || x as usize >= nav.width || y as usize >= nav.height {
                continue;
            }
            let d = (dx * dx + dy * dy) as usize;
            if nav.passable(x as usize, y as usize, r) && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, (x as usize, y as usize)));
            }
        }
    }
    best.map_or_else(Vec::new, |(_, (x, y))| nav.region(x, y, r))
}

/// The smallest free region a random tour is drawn in, m^2: a smaller one is a pocket behind
/// furniture, not somewhere to drive.
pub const MIN_REGION_M2: f64 = 1.0;

/// The area of `cells` cells of `nav`, m^2.
pub fn region_area_m2(nav: &NavGrid, cells: usize) -> f64 {
    cells as f64 * nav.resolution * nav.resolution
}

/// Whether a region of `cells` cells of `nav` is below [`MIN_REGION_M2`].
pub fn region_too_small(nav: &NavGrid, cells: usize) -> bool {
    region_area_m2(nav, cells) < MIN_REGION_M2
}

/// Start poses drawn for a random tour before giving up.
const START_DRAWS: usize = 20;

/// The kidnap time of a trial: fixed, or uniform in the window (seeded by `kidnap`).
pub fn kidnap_time(sc: &LoadedScenario, rng: &mut Xoshiro256PlusPlus) -> Option<f64> {
    let t = &sc.spec.task;
    if t.kind != TaskKind::Kidnapped {
        return None;
    }
    match (&t.kidnap_at_s, &t.kidnap_window_s) {
        (Some(k), _) => Some(k.value),
        (None, Some(w)) => Some(w.value[0] + rng.random::<f64>() * (w.value[1] - w.value[0])),
        _ => None,
    }
}

/// Simulates trial `trial` of a prepared scenario into a sensor log.
pub fn simulate(p: &Prepared, master_seed: u64, trial: u32) -> Result<SensorLog, SimError> {
    let s = &p.scenario.spec;
    let name = s.name.as_str();
    let seed_name = p.scenario.seed_name.as_str();
    let seed = |purpose: &str| derive_seed(master_seed, seed_name, trial, purpose);
    let mut route_rng = Xoshiro256PlusPlus::seed_from_u64(seed("route"));
    let mut lidar_rng = Xoshiro256PlusPlus::seed_from_u64(seed("lidar"));
    let mut kidnap_rng = Xoshiro256PlusPlus::seed_from_u64(seed("kidnap"));
    let mut init_rng = Xoshiro256PlusPlus::seed_from_u64(seed("init"));
    let mut glitch_rng = Xoshiro256PlusPlus::seed_from_u64(seed("glitch"));

    let mut world = World::new(
        &p.map,
        WorldConfig {
            seed: seed("world"),
            dt: s.physics.dt_s.value,
            ..WorldConfig::default()
        },
    )?;
    for (id, st) in &s.doors {
        world.set_door(id, st.is_open())?;
    }
    let overrides: Vec<(String, bool)> = s
        .localizer_map
        .doors
        .iter()
        .map(|(k, v)| (k.clone(), v.is_open()))
        .collect();
    let map = Arc::new(to_localizer_grid(
        &world.rasterize(s.localizer_map.resolution_m, &overrides)?,
    )?);

    let reach = p.model.footprint.reach();
    let clearance = reach + PLACEMENT_MARGIN_M;
    let nav = world.nav_grid();
    // A given start, moved within its jitter (a stream of its own, drawn only when there is a
    // jitter, so that other scenarios' streams are unchanged).
    let given_start = s.start.as_ref().map(|sp| {
        let sp = &sp.value;
        let (x, y, yaw) = if sp.jitter_xy_m > 0.0 || sp.jitter_yaw_deg > 0.0 {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed("start"));
            sp.jittered([rng.random(), rng.random(), rng.random()])
        } else {
            (sp.x, sp.y, sp.yaw_deg.to_radians())
        };
        Pose2::new(x, y, yaw)
    });
    // The route and the start pose.
    let (start, path) = if let Some(w) = &s.route.waypoints {
        let pts: Vec<(f64, f64)> = w.value.iter().map(|p| (p[0], p[1])).collect();
        let start = match given_start {
            Some(p) => p,
            None => Pose2::new(
                pts[0].0,
                pts[0].1,
                (pts[1].1 - pts[0].1).atan2(pts[1].0 - pts[0].0),
            ),
        };
        (start, pts)
    } else {
        let tour = s
            .route
            .random_tour
            .expect("validated: waypoints or random_tour");
        let r = tour.clearance_m.max(reach);
        let (start, path) = random_tour(&nav, r, tour.goals, given_start, &mut route_rng)?;
        (start, path)
    };

    let mut robot = Robot::spawn(&mut world, &p.model, start, &p.drive)?;
    let mut scene = crate::scene::Scene::of(&world, &p.model.footprint);
    if s.crowd.people > 0 {
        world.add_crowd(&WorldCrowd {
            count: s.crowd.people as usize,
            radius: 0.22,
            speed: s.crowd.speed_mps,
            pause: [0.5, 3.0],
            keep_clear: vec![[start.x, start.y, reach + 0.6]],
        })?;
    }
    let (mx, my, myaw) = p.model.laser_mount.planar();
    let mount = SensorMount {
        pose: LPose::new(mx, my, myaw),
        inverted: p.model.laser_mount.inverted(),
    };

    // A looped route is the waypoint list repeated for as long as the run could drive it.
    let path = if s.route.looped && path.len() > 1 {
        let lap: f64 = path
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .sum::<f64>()
            + (path[0].0 - path[path.len() - 1].0).hypot(path[0].1 - path[path.len() - 1].1);
        let laps =
            ((s.route.max_speed_mps.value * s.duration_s.value) / lap.max(0.1)).ceil() as usize + 1;
        path.iter()
            .copied()
            .cycle()
            .take(path.len() * laps.min(10_000))
            .collect()
    } else {
        path
    };
    let follower_cfg = robots::FollowerConfig {
        max_speed: s.route.max_speed_mps.value,
        max_accel: s.route.max_accel_mps2.value,
        max_decel: s.route.max_accel_mps2.value.max(1.0),
        max_yaw_rate: s.route.max_omega_radps.value,
        max_yaw_accel: (2.0 * s.route.max_omega_radps.value).max(3.0),
        ..robots::FollowerConfig::default()
    };
    let route = path.clone();
    let mut driver = robots::Driver::new(path, follower_cfg.clone(), CONTROL_HZ)?;
    // The driver's back-off count when the map was last consulted (see `detour`).
    let mut detour_mark = 0;

    // The initial belief.
    let task = &s.task;
    let start_belief = match task.kind {
        TaskKind::Global => match task.seeding.as_ref().map(|s| s.value).unwrap_or_default() {
            Seeding::Uniform => StartBelief::Init(Initialization::Global),
            Seeding::MirroredPairs { axis_x, particles } => {
                StartBelief::Particles(mirrored_pairs(&map, axis_x, particles, &mut init_rng))
            }
            Seeding::TranslatedPairs { dx, dy, particles } => {
                StartBelief::Particles(translated_pairs(&map, dx, dy, particles, &mut init_rng))
            }
        },
        TaskKind::Tracking | TaskKind::Kidnapped => {
            let sxy = task.initial_sigma_xy_m;
            let sth = task.initial_sigma_yaw_deg.to_radians();
            let mean = LPose::new(
                start.x + sxy * gaussian(&mut init_rng),
                start.y + sxy * gaussian(&mut init_rng),
                localizers::normalize_angle(start.yaw + sth * gaussian(&mut init_rng)),
            );
            StartBelief::Init(Initialization::Tracking {
                mean,
                covariance: [
                    [sxy * sxy, 0.0, 0.0],
                    [0.0, sxy * sxy, 0.0],
                    [0.0, 0.0, sth * sth],
                ],
            })
        }
    };
    let kidnap_at = kidnap_time(&p.scenario, &mut kidnap_rng);
    let min_kidnap = task
        .min_distance_m
        .as_ref()
        .map_or(DEFAULT_MIN_KIDNAP_DISTANCE_M, |d| d.value);

    // Events in time order (stable: file order among equal times).
    let mut events: Vec<_> = s.events.iter().collect();
    events.sort_by(|a, b| a.at_s.value.total_cmp(&b.at_s.value));
    let mut next_event = 0;
    let mut people: Vec<(String, PersonId)> = Vec::new();

    let dt = world.dt();
    let total = (s.duration_s.value / dt).round() as u64;
    let scan_every = ((1.0 / (s.lidar.rate_hz * dt)).round() as u64).max(1);
    let mut ticks = Vec::with_capacity((total / scan_every + 1) as usize);
    let mut pending: Vec<LogEvent> = Vec::new();
    let mut kidnap_t = None;
    // Scans before this time are glitched (see `EventSpec::lidar_glitch`).
    let mut glitch_until = f64::NEG_INFINITY;
    for k in 0..total {
        let t = k as f64 * dt;
        while next_event < events.len() && events[next_event].at_s.value <= t + 1e-9 {
            let e = events[next_event];
            next_event += 1;
            if let (Some(id), Some(st)) = (&e.door, e.state) {
                world.set_door(id, st.is_open())?;
                pending.push(LogEvent::Door {
                    id: id.clone(),
                    open: st.is_open(),
                });
            }
            if let Some(ps) = &e.person_appears {
                let spec = PersonSpec {
                    speed: ps.speed_mps,
                    behaviour: Behaviour::Route {
                        waypoints: ps.route.clone(),
                    },
                    ..PersonSpec::random_tour()
                };
                let id = world.add_person(spec)?;
                people.push((ps.name.clone(), id));
                pending.push(LogEvent::PersonAppeared {
                    name: ps.name.clone(),
                });
            }
            if let Some(n) = &e.person_leaves
                && let Some(i) = people.iter().position(|(pn, _)| pn == n)
            {
                let (_, id) = people.remove(i);
                world.remove_person(id)?;
                pending.push(LogEvent::PersonLeft { name: n.clone() });
            }
            if let Some(g) = &e.lidar_glitch {
                glitch_until = glitch_until.max(e.at_s.value + g.duration_s);
                pending.push(LogEvent::LidarGlitch {
                    duration_s: g.duration_s,
                });
            }
        }
        if let Some(kt) = kidnap_at
            && kidnap_t.is_none()
            && t >= kt - 1e-9
        {
            let from = robot.true_pose(&world)?;
            let nav_now = world.nav_grid();
            let mut to = None;
            for _ in 0..2000 {
                let c = random_free_pose(&nav_now, clearance, &mut kidnap_rng)
                    .ok_or_else(|| SimError::Setup("no free kidnap target".into()))?;
                if (c.x - from.x).hypot(c.y - from.y) >= min_kidnap {
                    to = Some(c);
                    break;
                }
            }
            let to = to.ok_or_else(|| {
                SimError::Setup(format!(
                    "no free kidnap target {min_kidnap} m away from ({:.2}, {:.2}) after 2000 \
                     draws (start ({:.2}, {:.2}))",
                    from.x, from.y, start.x, start.y
                ))
            })?;
            robot.teleport(&mut world, to)?;
            // Keep driving: back to where the robot was heading, then the rest of the route
            // (the old driver would pursue its old carrot from behind a wall and stall).
            if let Some(rest) =
                rejoin_route(&nav_now, &route, (from.x, from.y), (to.x, to.y), reach)
            {
                driver = robots::Driver::new(rest, follower_cfg.clone(), CONTROL_HZ)?;
                detour_mark = 0;
            }
            kidnap_t = Some(t);
            pending.push(LogEvent::Kidnap {
                from: lpose(from),
                to: lpose(to),
            });
        }
        if k % scan_every == 0 {
            let (sensor_pose, inverted) = robot.laser_pose(&world)?;
            let mut scan = world.scan(
                sensor_pose,
                inverted,
                &s.lidar,
                Some(robot.body()),
                &mut lidar_rng,
            )?;
            if t < glitch_until - 1e-6 {
                let (lo, hi) = (scan.range_min, scan.range_max);
                for r in &mut scan.ranges {
                    *r = (lo + (hi - lo) * glitch_rng.random::<f64>()) as f32;
                }
            }
            ticks.push(Tick {
                t,
                odom_pose: lpose(robot.odom_pose()),
                scan: localizers::LaserScan {
                    angle_min: scan.angle_min,
                    angle_increment: scan.angle_increment,
                    range_min: scan.range_min,
                    range_max: scan.range_max,
                    ranges: scan.ranges,
                },
                true_pose: lpose(robot.true_pose(&world)?),
                events: std::mem::take(&mut pending),
            });
            scene.capture(&world);
        }
        driver.update(&world, &mut robot)?;
        // Backed off again and again: if the map with today's doors blocks the path ahead (a
        // closed door, not a person), go another way, as a robot's own planner would.
        let backs = driver.follower().back_offs();
        if backs >= detour_mark + DETOUR_AFTER_BACK_OFFS {
            detour_mark = backs;
            let at = robot.true_pose(&world)?;
            let nav_now = world.nav_grid();
            let (path, seg) = (driver.follower().path(), driver.follower().segment());
            if path_blocked_ahead(&nav_now, path, seg, (at.x, at.y), reach, BLOCKED_HORIZON_M)
                && let Some(rest) = detour_route(&nav_now, path, seg, (at.x, at.y), reach)
            {
                driver = robots::Driver::new(rest, follower_cfg.clone(), CONTROL_HZ)?;
                detour_mark = 0;
            }
        }
        robot.pre_step(&mut world)?;
        world.step();
        robot.post_step(&world)?;
    }
    Ok(SensorLog {
        scenario: name.to_string(),
        trial,
        mount,
        map,
        start: start_belief,
        kidnap_t,
        ticks,
        physics_steps: total,
        scene,
    })
}
