//! [`Simulation`]: one (scenario, trial) being simulated, and its phases. The loop of
//! [`simulate`] reads as the physics step does: apply due events, kidnap if due, record a
//! tick when a scan period starts, drive, step the physics.

use std::sync::Arc;

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use robots::navigation::{
    BLOCKED_HORIZON_M, DETOUR_AFTER_BACK_OFFS, detour_route, path_blocked_ahead, random_free_pose,
    rejoin_route,
};
use robots::{Driver, FollowerConfig, Robot};
use world::people::{Behaviour, CrowdSpec as WorldCrowd, PersonId, PersonSpec};
use world::{Pose2, World, WorldConfig};

use super::belief::{Given, initial_belief};
use super::route::{follower_config, looped, plan_route};
use crate::bridge;
use crate::log::{LogEvent, SensorLog, Tick};
use crate::runner::prepare::{Prepared, SimError};
use crate::scene::Scene;
use crate::seed::derive_seed;
use crate::spec::{Event, EventKind, KidnapTime, Scenario, ScenarioSpec};

/// Control rate of the route follower, Hz.
const CONTROL_HZ: f64 = 50.0;
/// Extra clearance around the footprint for random starts, goals and kidnap targets, metres.
const PLACEMENT_MARGIN_M: f64 = 0.1;
/// Kidnap targets drawn before giving up on one far enough away.
const KIDNAP_DRAWS: usize = 2000;

/// Simulates trial `trial` of a prepared scenario into a sensor log.
pub fn simulate(p: &Prepared, master_seed: u64, trial: u32) -> Result<SensorLog, SimError> {
    let mut sim = Simulation::new(p, master_seed, trial)?;
    let dt = sim.world.dt();
    let total = (sim.plan.duration_s / dt).round() as u64;
    let scan_every = ((1.0 / (sim.spec.lidar.rate_hz * dt)).round() as u64).max(1);
    sim.ticks.reserve((total / scan_every + 1) as usize);
    for k in 0..total {
        let t = k as f64 * dt;
        sim.apply_due_events(t)?;
        sim.kidnap_if_due(t)?;
        if k % scan_every == 0 {
            sim.record_tick(t)?;
        }
        sim.drive()?;
        sim.step_physics()?;
    }
    Ok(sim.into_log(p, trial, total))
}

/// The random streams of a trial, each seeded by [`derive_seed`] from the master seed, the
/// scenario, the trial and its purpose.
struct Streams {
    /// Scan noise.
    lidar: Xoshiro256PlusPlus,
    /// Kidnap time and target.
    kidnap: Xoshiro256PlusPlus,
    /// Glitched scans' ranges.
    glitch: Xoshiro256PlusPlus,
}

/// One (scenario, trial) being simulated: the world, the robot and its driver, what is due,
/// and what has been recorded.
struct Simulation<'a> {
    spec: &'a ScenarioSpec,
    /// The validated scenario's route, events and kidnap.
    plan: &'a Scenario,
    /// The scenario's LiDAR as the world casts it.
    lidar: world::LidarSpec,
    world: World,
    robot: Robot,
    driver: Driver,
    follower: FollowerConfig,
    /// The route as planned (where a kidnapped robot rejoins it).
    route: Vec<(f64, f64)>,
    /// The driver's back-off count when the map was last consulted (see `detour`).
    detour_mark: u32,
    /// The footprint's reach, metres.
    reach: f64,
    start: Pose2,
    streams: Streams,
    next_event: usize,
    /// People added by events, by name.
    people: Vec<(String, PersonId)>,
    kidnap_at: Option<f64>,
    kidnap_t: Option<f64>,
    /// Scans before this time are glitched (see `EventSpec::lidar_glitch`).
    glitch_until: f64,
    /// Events since the last tick.
    pending: Vec<LogEvent>,
    ticks: Vec<Tick>,
    scene: Scene,
    given: Given,
}

