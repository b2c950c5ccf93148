//! [`RouteFollower`]: pure pursuit over waypoints with speed and acceleration limits and a
//! stop when something is close ahead.
//!
//! Pure pursuit (Coulter 1992): the goal point is the point of the path `lookahead` metres
//! further along from the robot's projection onto it; the arc through it has curvature
//! `kappa = 2 sin(alpha) / d` (alpha: bearing of the goal point in the robot frame, d: its
//! distance), commanded as `omega = kappa v`. Speed is the smallest of the cruise speed, the
//! speed that still stops at the route's end with `max_decel`, the curvature limit
//! `max_yaw_rate / |kappa|`, and a linear slow-down from `slow_distance` to zero at
//! `stop_distance` of free space ahead; then ramped by `max_accel` / `max_decel`. When the
//! goal point is behind (`|alpha| > rotate_in_place_angle`) the robot turns on the spot first.
//! Stopped by something ahead, it turns on the spot towards the goal point if the path bends
//! away (a corner close to a wall), and otherwise waits for the way to clear, but at most
//! `max_blocked_wait` seconds at a time: then it reverses `back_off_distance` (stopping early
//! if something is within `stop_distance` behind), stands for `back_off_pause` and tries
//! again. The wait is bounded so a
//! robot face to face with a person who wants to pass, or pushed against by one, does not
//! stand there for the rest of the run; the follower has no map, so it does not replan around
//! a permanent obstruction (it keeps retrying, and reports how often it backed off: the
//! scenario runner, which has the map, re-plans around a closed door after a back-off). At a
//! hairpin (the path turning back by more than 90 degrees) the next segment takes over within
//! half a lookahead of the apex, where the folded-back lookahead point would otherwise sit on
//! the robot.

use serde::{Deserialize, Serialize};
use world::Pose2;
use world::normalize_angle;

use super::follower_config::FollowerConfig;
use crate::error::RobotError;

/// Bearing of the goal point beyond which a blocked robot turns towards it, rad.
const BLOCKED_TURN_ANGLE: f64 = 0.15;

/// What the follower is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FollowerState {
    /// Driving along the path.
    Following,
    /// Turning on the spot towards the path.
    Rotating,
    /// Stopped or braking for something within `stop_distance` ahead.
    Blocked,
    /// Reversing after a wait of `max_blocked_wait` (see the module docs).
    BackingOff,
    /// At the last waypoint.
    Finished,
}

/// A body twist command: forward speed (m/s) and yaw rate (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Twist {
    /// Forward speed, m/s.
    pub v: f64,
    /// Yaw rate, rad/s (counter-clockwise).
    pub omega: f64,
}

/// A back-off: reversing from `from` for `elapsed` seconds, then (`reversing` false) standing
/// for `held` seconds.
#[derive(Debug, Clone, Copy)]
struct BackOff {
    from: (f64, f64),
    elapsed: f64,
    reversing: bool,
    held: f64,
}

/// Pure-pursuit route following (see the module docs).
#[derive(Debug, Clone)]
pub struct RouteFollower {
    config: FollowerConfig,
    path: Vec<(f64, f64)>,
    /// Index of the segment `path[segment] -> path[segment + 1]` the robot is on.
    segment: usize,
    last: Twist,
    started: bool,
    state: FollowerState,
    blocked_time: f64,
    /// Time blocked since the robot last moved on (or backed off), s.
    waited: f64,
    /// The back-off under way, if any.
    backing: Option<BackOff>,
    back_offs: u32,
}

impl RouteFollower {
    /// A follower for `waypoints` (world frame); the first segment starts wherever the robot
    /// is at the first [`RouteFollower::command`].
    pub fn new(
        waypoints: Vec<(f64, f64)>,
        config: FollowerConfig,
    ) -> Result<RouteFollower, RobotError> {
        config.validate()?;
        if let Some(p) = waypoints
            .iter()
            .find(|p| !(p.0.is_finite() && p.1.is_finite()))
        {
            return Err(RobotError::invalid(
                "<route follower>",
                "waypoints",
                "finite points",
                format!("{p:?}"),
            ));
        }
        Ok(RouteFollower {
            config,
            path: waypoints,
            segment: 0,
            last: Twist::default(),
            started: false,
            state: FollowerState::Following,
            blocked_time: 0.0,
            waited: 0.0,
            backing: None,
            back_offs: 0,
        })
    }

    /// The current state.
    pub fn state(&self) -> FollowerState {
        self.state
    }

    /// Total time spent blocked, s.
    pub fn blocked_time(&self) -> f64 {
        self.blocked_time
    }

    /// How many times the robot backed off after waiting `max_blocked_wait`.
    pub fn back_offs(&self) -> u32 {
        self.back_offs
    }

    /// Index of the segment `path()[i] -> path()[i + 1]` the robot was last projected on (0
    /// before the first command). Unlike a nearest-segment search this knows which lap of a
    /// looped route, or which leg of an out-and-back one, the robot is on.
    pub fn segment(&self) -> usize {
        self.segment
    }

