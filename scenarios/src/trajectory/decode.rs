//! Decoding the CDR payloads of a pose topic, a `/tf` topic or `/odom` into stamped poses,
//! at their header stamps. A payload that does not decode as its topic's type is reported at
//! its location (byte offset or row).

use serde::de::DeserializeOwned;

use super::error::{Location, TrajectoryError};
use super::raw::{RawBag, RawMessage};
use super::types::StampedPose;
use crate::rosbag::messages::{Odometry, Pose, PoseStamped, PoseWithCovarianceStamped, TfMessage};
use localizers::Pose2;

fn decode<T: DeserializeOwned>(
    file: &std::path::Path,
    m: &RawMessage,
    ty: &str,
) -> Result<T, TrajectoryError> {
    let at = |what: String| {
        TrajectoryError::at(
            file,
            m.location.clone(),
            format!("{} ({ty}): {what}", m.topic),
        )
    };
    if m.data.len() < 4 {
        return Err(at(format!(
            "payload of {} bytes, expected a 4-byte CDR encapsulation header",
            m.data.len()
        )));
    }
    let body = &m.data[4..];
    let r = match (m.data[0], m.data[1]) {
        (0x00, 0x01) => cdr_encoding::from_bytes::<T, byteorder::LittleEndian>(body),
        (0x00, 0x00) => cdr_encoding::from_bytes::<T, byteorder::BigEndian>(body),
        (a, b) => {
            return Err(at(format!(
                "CDR encapsulation {a:02x} {b:02x}, expected 00 01 (little-endian) or 00 00"
            )));
        }
    };
    r.map(|(v, _)| v).map_err(|e| at(format!("CDR: {e}")))
}

fn planar(p: &Pose) -> Pose2 {
    Pose2::new(p.position.x, p.position.y, p.orientation.yaw())
}

fn strip(frame: &str) -> &str {
    frame.trim_start_matches('/')
}

/// The stamped poses on `topic` (PoseWithCovarianceStamped, PoseStamped or Odometry), in
/// stamp order.
pub fn pose_stream(
    bag: &RawBag,
    topic: &str,
    file: &std::path::Path,
) -> Result<Vec<StampedPose>, TrajectoryError> {
    let ty = bag.type_of(topic).unwrap_or_default().to_string();
    let mut out = Vec::new();
    for m in bag.messages.iter().filter(|m| m.topic == topic) {
        let (stamp, pose) = match ty.as_str() {
            "geometry_msgs/msg/PoseWithCovarianceStamped" => {
                let v: PoseWithCovarianceStamped = decode(file, m, &ty)?;
                (v.header.stamp, v.pose.pose)
            }
            "geometry_msgs/msg/PoseStamped" => {
                let v: PoseStamped = decode(file, m, &ty)?;
                (v.header.stamp, v.pose)
            }
            "nav_msgs/msg/Odometry" => {
                let v: Odometry = decode(file, m, &ty)?;
                (v.header.stamp, v.pose.pose)
            }
            other => {
                return Err(TrajectoryError::at(
                    file,
                    Location::File,
                    format!(
                        "topic {topic} is {other}, expected geometry_msgs/msg/PoseWithCovarianceStamped, PoseStamped or nav_msgs/msg/Odometry"
                    ),
                ));
            }
        };
        out.push(StampedPose {
            t: stamp.secs(),
            pose: planar(&pose),
        });
    }
    sort(&mut out);
    Ok(out)
}

/// The `parent` -> `child` transforms on a `tf2_msgs/TFMessage` topic, in stamp order.
pub fn transforms(
    bag: &RawBag,
    topic: &str,
    parent: &str,
    child: &str,
    file: &std::path::Path,
) -> Result<Vec<StampedPose>, TrajectoryError> {
    let mut out = Vec::new();
    for m in bag.messages.iter().filter(|m| m.topic == topic) {
        let v: TfMessage = decode(file, m, "tf2_msgs/msg/TFMessage")?;
        for tf in v.transforms {
            if strip(&tf.header.frame_id) == parent && strip(&tf.child_frame_id) == child {
                let tr = tf.transform;
                out.push(StampedPose {
                    t: tf.header.stamp.secs(),
                    pose: Pose2::new(tr.translation.x, tr.translation.y, tr.rotation.yaw()),
                });
            }
        }
    }
    sort(&mut out);
    Ok(out)
}

fn sort(v: &mut [StampedPose]) {
    v.sort_by(|a, b| a.t.total_cmp(&b.t));
}
