//! Rigid 3-D transforms for resolving URDF joint chains.
//!
//! URDF `<origin xyz rpy>` means: rotate by roll about X, then pitch about Y, then yaw about Z,
//! all about the FIXED parent axes, i.e. `R = Rz(yaw) * Ry(pitch) * Rx(roll)` (the URDF spec,
//! same convention as ROS `tf2::Matrix3x3::setRPY`). Everything here is f64: the model numbers
//! are compared against fixture values to 1e-6 and must not pick up f32 rounding.

/// A rigid transform `p_parent = rotation * p_child + translation`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform3 {
    /// Row-major rotation matrix (child axes expressed in the parent frame are its columns).
    pub rotation: [[f64; 3]; 3],
    /// Origin of the child frame in the parent frame, metres.
    pub translation: [f64; 3],
}

impl Transform3 {
    /// The identity transform.
    pub const IDENTITY: Transform3 = Transform3 {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0, 0.0, 0.0],
    };

    /// Builds the transform of a URDF `<origin xyz=".." rpy=".."/>`.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Transform3 {
        let (sr, cr) = rpy[0].sin_cos();
        let (sp, cp) = rpy[1].sin_cos();
        let (sy, cy) = rpy[2].sin_cos();
        // Rz(y) * Ry(p) * Rx(r), expanded.
        let rotation = [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ];
        Transform3 {
            rotation,
            translation: xyz,
        }
    }

    /// `self * other`: first `other` (child in self's child frame), then `self`.
    pub fn compose(&self, other: &Transform3) -> Transform3 {
        let mut rotation = [[0.0; 3]; 3];
        for (i, row) in rotation.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = (0..3)
                    .map(|k| self.rotation[i][k] * other.rotation[k][j])
                    .sum();
            }
        }
        let moved = self.rotate(other.translation);
        Transform3 {
            rotation,
            translation: [
                moved[0] + self.translation[0],
                moved[1] + self.translation[1],
                moved[2] + self.translation[2],
            ],
        }
    }

    /// The inverse transform (rotation transposed).
    pub fn inverse(&self) -> Transform3 {
        let r = &self.rotation;
        let rotation = [
            [r[0][0], r[1][0], r[2][0]],
            [r[0][1], r[1][1], r[2][1]],
            [r[0][2], r[1][2], r[2][2]],
        ];
        let t = self.translation;
        let inv = Transform3 {
            rotation,
            translation: [0.0; 3],
        };
        let back = inv.rotate(t);
        Transform3 {
            rotation,
            translation: [-back[0], -back[1], -back[2]],
        }
    }

    /// Rotates a vector (no translation).
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.rotation;
        [
            r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
            r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
            r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2],
        ]
    }

    /// Maps a point of the child frame into the parent frame.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let v = self.rotate(p);
        [
            v[0] + self.translation[0],
            v[1] + self.translation[1],
            v[2] + self.translation[2],
        ]
    }

    /// Roll, pitch, yaw (radians) with `R = Rz(yaw) Ry(pitch) Rx(roll)`, pitch in [-pi/2, pi/2].
    ///
    /// At the gimbal lock (|pitch| = pi/2) roll is reported as 0 and the whole rotation about
    /// the vertical goes into yaw, as urdfdom's `getRPY` does.
    pub fn rpy(&self) -> [f64; 3] {
        let r = &self.rotation;
        let sin_pitch = (-r[2][0]).clamp(-1.0, 1.0);
        if sin_pitch.abs() > 1.0 - 1e-12 {
            let pitch = sin_pitch.asin();
            let yaw = (-r[0][1]).atan2(r[1][1]);
            return [0.0, pitch, yaw];
        }
        let roll = r[2][1].atan2(r[2][2]);
        let pitch = sin_pitch.asin();
        let yaw = r[1][0].atan2(r[0][0]);
        [roll, pitch, yaw]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn rpy_round_trips() {
        let rpy = [0.3, -0.4, 2.0];
        let t = Transform3::from_xyz_rpy([1.0, 2.0, 3.0], rpy);
        assert!(close(t.rpy(), rpy), "{:?}", t.rpy());
    }

    #[test]
    fn pitch_pi_yaw_pi_is_roll_pi() {
        // The MP-400 writes its upside-down laser as rpy = (0, pi, pi): the same rotation as
        // roll = pi, which is diag(1, -1, -1).
        let t = Transform3::from_xyz_rpy([0.0; 3], [0.0, PI, PI]);
        let r = t.rotation;
        assert!(close(r[0], [1.0, 0.0, 0.0]) && close(r[1], [0.0, -1.0, 0.0]));
        assert!((t.rpy()[0].abs() - PI).abs() < 1e-12);
    }

    #[test]
    fn compose_then_inverse_is_identity() {
        let a = Transform3::from_xyz_rpy([0.1, -0.2, 0.3], [0.5, 0.2, -1.0]);
        let b = Transform3::from_xyz_rpy([1.0, 0.0, -0.5], [-0.3, 0.1, 0.7]);
        let ab = a.compose(&b);
        let back = a.inverse().compose(&ab);
        assert!(close(back.translation, b.translation));
        for i in 0..3 {
            assert!(close(back.rotation[i], b.rotation[i]));
        }
        // A known point: the child's origin lands at a's translation + a's rotation of b's.
        let p = ab.apply([0.0; 3]);
        assert!(close(p, a.apply(b.translation)));
    }
}
