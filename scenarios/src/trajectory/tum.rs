//! TUM trajectories: one pose per line, `timestamp tx ty tz qx qy qz qw` (seconds, metres, a
//! unit quaternion), `#` comments and blank lines ignored, as `evo` and the TUM RGB-D tools
//! read them. The planar pose is (tx, ty) and the quaternion's yaw.

use std::path::Path;

use localizers::Pose2;

use super::error::{Location, TrajectoryError};
use super::types::StampedPose;
use crate::rosbag::messages::Quaternion;

/// How far from unit length a quaternion may be (TUM files often print 6-9 decimals).
const UNIT_TOLERANCE: f64 = 1e-3;

/// Parses TUM text; `file` is only for the messages. Timestamps must increase strictly.
pub fn parse_tum(text: &str, file: &Path) -> Result<Vec<StampedPose>, TrajectoryError> {
    let mut out: Vec<StampedPose> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let at = |what: String| TrajectoryError::at(file, Location::Line(i + 1), what);
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.len() != 8 {
            return Err(at(format!(
                "expected 8 fields `timestamp tx ty tz qx qy qz qw`, found {}",
                fields.len()
            )));
        }
        const NAMES: [&str; 8] = ["timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"];
        let mut v = [0.0; 8];
        for (k, f) in fields.iter().enumerate() {
            v[k] = f
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    at(format!(
                        "field {} (`{}`): expected a finite number, found `{f}`",
                        k + 1,
                        NAMES[k]
                    ))
                })?;
        }
        let q = Quaternion {
            x: v[4],
            y: v[5],
            z: v[6],
            w: v[7],
        };
        let norm = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(at(format!(
                "quaternion (qx qy qz qw) has norm {norm:.6}, expected 1"
            )));
        }
        if let Some(prev) = out.last()
            && v[0] <= prev.t
        {
            return Err(at(format!(
                "timestamp {} does not increase (previous {})",
                fields[0], prev.t
            )));
        }
        out.push(StampedPose {
            t: v[0],
            pose: Pose2::new(v[1], v[2], q.yaw()),
        });
    }
    if out.is_empty() {
        return Err(TrajectoryError::at(
            file,
            Location::File,
            "no poses (expected TUM lines `timestamp tx ty tz qx qy qz qw`)",
        ));
    }
    Ok(out)
}

/// Reads a TUM file.
pub fn read_tum(file: &Path) -> Result<Vec<StampedPose>, TrajectoryError> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| TrajectoryError::at(file, Location::File, format!("cannot read: {e}")))?;
    parse_tum(&text, file)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(text: &str) -> Result<Vec<StampedPose>, TrajectoryError> {
        parse_tum(text, Path::new("est.tum"))
    }

    #[test]
    fn reads_poses_and_yaw() {
        let t = p(
            "# t x y z qx qy qz qw\n\n0.1 1 2 0 0 0 0.707106781 0.707106781\n0.2 1.5 2 0 0 0 0 1\n",
        )
        .unwrap();
        assert_eq!(t.len(), 2);
        assert_eq!((t[0].t, t[0].pose.x, t[0].pose.y), (0.1, 1.0, 2.0));
        assert!((t[0].pose.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-8);
        assert_eq!(t[1].pose.theta, 0.0);
    }

    #[test]
    fn malformed_lines_are_named() {
        let e = p("0.1 1 2 0 0 0 0 1\n0.2 1 2 0 0 0 1\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "est.tum:2: expected 8 fields `timestamp tx ty tz qx qy qz qw`, found 7"
        );
        let e = p("0.1 1 x 0 0 0 0 1\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "est.tum:1: field 3 (`ty`): expected a finite number, found `x`"
        );
        let e = p("0.1 1 2 0 0 0 0 2\n").unwrap_err();
        assert!(e.to_string().starts_with("est.tum:1: quaternion"), "{e}");
        let e = p("#c\n0.2 1 2 0 0 0 0 1\n0.2 1 2 0 0 0 0 1\n").unwrap_err();
        assert_eq!(e.location, Location::Line(3));
        let e = p("# only a comment\n").unwrap_err();
        assert_eq!(e.location, Location::File);
        let e = p("0.1 nan 2 0 0 0 0 1\n").unwrap_err();
        assert!(e.to_string().contains("`tx`"), "{e}");
    }
}