impl<'a> Simulation<'a> {
    /// Builds the world with its doors, the localizers' map, the route, the robot, the crowd
    /// and the initial belief, drawing each from its own stream.
    fn new(p: &'a Prepared, master_seed: u64, trial: u32) -> Result<Self, SimError> {
        let s = &p.scenario.spec;
        let seed = |purpose: &str| derive_seed(master_seed, &p.scenario.seed_name, trial, purpose);
        let stream = |purpose: &str| Xoshiro256PlusPlus::seed_from_u64(seed(purpose));
        let mut world = World::new(
            &p.map,
            WorldConfig {
                seed: seed("world"),
                dt: p.plan.dt_s,
                ..WorldConfig::default()
            },
        )?;
        for (id, st) in &s.doors {
            world.set_door(id, st.is_open())?;
        }
        let map = Arc::new(bridge::localizer_map(&localizer_raster(&mut world, s)?)?);
        let reach = p.model.footprint.reach();
        let (start, path) = plan_route(
            &p.plan,
            &world.nav_grid(),
            reach,
            || stream("start"),
            &mut stream("route"),
        )?;
        let robot = Robot::spawn(&mut world, &p.model, start, &p.drive)?;
        let scene = Scene::of(&world, &p.model.footprint);
        if s.crowd.people > 0 {
            world.add_crowd(&WorldCrowd {
                count: s.crowd.people as usize,
                radius: 0.22,
                speed: s.crowd.speed_mps,
                pause: [0.5, 3.0],
                keep_clear: vec![[start.x, start.y, reach + 0.6]],
            })?;
        }
        let route = looped(&p.plan, path);
        let follower = follower_config(&p.plan);
        let driver = Driver::new(route.clone(), follower.clone(), CONTROL_HZ)?;
        let belief = initial_belief(
            &s.task,
            p.plan.seeding,
            bridge::pose(start),
            &map,
            &mut stream("init"),
        );
        let mut kidnap = stream("kidnap");
        let kidnap_at = kidnap_time(&p.plan, &mut kidnap);
        Ok(Simulation {
            spec: s,
            plan: &p.plan,
            lidar: s.lidar.to_world(),
            world,
            robot,
            driver,
            follower,
            route,
            detour_mark: 0,
            reach,
            start,
            streams: Streams {
                lidar: stream("lidar"),
                kidnap,
                glitch: stream("glitch"),
            },
            next_event: 0,
            people: Vec::new(),
            kidnap_at,
            kidnap_t: None,
            glitch_until: f64::NEG_INFINITY,
            pending: Vec::new(),
            ticks: Vec::new(),
            scene,
            given: Given { map, belief },
        })
    }

    /// Applies every event due by `t`: doors, people appearing and leaving, LiDAR glitches;
    /// each is logged with the next tick.
    fn apply_due_events(&mut self, t: f64) -> Result<(), SimError> {
        // The plan's events are in time order (file order among equal times).
        let events: &'a [Event] = &self.plan.events;
        while self.next_event < events.len() && events[self.next_event].at_s <= t + 1e-9 {
            let e = &events[self.next_event];
            self.next_event += 1;
            match &e.kind {
                EventKind::Door { id, open } => {
                    self.world.set_door(id, *open)?;
                    self.pending.push(LogEvent::Door {
                        id: id.clone(),
                        open: *open,
                    });
                }
                EventKind::PersonAppears(ps) => {
                    let spec = PersonSpec {
                        speed: ps.speed_mps,
                        behaviour: Behaviour::Route {
                            waypoints: ps.route.clone(),
                        },
                        ..PersonSpec::random_tour()
                    };
                    let id = self.world.add_person(spec)?;
                    self.people.push((ps.name.clone(), id));
                    self.pending.push(LogEvent::PersonAppeared {
                        name: ps.name.clone(),
                    });
                }
                EventKind::PersonLeaves(n) => {
                    if let Some(i) = self.people.iter().position(|(pn, _)| pn == n) {
                        let (_, id) = self.people.remove(i);
                        self.world.remove_person(id)?;
                        self.pending.push(LogEvent::PersonLeft { name: n.clone() });
                    }
                }
                EventKind::LidarGlitch { duration_s } => {
                    self.glitch_until = self.glitch_until.max(e.at_s + duration_s);
                    self.pending.push(LogEvent::LidarGlitch {
                        duration_s: *duration_s,
                    });
                }
            }
        }
        Ok(())
    }

    /// Teleports the robot once, at the kidnap time, to a free pose at least the task's
    /// distance away, and has it drive back to its route from there.
    fn kidnap_if_due(&mut self, t: f64) -> Result<(), SimError> {
        let (Some(kt), Some(kidnap)) = (self.kidnap_at, self.plan.kidnap) else {
            return Ok(());
        };
        if self.kidnap_t.is_some() || t < kt - 1e-9 {
            return Ok(());
        }
        let min_kidnap = kidnap.min_distance_m;
        let from = self.robot.true_pose(&self.world)?;
        let nav = self.world.nav_grid();
        let clearance = self.reach + PLACEMENT_MARGIN_M;
        let mut to = None;
        for _ in 0..KIDNAP_DRAWS {
            let c = random_free_pose(&nav, clearance, &mut self.streams.kidnap)
                .ok_or_else(|| SimError::Setup("no free kidnap target".into()))?;
            if (c.x - from.x).hypot(c.y - from.y) >= min_kidnap {
                to = Some(c);
                break;
            }
        }
        let to = to.ok_or_else(|| {
            SimError::Setup(format!(
                "no free kidnap target {min_kidnap} m away from ({:.2}, {:.2}) after \
                 {KIDNAP_DRAWS} draws (start ({:.2}, {:.2}))",
                from.x, from.y, self.start.x, self.start.y
            ))
        })?;
        self.robot.teleport(&mut self.world, to)?;
        // Keep driving: back to where the robot was heading, then the rest of the route
        // (the old driver would pursue its old carrot from behind a wall and stall).
        if let Some(rest) = rejoin_route(
            &nav,
            &self.route,
            (from.x, from.y),
            (to.x, to.y),
            self.reach,
        ) {
            self.driver = Driver::new(rest, self.follower.clone(), CONTROL_HZ)?;
            self.detour_mark = 0;
        }
        self.kidnap_t = Some(t);
        self.pending.push(LogEvent::Kidnap {
            from: bridge::pose(from),
            to: bridge::pose(to),
        });
        Ok(())
    }

