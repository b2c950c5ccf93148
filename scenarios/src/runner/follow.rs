//! A small pure-pursuit route follower, driven from the robot's TRUE pose so that the route a
//! scenario drives is the same for every localizer replaying its log (the localizers are
//! evaluated, not in the loop). Speed, acceleration and turn-rate limits; stops when the LiDAR
//! sees something closer than `stop_distance_m` straight ahead; turns in place first when the
//! target is far off the heading.

use world::Pose2;

/// Follower limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowerConfig {
    /// Speed limit, m/s.
    pub max_speed: f64,
    /// Acceleration limit of the commanded speed, m/s^2.
    pub max_accel: f64,
    /// Turn-rate limit, rad/s.
    pub max_omega: f64,
    /// Pure-pursuit look-ahead distance, metres.
    pub lookahead: f64,
    /// Stop when the free distance straight ahead is below this, metres (from the base).
    pub stop_distance: f64,
    /// Start again from the first waypoint after the last.
    pub looped: bool,
}

/// Heading error beyond which the follower turns in place (60 degrees).
const TURN_IN_PLACE_RAD: f64 = std::f64::consts::FRAC_PI_3;
/// Distance at which the final waypoint counts as reached, metres.
const GOAL_TOLERANCE_M: f64 = 0.1;

/// Pure pursuit over a polyline.
#[derive(Debug, Clone)]
pub struct PurePursuit {
    path: Vec<(f64, f64)>,
    target: usize,
    v: f64,
    cfg: FollowerConfig,
    done: bool,
    /// Where the robot was at its first command: the start of the first segment.
    origin: Option<(f64, f64)>,
}

fn wrap(a: f64) -> f64 {
    world::geometry::normalize_angle(a)
}

impl PurePursuit {
    /// A follower for `path` (at least one point).
    pub fn new(path: Vec<(f64, f64)>, cfg: FollowerConfig) -> Self {
        let done = path.is_empty();
        Self {
            path,
            target: 0,
            v: 0.0,
            cfg,
            done,
            origin: None,
        }
    }

    /// True once the last waypoint of a non-looped route is reached.
    pub fn done(&self) -> bool {
        self.done
    }

