//! [`FollowerConfig`]: the route follower's limits and distances.

use serde::{Deserialize, Serialize};

use crate::error::RobotError;

fn d_lookahead() -> f64 {
    0.5
}
fn d_max_speed() -> f64 {
    0.5
}
fn d_max_accel() -> f64 {
    0.5
}
fn d_max_decel() -> f64 {
    1.0
}
fn d_max_yaw_rate() -> f64 {
    1.5
}
fn d_max_yaw_accel() -> f64 {
    3.0
}
fn d_goal_tolerance() -> f64 {
    0.1
}
fn d_stop_distance() -> f64 {
    0.25
}
fn d_slow_distance() -> f64 {
    0.8
}
fn d_rotate_angle() -> f64 {
    1.2
}
fn d_max_blocked_wait() -> f64 {
    5.0
}
fn d_back_off_distance() -> f64 {
    0.3
}
fn d_back_off_speed() -> f64 {
    0.15
}
fn d_back_off_pause() -> f64 {
    2.0
}

/// Follower parameters (m, m/s, m/s^2, rad/s, rad/s^2). Serde, all optional, unknown refused.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FollowerConfig {
    /// Pure-pursuit lookahead distance, m (default 0.5).
    #[serde(default = "d_lookahead")]
    pub lookahead: f64,
    /// Cruise speed, m/s (default 0.5).
    #[serde(default = "d_max_speed")]
    pub max_speed: f64,
    /// Speed-up limit, m/s^2 (default 0.5).
    #[serde(default = "d_max_accel")]
    pub max_accel: f64,
    /// Braking limit, m/s^2 (default 1.0).
    #[serde(default = "d_max_decel")]
    pub max_decel: f64,
    /// Yaw-rate limit, rad/s (default 1.5).
    #[serde(default = "d_max_yaw_rate")]
    pub max_yaw_rate: f64,
    /// Yaw acceleration limit, rad/s^2 (default 3).
    #[serde(default = "d_max_yaw_accel")]
    pub max_yaw_accel: f64,
    /// Distance to the last waypoint that counts as arrived, m (default 0.1).
    #[serde(default = "d_goal_tolerance")]
    pub goal_tolerance: f64,
    /// Free space ahead below which the robot stops, m (default 0.25).
    #[serde(default = "d_stop_distance")]
    pub stop_distance: f64,
    /// Free space ahead below which the robot slows down, m (default 0.8).
    #[serde(default = "d_slow_distance")]
    pub slow_distance: f64,
    /// Bearing of the goal point beyond which the robot turns on the spot, rad (default 1.2).
    #[serde(default = "d_rotate_angle")]
    pub rotate_in_place_angle: f64,
    /// Longest wait behind something standing in the way, s (default 5: longer than a
    /// walker's pause, 0.5-3 s in the crowd defaults, so a person who merely stops is waited
    /// for). Then the robot backs off (see `back_off_distance`) and tries again, instead of
    /// waiting forever face to face with a person who wants to pass, or at a closed door.
    #[serde(default = "d_max_blocked_wait")]
    pub max_blocked_wait: f64,
    /// How far the robot reverses after `max_blocked_wait`, m (default 0.3: room for a person
    /// to step past), unless something comes within `stop_distance` behind it first.
    #[serde(default = "d_back_off_distance")]
    pub back_off_distance: f64,
    /// Reversing speed, m/s (default 0.15).
    #[serde(default = "d_back_off_speed")]
    pub back_off_speed: f64,
    /// How long the robot stands after reversing before it tries again, s (default 2: the
    /// person it made room for gets time to pass instead of meeting it again at once).
    #[serde(default = "d_back_off_pause")]
    pub back_off_pause: f64,
}

impl Default for FollowerConfig {
    fn default() -> Self {
        FollowerConfig {
            lookahead: d_lookahead(),
            max_speed: d_max_speed(),
            max_accel: d_max_accel(),
            max_decel: d_max_decel(),
            max_yaw_rate: d_max_yaw_rate(),
            max_yaw_accel: d_max_yaw_accel(),
            goal_tolerance: d_goal_tolerance(),
            stop_distance: d_stop_distance(),
            slow_distance: d_slow_distance(),
            rotate_in_place_angle: d_rotate_angle(),
            max_blocked_wait: d_max_blocked_wait(),
            back_off_distance: d_back_off_distance(),
            back_off_speed: d_back_off_speed(),
            back_off_pause: d_back_off_pause(),
        }
    }
}

impl FollowerConfig {
    /// Refuses non-positive limits and a slow-down band that does not lie beyond the stop.
    pub fn validate(&self) -> Result<(), RobotError> {
        const SRC: &str = "<route follower>";
        for (field, v) in [
            ("lookahead", self.lookahead),
            ("max_speed", self.max_speed),
            ("max_accel", self.max_accel),
            ("max_decel", self.max_decel),
            ("max_yaw_rate", self.max_yaw_rate),
            ("max_yaw_accel", self.max_yaw_accel),
            ("goal_tolerance", self.goal_tolerance),
            ("rotate_in_place_angle", self.rotate_in_place_angle),
            ("max_blocked_wait", self.max_blocked_wait),
            ("back_off_speed", self.back_off_speed),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(RobotError::invalid(SRC, field, "a finite value > 0", v));
            }
        }
        if !(self.stop_distance.is_finite() && self.stop_distance >= 0.0) {
            return Err(RobotError::invalid(
                SRC,
                "stop_distance",
                "a distance >= 0",
                self.stop_distance,
            ));
        }
        if !(self.back_off_pause.is_finite() && self.back_off_pause >= 0.0) {
            return Err(RobotError::invalid(
                SRC,
                "back_off_pause",
                "a duration >= 0",
                self.back_off_pause,
            ));
        }
        if !(self.back_off_distance.is_finite() && self.back_off_distance >= 0.0) {
            return Err(RobotError::invalid(
                SRC,
                "back_off_distance",
                "a distance >= 0",
                self.back_off_distance,
            ));
        }
        if !(self.slow_distance.is_finite() && self.slow_distance > self.stop_distance) {
            return Err(RobotError::invalid(
                SRC,
                "slow_distance",
                "a distance > stop_distance",
                self.slow_distance,
            ));
        }
        Ok(())
    }
}
