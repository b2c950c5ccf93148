//! One person's walking state: current goal, planned path, pauses, and a stuck watchdog.

use rand::RngExt;
use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::prelude::{ColliderHandle, RigidBodyHandle};

use super::spec::{Behaviour, PersonId, PersonSpec};
use crate::nav::{NavGrid, WalkerTables, plan_path_with};

/// Switch to the next path point when this close, metres.
const WAYPOINT_REACHED: f64 = 0.3;
/// A goal counts as reached when this close, metres.
const GOAL_REACHED: f64 = 0.2;
/// Seconds between progress checks.
const STUCK_WINDOW: f64 = 3.0;
/// Minimum progress towards the goal per window, metres.
const STUCK_PROGRESS: f64 = 0.2;
/// Replans without progress before the goal is abandoned.
const MAX_REPLANS: u32 = 2;

/// One person: what they were added as, their rapier body, and where they are headed.
pub(crate) struct Person {
    pub(crate) id: PersonId,
    pub(crate) spec: PersonSpec,
    pub(crate) body: RigidBodyHandle,
    pub(crate) collider: ColliderHandle,
    rng: Xoshiro256PlusPlus,
    next_waypoint: usize,
    goal: Option<(f64, f64)>,
    path: Vec<(f64, f64)>,
    path_idx: usize,
    pause_left: f64,
    watch_timer: f64,
    watch_start: f64,
    replans: u32,
    pub(crate) needs_plan: bool,
}

impl Person {
    /// A person who has not planned yet, with their own random stream `rng`.
    pub(crate) fn new(
        id: PersonId,
        spec: PersonSpec,
        body: RigidBodyHandle,
        collider: ColliderHandle,
        rng: Xoshiro256PlusPlus,
    ) -> Self {
        // A route's walker starts at waypoint 0 and heads to waypoint 1 first.
        let next_waypoint = usize::from(
            matches!(&spec.behaviour, Behaviour::Route { waypoints } if waypoints.len() > 1 && spec.start.is_none()),
        );
        Person {
            id,
            spec,
            body,
            collider,
            rng,
            next_waypoint,
            goal: None,
            path: Vec::new(),
            path_idx: 0,
            pause_left: 0.0,
            watch_timer: 0.0,
            watch_start: f64::INFINITY,
            replans: 0,
            needs_plan: true,
        }
    }

    fn pick_goal(&mut self, nav: &NavGrid, tables: &WalkerTables) -> Option<(f64, f64)> {
        match &self.spec.behaviour {
            Behaviour::Route { waypoints } => {
                let p = waypoints[self.next_waypoint % waypoints.len()];
                self.next_waypoint = (self.next_waypoint + 1) % waypoints.len();
                Some((p[0], p[1]))
            }
            Behaviour::RandomTour => {
                // A uniform draw over the cells where the walker fits with a margin (listed
                // once per grid in the tables, not rescanned per goal).
                let count = tables.goal_count();
                if count == 0 {
                    return None;
                }
                let (cx, cy) = tables.goal_cell(nav, self.rng.random_range(0..count))?;
                Some(nav.center(cx, cy))
            }
        }
    }

    fn start_pause(&mut self) {
        let [a, b] = self.spec.pause;
        self.pause_left = if b > a {
            self.rng.random_range(a..b)
        } else {
            a
        };
    }

    fn replan(&mut self, nav: &NavGrid, tables: &WalkerTables, pos: (f64, f64)) {
        self.needs_plan = false;
        self.watch_timer = 0.0;
        self.watch_start = f64::INFINITY;
        // A few attempts: a random goal in a region cut off by a closed door is unreachable.
        for _ in 0..8 {
            let goal = match self.goal {
                Some(g) => g,
                None => match self.pick_goal(nav, tables) {
                    Some(g) => g,
                    None => return,
                },
            };
            if let Some(path) =
                plan_path_with(nav, Some(&tables.landmarks), pos, goal, self.spec.radius)
            {
                self.goal = Some(goal);
                self.path = path;
                self.path_idx = 0;
                return;
            }
            self.goal = None;
        }
        self.path.clear();
    }

    /// The velocity this person wants for the coming step, m/s (`tables` are for this
    /// person's radius on `nav`).
    pub(crate) fn desired_velocity(
        &mut self,
        nav: &NavGrid,
        tables: &WalkerTables,
        pos: (f64, f64),
        dt: f64,
    ) -> (f64, f64) {
        if self.pause_left > 0.0 {
            self.pause_left -= dt;
            return (0.0, 0.0);
        }
        if self.needs_plan || self.goal.is_none() {
            self.replan(nav, tables, pos);
        }
        let Some(goal) = self.goal else {
            return (0.0, 0.0);
        };
        let dist_goal = (goal.0 - pos.0).hypot(goal.1 - pos.1);
        if dist_goal < GOAL_REACHED {
            self.goal = None;
            self.path.clear();
            self.replans = 0;
            self.start_pause();
            return (0.0, 0.0);
        }
        // Stuck watchdog: no progress towards the goal for a whole window -> replan, and after
        // MAX_REPLANS fruitless replans give the goal up.
        if !self.watch_start.is_finite() {
            self.watch_start = dist_goal;
        }
        self.watch_timer += dt;
        if self.watch_timer >= STUCK_WINDOW {
            let stuck = self.watch_start - dist_goal < STUCK_PROGRESS;
            self.watch_timer = 0.0;
            self.watch_start = dist_goal;
            if stuck {
                if self.replans >= MAX_REPLANS {
                    self.goal = None;
                    self.replans = 0;
                } else {
                    self.replans += 1;
                }
                self.needs_plan = true;
            } else {
                self.replans = 0;
            }
        }
        while self.path_idx + 1 < self.path.len() {
            let p = self.path[self.path_idx];
            if (p.0 - pos.0).hypot(p.1 - pos.1) < WAYPOINT_REACHED {
                self.path_idx += 1;
            } else {
                break;
            }
        }
        let target = self.path.get(self.path_idx).copied().unwrap_or(goal);
        let (dx, dy) = (target.0 - pos.0, target.1 - pos.1);
        let d = dx.hypot(dy).max(1e-9);
        // Slow down over the last half metre to the goal instead of overshooting it.
        let v = self.spec.speed
            * if self.path_idx + 1 >= self.path.len() {
                (dist_goal / 0.5).min(1.0)
            } else {
                1.0
            };
        (v * dx / d, v * dy / d)
    }
}