    /// The twist `(v, omega)` for the next control period of `dt` seconds.
    pub fn command(&mut self, pose: Pose2, dt: f64, clear_ahead_m: f64) -> (f64, f64) {
        if self.done {
            self.v = 0.0;
            return (0.0, 0.0);
        }
        let n = self.path.len();
        let origin = *self.origin.get_or_insert((pose.x, pose.y));
        let dist = |p: (f64, f64)| (p.0 - pose.x).hypot(p.1 - pose.y);
        // Advance past waypoints inside the look-ahead circle.
        let mut guard = 0;
        while dist(self.path[self.target]) < self.cfg.lookahead && guard < n {
            guard += 1;
            if self.target + 1 < n {
                self.target += 1;
            } else if self.cfg.looped {
                self.target = 0;
            } else {
                break;
            }
        }
        let last = !self.cfg.looped && self.target == n - 1;
        let goal = self.path[self.target];
        let d = dist(goal);
        if last && d < GOAL_TOLERANCE_M {
            self.done = true;
            self.v = 0.0;
            return (0.0, 0.0);
        }
        // The carrot: the point `lookahead` further along the current segment than the robot's
        // projection onto it (classic pure pursuit), or the segment's end.
        let a = match self.target {
            0 if self.cfg.looped && n > 1 => self.path[n - 1],
            0 => origin,
            i => self.path[i - 1],
        };
        let seg = (goal.0 - a.0, goal.1 - a.1);
        let len2 = seg.0 * seg.0 + seg.1 * seg.1;
        let carrot = if len2 < 1e-12 {
            goal
        } else {
            let len = len2.sqrt();
            let u = (((pose.x - a.0) * seg.0 + (pose.y - a.1) * seg.1) / len2).clamp(0.0, 1.0);
            let s_ahead = u * len + self.cfg.lookahead;
            if s_ahead >= len {
                goal
            } else {
                (a.0 + seg.0 * s_ahead / len, a.1 + seg.1 * s_ahead / len)
            }
        };
        let alpha = wrap((carrot.1 - pose.y).atan2(carrot.0 - pose.x) - pose.yaw);
        let c = &self.cfg;
        let (mut v_des, omega_des);
        if alpha.abs() > TURN_IN_PLACE_RAD {
            v_des = 0.0;
            omega_des = (2.0 * alpha).clamp(-c.max_omega, c.max_omega);
        } else {
            v_des = c.max_speed * alpha.cos();
            if last {
                // Brake to arrive: v <= sqrt(2 a d).
                v_des = v_des.min((2.0 * c.max_accel * d).sqrt());
            }
            if clear_ahead_m < c.stop_distance {
                v_des = 0.0;
            }
            // Curvature of the arc through the carrot: 2 sin(alpha) / L.
            let l = dist(carrot).max(0.5 * c.lookahead);
            let kappa = 2.0 * alpha.sin() / l;
            if (v_des * kappa).abs() > c.max_omega {
                v_des = c.max_omega / kappa.abs();
            }
            omega_des = if v_des > 1e-3 {
                v_des * kappa
            } else {
                (2.0 * alpha).clamp(-c.max_omega, c.max_omega)
            };
        }
        let dv = (v_des - self.v).clamp(-c.max_accel * dt, c.max_accel * dt);
        self.v += dv;
        let omega = if v_des.abs() > 1e-9 {
            omega_des * (self.v / v_des).clamp(0.0, 1.0)
        } else {
            omega_des
        };
        (self.v, omega)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> FollowerConfig {
        FollowerConfig {
            max_speed: 0.5,
            max_accel: 1.0,
            max_omega: 1.5,
            lookahead: 0.3,
            stop_distance: 0.3,
            looped: false,
        }
    }

    /// Integrates the unicycle exactly enough (small dt) to check the follower reaches goals.
    fn drive(path: Vec<(f64, f64)>, start: Pose2, steps: usize) -> (Pose2, bool) {
        let mut f = PurePursuit::new(path, cfg());
        let mut p = start;
        let dt = 0.01;
        for _ in 0..steps {
            let (v, w) = f.command(p, dt, 10.0);
            p = Pose2::new(
                p.x + v * p.yaw.cos() * dt,
                p.y + v * p.yaw.sin() * dt,
                p.yaw + w * dt,
            );
        }
        (p, f.done())
    }

    #[test]
    fn reaches_a_goal_behind_it_and_stops() {
        let (p, done) = drive(
            vec![(2.0, 0.0), (2.0, 2.0)],
            Pose2::new(0.0, 0.0, 3.0),
            3000,
        );
        assert!(done);
        assert!((p.x - 2.0).hypot(p.y - 2.0) < 0.1, "{p:?}");
    }

    #[test]
    fn a_right_angle_corner_is_taken_without_wide_overshoot() {
        // North along x = 0, then east along y = 2: the robot must stay within 0.3 m of the
        // corner's outer side (y <= 2.3), as the corridor's walls in the Apartment demand.
        let mut f = PurePursuit::new(vec![(0.0, 2.0), (5.0, 2.0)], cfg());
        let mut p = Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let dt = 0.01;
        let mut max_y: f64 = 0.0;
        for _ in 0..2000 {
            let (v, w) = f.command(p, dt, 10.0);
            p = Pose2::new(
                p.x + v * p.yaw.cos() * dt,
                p.y + v * p.yaw.sin() * dt,
                p.yaw + w * dt,
            );
            max_y = max_y.max(p.y);
        }
        assert!(max_y < 2.3, "overshoot to y = {max_y}");
        assert!((p.x - 5.0).hypot(p.y - 2.0) < 0.1, "{p:?}");
    }

    #[test]
    fn acceleration_and_obstacle_stop_are_respected() {
        let mut f = PurePursuit::new(vec![(5.0, 0.0)], cfg());
        let (v, _) = f.command(Pose2::new(0.0, 0.0, 0.0), 0.1, 10.0);
        assert!((v - 0.1).abs() < 1e-12, "accel limit 1 m/s^2 over 0.1 s");
        let (v2, _) = f.command(Pose2::new(0.0, 0.0, 0.0), 0.1, 0.2);
        assert!(v2.abs() < 1e-12, "obstacle at 0.2 m < 0.3 m stop distance");
    }
}
