//! Differential-drive dead reckoning from encoder ticks, in the odom frame.
//!
//! Per update, the tick increments give each wheel's travel `d = dticks * 2 pi R' / ticks_per_rev`
//! with the BELIEVED radius `R'`; the robot advances `ds = (d_l + d_r) / 2` and turns
//! `dth = (d_r - d_l) / B'` with the believed separation `B'`. The pose is integrated along
//! the exact arc, `x += ds / dth (sin(th + dth) - sin th)`, falling back to the second-order
//! Runge-Kutta step `x += ds cos(th + dth / 2)` when `|dth|` is tiny (as ROS's
//! diff_drive_controller does). The odom frame starts at the robot's spawn pose: odometry
//! pose (0, 0, 0). Nothing but the ticks enters, so a kidnap is invisible to it.

use world::Pose2;
use world::normalize_angle;

use std::f64::consts::TAU;

/// Dead-reckoned pose from two encoders.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiffDriveOdometry {
    metres_per_tick: f64,
    separation: f64,
    last_ticks: Option<[i64; 2]>,
    pose: Pose2,
}

impl DiffDriveOdometry {
    /// Odometry believing radius `wheel_radius` and separation `wheel_separation` (m), encoders
    /// of `ticks_per_rev`; pose starts at the odom origin.
    pub fn new(wheel_radius: f64, wheel_separation: f64, ticks_per_rev: u32) -> DiffDriveOdometry {
        DiffDriveOdometry {
            metres_per_tick: TAU * wheel_radius / ticks_per_rev as f64,
            separation: wheel_separation,
            last_ticks: None,
            pose: Pose2::default(),
        }
    }

    /// Integrates the tick counts `[left, right]`; the first call only latches them.
    pub fn update(&mut self, ticks: [i64; 2]) {
        let Some(last) = self.last_ticks.replace(ticks) else {
            return;
        };
        let d_l = (ticks[0] - last[0]) as f64 * self.metres_per_tick;
        let d_r = (ticks[1] - last[1]) as f64 * self.metres_per_tick;
        let ds = (d_l + d_r) / 2.0;
        let dth = (d_r - d_l) / self.separation;
        let th = self.pose.yaw;
        let (dx, dy) = if dth.abs() < 1e-9 {
            let mid = th + dth / 2.0;
            (ds * mid.cos(), ds * mid.sin())
        } else {
            let radius = ds / dth;
            (
                radius * ((th + dth).sin() - th.sin()),
                -radius * ((th + dth).cos() - th.cos()),
            )
        };
        self.pose = Pose2::new(
            self.pose.x + dx,
            self.pose.y + dy,
            normalize_angle(th + dth),
        );
    }

    /// The current odom-frame pose.
    pub fn pose(&self) -> Pose2 {
        self.pose
    }

    /// Metres of wheel travel per tick (with the believed radius).
    pub fn metres_per_tick(&self) -> f64 {
        self.metres_per_tick
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_and_quarter_turn() {
        // R = 1/(2 pi) m and 100 ticks/rev: one tick = 1 cm.
        let mut o = DiffDriveOdometry::new(1.0 / TAU, 0.5, 100);
        o.update([0, 0]);
        o.update([100, 100]);
        let p = o.pose();
        assert!((p.x - 1.0).abs() < 1e-12 && p.y.abs() < 1e-12 && p.yaw.abs() < 1e-12);
        // Spin in place by pi/2: each wheel travels B/2 * pi/2 = 0.19635 m ~ 19.635 ticks.
        let mut o = DiffDriveOdometry::new(1.0 / TAU, 0.5, 100);
        o.update([0, 0]);
        o.update([-25, 25]);
        assert!((o.pose().yaw - 0.5 / 0.5).abs() < 1e-12, "{:?}", o.pose());
        assert!(o.pose().x.abs() < 1e-12);
    }

    #[test]
    fn arc_is_exact() {
        // Left 1 m, right 2 m, B = 1: a turn of 1 rad on radius 1.5 m.
        let mut o = DiffDriveOdometry::new(1.0 / TAU, 1.0, 100);
        o.update([0, 0]);
        o.update([100, 200]);
        let p = o.pose();
        assert!((p.yaw - 1.0).abs() < 1e-12);
        assert!((p.x - 1.5 * 1f64.sin()).abs() < 1e-12);
        assert!((p.y - 1.5 * (1.0 - 1f64.cos())).abs() < 1e-12);
    }
}
