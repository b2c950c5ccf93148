//! SE(2) poses and the odometry control (rot1, trans, rot2) of the odometry motion model.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Wraps an angle to (-pi, pi].
pub fn normalize_angle(a: f64) -> f64 {
    let mut r = a.rem_euclid(2.0 * PI);
    if r > PI {
        r -= 2.0 * PI;
    }
    r
}

/// A planar pose: position in metres, heading `theta` in radians, counter-clockwise (REP-103).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose2 {
    /// x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
    /// Heading in radians, counter-clockwise from +x.
    pub theta: f64,
}

impl Pose2 {
    /// A pose from its three components.
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }

    /// `self ⊕ other`: `other` expressed in this pose's frame, composed into the parent frame.
    pub fn compose(&self, other: &Pose2) -> Pose2 {
        let (s, c) = self.theta.sin_cos();
        Pose2 {
            x: self.x + c * other.x - s * other.y,
            y: self.y + s * other.x + c * other.y,
            theta: normalize_angle(self.theta + other.theta),
        }
    }

    /// The inverse transform, so that `p.compose(&p.inverse())` is the identity.
    pub fn inverse(&self) -> Pose2 {
        let (s, c) = self.theta.sin_cos();
        Pose2 {
            x: -c * self.x - s * self.y,
            y: s * self.x - c * self.y,
            theta: normalize_angle(-self.theta),
        }
    }

    /// Euclidean distance between the positions, in metres.
    pub fn distance(&self, other: &Pose2) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }

    /// Absolute heading difference wrapped to [0, pi], in radians.
    pub fn heading_error(&self, other: &Pose2) -> f64 {
        normalize_angle(self.theta - other.theta).abs()
    }

    /// This map-frame pose (an estimate made at odometry pose `odom_then`) carried forward by
    /// the odometry since: `self ⊕ (odom_then⁻¹ ⊕ odom_now)`, what map->odom composed with
    /// odom->base_link gives a ROS user between two corrections.
    pub fn carried_by_odometry(&self, odom_then: &Pose2, odom_now: &Pose2) -> Pose2 {
        self.compose(&odom_then.inverse().compose(odom_now))
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }
}

/// Below this translation between two odometry poses, metres, the direction of travel is not
/// computed (rot1 = 0): Nav2's `DifferentialMotionModel` threshold. A turn in place reports
/// micrometres of translation, whose bearing is noise; taken at face value it gives rot1 and
/// rot2 of about +-1.4 rad each, and `alpha4 * (rot1^2 + rot2^2)` then spreads the translation
/// of every particle by about a metre in one update.
pub const ROT1_MIN_TRANSLATION_M: f64 = 0.01;

/// The control of the odometry motion model (Probabilistic Robotics, Table 5.5/5.6): the
/// relative motion between two odometry poses decomposed as an initial rotation, a
/// translation and a final rotation.
///
/// `trans` is signed: a move backwards is `rot1` within (-pi/2, pi/2] and a negative `trans`,
/// not a half-turn, a drive and another half-turn (Nav2 takes rot1 modulo pi for the noise in
/// the same way; here the decomposition itself does it, so every model that reads the control
/// sees a reverse as a reverse).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct OdometryControl {
    /// First rotation, radians, within (-pi/2, pi/2] (0 for a translation below
    /// [`ROT1_MIN_TRANSLATION_M`]).
    pub rot1: f64,
    /// Translation, metres: negative when the robot drove backwards.
    pub trans: f64,
    /// Second rotation, radians.
    pub rot2: f64,
}

impl OdometryControl {
    /// The control that takes odometry pose `prev` to `next`, both in the odom frame.
    ///
    /// Below [`ROT1_MIN_TRANSLATION_M`] rot1 is 0 and the translation is the move along the
    /// heading at `prev` (negative backwards); the sideways part of so short a move, at most
    /// a centimetre and on a differential drive only wheel slip, is dropped. Otherwise the
    /// decomposition is exact: [`OdometryControl::apply`] to `prev` gives `next`.
    pub fn between(prev: &Pose2, next: &Pose2) -> Self {
        let dx = next.x - prev.x;
        let dy = next.y - prev.y;
        let distance = dx.hypot(dy);
        let (rot1, trans) = if distance < ROT1_MIN_TRANSLATION_M {
            let (s, c) = prev.theta.sin_cos();
            (0.0, dx * c + dy * s)
        } else {
            let bearing = normalize_angle(dy.atan2(dx) - prev.theta);
            if bearing.abs() > std::f64::consts::FRAC_PI_2 {
                // Backwards: the bearing of the tail, and a negative translation.
                (normalize_angle(bearing - std::f64::consts::PI), -distance)
            } else {
                (bearing, distance)
            }
        };
        let rot2 = normalize_angle(next.theta - prev.theta - rot1);
        Self { rot1, trans, rot2 }
    }

    /// The same motion decomposed the other way round: rot1 turned by pi and the translation
    /// negated (a forward move read as a reverse of the tail, or back). `apply` gives the same
    /// pose; the motion model's density compares a hypothesis in whichever form is nearer the
    /// odometry's, so its value does not jump where a bearing crosses +-pi/2.
    pub fn flipped(&self) -> Self {
        let rot1 = normalize_angle(self.rot1 + std::f64::consts::PI);
        Self {
            rot1,
            trans: -self.trans,
            rot2: normalize_angle(self.rot2 - std::f64::consts::PI),
        }
    }

    /// Applies the control to a pose in any frame (the noise-free odometry motion model).
    pub fn apply(&self, pose: &Pose2) -> Pose2 {
        let heading = pose.theta + self.rot1;
        Pose2 {
            x: pose.x + self.trans * heading.cos(),
            y: pose.y + self.trans * heading.sin(),
            theta: normalize_angle(heading + self.rot2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compose_inverse_is_identity() {
        let p = Pose2::new(1.5, -2.0, 0.7);
        let id = p.compose(&p.inverse());
        assert!(id.x.abs() < 1e-12 && id.y.abs() < 1e-12 && id.theta.abs() < 1e-12);
    }

    #[test]
    fn control_between_reproduces_the_motion() {
        let a = Pose2::new(1.0, 2.0, 0.3);
        let b = Pose2::new(1.4, 2.9, -2.8);
        let u = OdometryControl::between(&a, &b);
        let c = u.apply(&a);
        assert!((c.x - b.x).abs() < 1e-12 && (c.y - b.y).abs() < 1e-12);
        assert!(normalize_angle(c.theta - b.theta).abs() < 1e-12);
        // The control is frame-independent: applied to another start it moves the same way.
        let start = Pose2::new(-3.0, 0.5, 1.9);
        let moved = u.apply(&start);
        let rel = start.inverse().compose(&moved);
        let rel_ab = a.inverse().compose(&b);
        assert!((rel.x - rel_ab.x).abs() < 1e-12 && (rel.y - rel_ab.y).abs() < 1e-12);
    }

    #[test]
    fn pure_rotation_goes_into_rot2() {
        let a = Pose2::new(0.0, 0.0, 0.0);
        let b = Pose2::new(0.0, 0.0, 1.0);
        let u = OdometryControl::between(&a, &b);
        assert_eq!(u.rot1, 0.0);
        assert_eq!(u.trans, 0.0);
        assert!((u.rot2 - 1.0).abs() < 1e-15);
    }

    #[test]
    fn normalize_wraps_into_half_open_interval() {
        assert!((normalize_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(0.25) - 0.25).abs() < 1e-15);
    }
}