    /// The path being followed (with the robot's starting point first once started, and
    /// repeated consecutive points merged then).
    pub fn path(&self) -> &[(f64, f64)] {
        &self.path
    }

    /// The twist for the next `dt` seconds given the robot's pose (world frame) and the free
    /// distance ahead of its footprint (nothing known behind it: a back-off runs its full
    /// distance).
    pub fn command(&mut self, pose: Pose2, free_ahead: f64, dt: f64) -> Twist {
        self.command_with_rear(pose, free_ahead, f64::INFINITY, dt)
    }

    /// [`RouteFollower::command`] also given the free distance behind the footprint, m (a
    /// back-off stops when it falls below `stop_distance`).
    pub fn command_with_rear(
        &mut self,
        pose: Pose2,
        free_ahead: f64,
        free_behind: f64,
        dt: f64,
    ) -> Twist {
        let c = self.config.clone();
        if let Some(twist) = self.continue_back_off(&c, pose, free_behind, dt) {
            return twist;
        }
        self.start_once(pose);
        let end = *self.path.last().expect("the start is in the path");
        let to_end = (end.0 - pose.x).hypot(end.1 - pose.y);
        if self.state == FollowerState::Finished
            || (self.segment + 2 >= self.path.len() && to_end < c.goal_tolerance)
        {
            self.state = FollowerState::Finished;
            return self.ramp(Twist::default(), dt);
        }
        let (along, goal) = self.advance_and_goal(pose);
        let remaining = self.remaining_from(along);
        let (dx, dy) = (goal.0 - pose.x, goal.1 - pose.y);
        let d = dx.hypot(dy).max(1e-9);
        let alpha = normalize_angle(dy.atan2(dx) - pose.yaw);
        if alpha.abs() > c.rotate_in_place_angle {
            self.state = FollowerState::Rotating;
            let omega = c.max_yaw_rate.copysign(alpha) * (alpha.abs() / 1.5).min(1.0);
            return self.ramp(Twist { v: 0.0, omega }, dt);
        }
        let kappa = 2.0 * alpha.sin() / d;
        let mut slow =
            ((free_ahead - c.stop_distance) / (c.slow_distance - c.stop_distance)).clamp(0.0, 1.0);
        // The linear slow-down alone would creep towards stop_distance forever: below 5 % of
        // the band the robot stops outright.
        if slow < 0.05 {
            slow = 0.0;
        }
        let v = c
            .max_speed
            .min((2.0 * c.max_decel * remaining).sqrt())
            .min(c.max_yaw_rate / kappa.abs().max(1e-9))
            * slow;
        self.state = if slow == 0.0 {
            FollowerState::Blocked
        } else {
            self.waited = 0.0; // moving on: the next wait starts afresh
            FollowerState::Following
        };
        if self.state == FollowerState::Blocked
            && let Some(twist) = self.while_blocked(&c, pose, alpha, dt)
        {
            return twist;
        }
        let v = v.clamp(
            self.last.v - c.max_decel * dt,
            self.last.v + c.max_accel * dt,
        );
        self.ramp(
            Twist {
                v,
                omega: kappa * v,
            },
            dt,
        )
    }

    /// A back-off in progress: reversing until it has made its distance, hit something behind
    /// or run out of time, then holding still for `back_off_pause`. `None` once it is over.
    fn continue_back_off(
        &mut self,
        c: &FollowerConfig,
        pose: Pose2,
        free_behind: f64,
        dt: f64,
    ) -> Option<Twist> {
        let mut b = self.backing?;
        if b.reversing {
            let moved = (pose.x - b.from.0).hypot(pose.y - b.from.1);
            // The time bound ends a back-off that cannot make its distance (pushed, or
            // wheels slipping): twice the nominal duration plus the time to reach the speed.
            let limit = 2.0 * c.back_off_distance / c.back_off_speed
                + c.back_off_speed / c.max_accel.min(c.max_decel);
            if moved < c.back_off_distance && free_behind > c.stop_distance && b.elapsed < limit {
                b.elapsed += dt;
                self.backing = Some(b);
                self.state = FollowerState::BackingOff;
                let back = Twist {
                    v: -c.back_off_speed,
                    omega: 0.0,
                };
                return Some(self.ramp(back, dt));
            }
            b.reversing = false;
        }
        if b.held < c.back_off_pause {
            b.held += dt;
            self.backing = Some(b);
            self.state = FollowerState::BackingOff;
            return Some(self.ramp(Twist::default(), dt));
        }
        self.backing = None;
        self.state = FollowerState::Following;
        None
    }

    /// The first command puts the robot's own position at the head of the path.
    fn start_once(&mut self, pose: Pose2) {
        if self.started {
            return;
        }
        self.path.insert(0, (pose.x, pose.y));
        // Repeated points (a looped route's first waypoint again at each lap, a start on the
        // first waypoint) would make zero-length segments, on which the hairpin test cannot
        // see the path turn back.
        self.path.dedup();
        self.started = true;
    }

