//! Conversions between the localizer's types and the protocol's messages: what the harness
//! sends for a tick (the odometry pose and the scan, `+inf` as `null`), and how an answer's
//! estimate and particles become the [`localizers`] crate's values.

use localizers::{Estimate, LaserScan, Pose2, WeightedPose, normalize_angle};

use super::protocol::{PoseMsg, ScanMsg, ToLocalizer};

/// A pose as the protocol's `{x, y, yaw}`.
pub(super) fn pose_msg(p: &Pose2) -> PoseMsg {
    PoseMsg {
        x: p.x,
        y: p.y,
        yaw: p.theta,
    }
}

/// The tick message for the scan at `stamp` seconds, taken at odometry pose `odom_pose`.
pub(super) fn tick_message(
    seq: u64,
    stamp: f64,
    odom_pose: &Pose2,
    scan: &LaserScan,
    want_particles: bool,
) -> ToLocalizer {
    ToLocalizer::Tick {
        seq,
        stamp,
        odom: pose_msg(odom_pose),
        scan: ScanMsg {
            angle_min: scan.angle_min,
            angle_increment: scan.angle_increment,
            range_min: scan.range_min,
            range_max: scan.range_max,
            ranges: scan
                .ranges
                .iter()
                .map(|&r| r.is_finite().then_some(r))
                .collect(),
        },
        want_particles,
    }
}

/// An answer's estimate: the heading normalized, a missing covariance zero, a missing mass 1.
pub(super) fn estimate_of(
    pose: &PoseMsg,
    covariance: Option<[f64; 9]>,
    mass: Option<f64>,
) -> Estimate {
    let cov = covariance.unwrap_or([0.0; 9]);
    Estimate {
        pose: Pose2::new(pose.x, pose.y, normalize_angle(pose.yaw)),
        covariance: std::array::from_fn(|r| std::array::from_fn(|c| cov[r * 3 + c])),
        mass: mass.unwrap_or(1.0),
    }
}

/// An answer's particles `[x, y, yaw, weight]` as weighted poses.
pub(super) fn cloud_of(particles: &[[f64; 4]]) -> Vec<WeightedPose> {
    particles
        .iter()
        .map(|p| WeightedPose {
            pose: Pose2::new(p[0], p[1], p[2]),
            weight: p[3],
        })
        .collect()
}
