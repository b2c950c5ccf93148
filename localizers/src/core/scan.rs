//! A laser scan in `sensor_msgs/LaserScan` form and the pose of the sensor on the robot.

use serde::{Deserialize, Serialize};

use super::pose::Pose2;

/// One scan, as `sensor_msgs/LaserScan` carries it: beam `i` points at
/// `angle_min + i * angle_increment` in the sensor frame. A reading beyond `range_max` (no
/// return) is `+inf`, never a fake number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaserScan {
    /// Angle of the first beam in the sensor frame, radians.
    pub angle_min: f64,
    /// Angle between consecutive beams, radians (negative for a clockwise scan).
    pub angle_increment: f64,
    /// Minimum valid range, metres.
    pub range_min: f64,
    /// Maximum range, metres.
    pub range_max: f64,
    /// Measured ranges, metres; `+inf` means no return within `range_max`.
    pub ranges: Vec<f32>,
}

impl LaserScan {
    /// Bearing of beam `i` in the sensor frame, radians.
    pub fn bearing(&self, i: usize) -> f64 {
        self.angle_min + i as f64 * self.angle_increment
    }

    /// True when reading `i` is a max-range reading (no return).
    pub fn is_max_range(&self, i: usize) -> bool {
        let r = self.ranges[i] as f64;
        !r.is_finite() || r >= self.range_max
    }

    /// True when reading `i` is a usable return: finite, within `[range_min, range_max)`.
    pub fn is_valid_return(&self, i: usize) -> bool {
        let r = self.ranges[i] as f64;
        r.is_finite() && r >= self.range_min && r < self.range_max
    }
}

/// Where the LiDAR sits on the robot, projected to the plane.
///
/// `pose` is the sensor origin and heading in the robot's base frame. A sensor mounted upside
/// down (rolled by pi) scans clockwise: `inverted` is then true and a bearing `b` in the
/// sensor frame points at `pose.theta - b` in the base frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SensorMount {
    /// Sensor origin and heading in the base frame.
    pub pose: Pose2,
    /// True when the sensor is mounted upside down (roll = pi), so its scan runs clockwise.
    pub inverted: bool,
}

impl SensorMount {
    /// Direction of a sensor-frame bearing in the robot's base frame, radians.
    pub fn bearing_in_base(&self, bearing: f64) -> f64 {
        if self.inverted {
            self.pose.theta - bearing
        } else {
            self.pose.theta + bearing
        }
    }

    /// The sensor's pose in the map frame for a robot base at `base` (the sensor's heading
    /// is that of its zero bearing).
    pub fn sensor_pose(&self, base: &Pose2) -> Pose2 {
        base.compose(&self.pose)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverted_mount_runs_clockwise() {
        let m = SensorMount {
            pose: Pose2::new(0.1, 0.0, 0.0),
            inverted: true,
        };
        assert!((m.bearing_in_base(0.5) + 0.5).abs() < 1e-15);
        let up = SensorMount {
            pose: Pose2::new(0.1, 0.0, 0.2),
            inverted: false,
        };
        assert!((up.bearing_in_base(0.5) - 0.7).abs() < 1e-15);
    }

    #[test]
    fn max_range_and_valid_returns() {
        let s = LaserScan {
            angle_min: 0.0,
            angle_increment: 0.1,
            range_min: 0.12,
            range_max: 12.0,
            ranges: vec![f32::INFINITY, 0.05, 3.0, 12.0],
        };
        assert!(s.is_max_range(0) && !s.is_valid_return(0));
        assert!(!s.is_max_range(1) && !s.is_valid_return(1));
        assert!(s.is_valid_return(2));
        assert!(s.is_max_range(3));
        assert!((s.bearing(2) - 0.2).abs() < 1e-15);
    }
}