    /// Blocked ahead: after `max_blocked_wait` a back-off starts; before it, a goal point off
    /// to the side (a corner waypoint near a wall) is turned towards on the spot. `None` when
    /// the obstacle is on the path and the robot just waits (slowing to a stop).
    fn while_blocked(
        &mut self,
        c: &FollowerConfig,
        pose: Pose2,
        alpha: f64,
        dt: f64,
    ) -> Option<Twist> {
        self.blocked_time += dt;
        self.waited += dt;
        if self.waited >= c.max_blocked_wait {
            self.waited = 0.0;
            self.back_offs += 1;
            self.backing = Some(BackOff {
                from: (pose.x, pose.y),
                elapsed: 0.0,
                reversing: true,
                held: 0.0,
            });
            self.state = FollowerState::BackingOff;
            return Some(self.ramp(Twist::default(), dt));
        }
        if alpha.abs() > BLOCKED_TURN_ANGLE {
            let omega = c.max_yaw_rate.copysign(alpha) * (alpha.abs() / 1.5).min(1.0);
            return Some(self.ramp(Twist { v: 0.0, omega }, dt));
        }
        None
    }

    /// Moves `segment` forward past segments the robot has passed; returns the distance along
    /// the path of the robot's projection and the pure-pursuit goal point.
    fn advance_and_goal(&mut self, pose: Pose2) -> (f64, (f64, f64)) {
        // Look a couple of segments ahead for a closer projection.
        let mut best = (f64::INFINITY, self.segment, 0.0);
        for s in self.segment..(self.segment + 3).min(self.path.len() - 1) {
            let (t, dist) = project(self.path[s], self.path[s + 1], (pose.x, pose.y));
            if dist < best.0 - 1e-9 {
                best = (dist, s, t);
            }
        }
        let (_, mut s, mut t) = best;
        // A segment fully passed hands over to the next; so does a hairpin's (a next segment
        // turning back by more than 90 degrees) once the robot is within half a lookahead of
        // its apex. Otherwise the robot deadlocks there: the lookahead point, folded back along
        // the return leg, comes to lie on the robot itself, which stands still short of the apex
        // (t < 1) turning to and fro (seen in the suite's out-and-back routes into room B).
        while s + 2 < self.path.len() && (t >= 1.0 || self.hairpin_reached(s, (pose.x, pose.y))) {
            s += 1;
            t = 0.0;
        }
        self.segment = s;
        let seg_len = |s: usize| dist(self.path[s], self.path[s + 1]);
        let along = self.length_to(s) + t * seg_len(s);
        // Walk lookahead metres along the path from the projection.
        let mut left = self.config.lookahead + t * seg_len(s);
        let mut k = s;
        while k + 1 < self.path.len() {
            let l = seg_len(k);
            if left <= l {
                let (a, b) = (self.path[k], self.path[k + 1]);
                let f = if l > 0.0 { left / l } else { 1.0 };
                return (along, (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
            }
            left -= l;
            k += 1;
        }
        (along, *self.path.last().expect("non-empty"))
    }

    /// True when the path turns back by more than 90 degrees at the end of segment `s` and
    /// `p` is within half a lookahead of that apex.
    fn hairpin_reached(&self, s: usize, p: (f64, f64)) -> bool {
        let (a, b, c) = (self.path[s], self.path[s + 1], self.path[s + 2]);
        let turns_back = (b.0 - a.0) * (c.0 - b.0) + (b.1 - a.1) * (c.1 - b.1) < 0.0;
        turns_back && dist(p, b) < 0.5 * self.config.lookahead
    }

    fn length_to(&self, s: usize) -> f64 {
        (0..s).map(|k| dist(self.path[k], self.path[k + 1])).sum()
    }

    fn remaining_from(&self, along: f64) -> f64 {
        (self.length_to(self.path.len() - 1) - along).max(0.0)
    }

    fn ramp(&mut self, want: Twist, dt: f64) -> Twist {
        let c = &self.config;
        let v = want.v.clamp(
            self.last.v - c.max_decel * dt,
            self.last.v + c.max_accel * dt,
        );
        let step = c.max_yaw_accel * dt;
        let omega = want
            .omega
            .clamp(self.last.omega - step, self.last.omega + step)
            .clamp(-c.max_yaw_rate, c.max_yaw_rate);
        self.last = Twist { v, omega };
        self.last
    }
}

fn dist(a: (f64, f64), b: (f64, f64)) -> f64 {
    (b.0 - a.0).hypot(b.1 - a.1)
}

/// Projection of `p` on segment `a b`: parameter (unclamped above 1 is reported as >= 1) and
/// the distance from `p` to the clamped projection.
fn project(a: (f64, f64), b: (f64, f64), p: (f64, f64)) -> (f64, f64) {
    let (ux, uy) = (b.0 - a.0, b.1 - a.1);
    let len2 = ux * ux + uy * uy;
    let t = if len2 > 0.0 {
        ((p.0 - a.0) * ux + (p.1 - a.1) * uy) / len2
    } else {
        1.0
    };
    let tc = t.clamp(0.0, 1.0);
    let q = (a.0 + tc * ux, a.1 + tc * uy);
    (t.max(0.0), dist(q, p))
}
