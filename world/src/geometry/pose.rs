//! `world::Pose2`: a planar pose in the world frame (REP-103: x right, y up, yaw
//! counter-clockwise, metres and radians).

use serde::{Deserialize, Serialize};

/// A planar pose: position `(x, y)` in metres and heading `yaw` in radians (counter-clockwise
/// from +x). This is the world crate's public pose type; physics runs in f32 internally and is
/// converted at the boundary.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose2 {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians, counter-clockwise.
    pub yaw: f64,
}

impl Pose2 {
    /// A pose from its components.
    pub const fn new(x: f64, y: f64, yaw: f64) -> Self {
        Pose2 { x, y, yaw }
    }

    /// `self ⊕ local`: the pose `local`, given in this pose's frame, expressed in the parent frame.
    pub fn compose(&self, local: &Pose2) -> Pose2 {
        let (s, c) = self.yaw.sin_cos();
        Pose2 {
            x: self.x + c * local.x - s * local.y,
            y: self.y + s * local.x + c * local.y,
            yaw: normalize_angle(self.yaw + local.yaw),
        }
    }

    /// Transforms a point given in this pose's frame into the parent frame.
    pub fn transform_point(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.yaw.sin_cos();
        (self.x + c * x - s * y, self.y + s * x + c * y)
    }

    /// True when all three components are finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.yaw.is_finite()
    }

    /// Converts to rapier's (f32) pose.
    pub fn to_physics(&self) -> rapier2d::math::Pose {
        rapier2d::math::Pose::new(
            rapier2d::math::Vector::new(self.x as f32, self.y as f32),
            self.yaw as f32,
        )
    }

    /// Converts from rapier's (f32) pose.
    pub fn from_physics(pose: &rapier2d::math::Pose) -> Pose2 {
        Pose2 {
            x: pose.translation.x as f64,
            y: pose.translation.y as f64,
            yaw: pose.rotation.angle() as f64,
        }
    }
}

/// Wraps an angle into `(-pi, pi]`.
pub fn normalize_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut r = a % two_pi;
    if r <= -std::f64::consts::PI {
        r += two_pi;
    } else if r > std::f64::consts::PI {
        r -= two_pi;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn compose_rotates_the_local_offset() {
        let p = Pose2::new(1.0, 2.0, PI / 2.0);
        let q = p.compose(&Pose2::new(1.0, 0.0, PI / 2.0));
        assert!((q.x - 1.0).abs() < 1e-12 && (q.y - 3.0).abs() < 1e-12);
        assert!((q.yaw - PI).abs() < 1e-12);
    }

    #[test]
    fn normalize_wraps_into_half_open_interval() {
        assert!((normalize_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-0.5) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn physics_round_trip_keeps_f32_precision() {
        let p = Pose2::new(6.0, 4.75, 0.3);
        let q = Pose2::from_physics(&p.to_physics());
        assert!((q.x - p.x).abs() < 1e-6 && (q.y - p.y).abs() < 1e-6);
        assert!((q.yaw - p.yaw).abs() < 1e-6);
    }
}