    /// Records the tick at `t`: a scan (glitched while a glitch lasts), the odometry and true
    /// poses, the events since the last tick, and the scene.
    fn record_tick(&mut self, t: f64) -> Result<(), SimError> {
        let (sensor_pose, inverted) = self.robot.laser_pose(&self.world)?;
        let mut scan = self.world.scan(
            sensor_pose,
            inverted,
            &self.lidar,
            Some(self.robot.body()),
            &mut self.streams.lidar,
        )?;
        if t < self.glitch_until - 1e-6 {
            let (lo, hi) = (scan.range_min, scan.range_max);
            for r in &mut scan.ranges {
                *r = (lo + (hi - lo) * self.streams.glitch.random::<f64>()) as f32;
            }
        }
        self.ticks.push(Tick {
            t,
            odom_pose: bridge::pose(self.robot.odom_pose()),
            scan: bridge::laser_scan(scan),
            true_pose: bridge::pose(self.robot.true_pose(&self.world)?),
            events: std::mem::take(&mut self.pending),
        });
        self.scene.capture(&self.world);
        Ok(())
    }

    /// Drives along the route from the true pose. Backed off again and again: if the map with
    /// today's doors blocks the path ahead (a closed door, not a person), go another way, as a
    /// robot's own planner would.
    fn drive(&mut self) -> Result<(), SimError> {
        self.driver.update(&self.world, &mut self.robot)?;
        let backs = self.driver.follower().back_offs();
        if backs < self.detour_mark + DETOUR_AFTER_BACK_OFFS {
            return Ok(());
        }
        self.detour_mark = backs;
        let at = self.robot.true_pose(&self.world)?;
        let nav = self.world.nav_grid();
        let follower = self.driver.follower();
        let (path, seg) = (follower.path(), follower.segment());
        let at = (at.x, at.y);
        if path_blocked_ahead(&nav, path, seg, at, self.reach, BLOCKED_HORIZON_M)
            && let Some(rest) = detour_route(&nav, path, seg, at, self.reach)
        {
            self.driver = Driver::new(rest, self.follower.clone(), CONTROL_HZ)?;
            self.detour_mark = 0;
        }
        Ok(())
    }

    /// One physics step: the drive's forces, the world, then the encoders.
    fn step_physics(&mut self) -> Result<(), SimError> {
        self.robot.pre_step(&mut self.world)?;
        self.world.step();
        self.robot.post_step(&self.world)?;
        Ok(())
    }

    /// The log of everything recorded.
    fn into_log(self, p: &Prepared, trial: u32, physics_steps: u64) -> SensorLog {
        SensorLog {
            scenario: self.spec.name.clone(),
            trial,
            mount: bridge::sensor_mount(&p.model.laser_mount),
            map: self.given.map,
            start: self.given.belief,
            kidnap_t: self.kidnap_t,
            ticks: self.ticks,
            physics_steps,
            scene: self.scene,
        }
    }
}

/// The world rasterized for the localizers' map: at the scenario's resolution, with the doors
/// as the scenario says the localizers believe them.
fn localizer_raster(world: &mut World, s: &ScenarioSpec) -> Result<world::OccupancyGrid, SimError> {
    let overrides: Vec<(String, bool)> = s
        .localizer_map
        .doors
        .iter()
        .map(|(k, v)| (k.clone(), v.is_open()))
        .collect();
    Ok(world.rasterize(s.localizer_map.resolution_m, &overrides)?)
}

/// The kidnap time of a trial: fixed, or uniform in the window (seeded by `kidnap`).
pub fn kidnap_time(plan: &Scenario, rng: &mut Xoshiro256PlusPlus) -> Option<f64> {
    match plan.kidnap?.time {
        KidnapTime::At(t) => Some(t),
        KidnapTime::Window(a, b) => Some(a + rng.random::<f64>() * (b - a)),
    }
}
