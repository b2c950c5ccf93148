//! What a bag shows on top of the sensor data: each localizer's estimate
//! (`geometry_msgs/PoseWithCovarianceStamped`, as Nav2 AMCL publishes `/amcl_pose`) and particle
//! cloud (`geometry_msgs/PoseArray`, as `/particle_cloud` used to be), and the world's events
//! (kidnaps, doors, people) as text markers at the robot's true pose.

use localizers::Pose2;

use super::messages::{
    ColorRgba, CompressedImage, Covariance6, Header, Marker, MarkerArray, MeshFile, Pose,
    PoseArray, PoseWithCovariance, PoseWithCovarianceStamped, Time, Vector3,
};
use super::track::TrackEstimate;
use super::writer::MAP_FRAME;
use crate::log::LogEvent;

fn map_header(t: f64) -> Header {
    Header {
        stamp: Time::from_secs(t),
        frame_id: MAP_FRAME.to_string(),
    }
}

/// An estimate as `/amcl_pose` carries it: covariance over (x, y, yaw) in the 6x6 matrix.
pub fn estimate_msg(t: f64, e: &TrackEstimate) -> PoseWithCovarianceStamped {
    PoseWithCovarianceStamped {
        header: map_header(t),
        pose: PoseWithCovariance {
            pose: Pose::planar(e.pose.x, e.pose.y, e.pose.theta),
            covariance: Covariance6::from_planar(&e.covariance),
        },
    }
}

/// A particle cloud in `map`.
pub fn particle_msg(t: f64, ps: &[Pose2]) -> PoseArray {
    PoseArray {
        header: map_header(t),
        poses: ps.iter().map(|p| Pose::planar(p.x, p.y, p.theta)).collect(),
    }
}

/// `visualization_msgs/Marker::TEXT_VIEW_FACING`.
pub const TEXT_VIEW_FACING: i32 = 9;
/// `visualization_msgs/Marker::ARROW`.
pub const ARROW: i32 = 0;

fn marker(t: f64, id: i32, kind: i32, at: &Pose2, text: String, color: ColorRgba) -> Marker {
    Marker {
        header: map_header(t),
        ns: "locbench_events".to_string(),
        id,
        kind,
        action: 0,
        pose: Pose::planar(at.x, at.y, at.theta),
        scale: if kind == ARROW {
            Vector3 {
                x: 0.5,
                y: 0.08,
                z: 0.08,
            }
        } else {
            Vector3 {
                x: 0.0,
                y: 0.0,
                z: 0.3,
            }
        },
        color,
        lifetime: Time::default(),
        frame_locked: false,
        points: Vec::new(),
        colors: Vec::new(),
        texture_resource: String::new(),
        texture: CompressedImage::default(),
        uv_coordinates: Vec::new(),
        text,
        mesh_resource: String::new(),
        mesh_file: MeshFile::default(),
        mesh_use_embedded_materials: false,
    }
}

/// The events of one tick as markers: a text marker each (its `describe()` text) at the
/// robot's true pose; a kidnap adds an arrow at the pose it was put at. `next_id` numbers
/// markers uniquely across the bag.
pub fn event_markers(t: f64, at: &Pose2, events: &[LogEvent], next_id: &mut i32) -> MarkerArray {
    let mut markers = Vec::new();
    let red = ColorRgba {
        r: 1.0,
        g: 0.2,
        b: 0.2,
        a: 1.0,
    };
    let white = ColorRgba {
        r: 1.0,
        g: 1.0,
        b: 1.0,
        a: 1.0,
    };
    for e in events {
        let color = if matches!(e, LogEvent::Kidnap { .. }) {
            red
        } else {
            white
        };
        markers.push(marker(
            t,
            *next_id,
            TEXT_VIEW_FACING,
            at,
            e.describe(),
            color,
        ));
        *next_id += 1;
        if let LogEvent::Kidnap { to, .. } = e {
            markers.push(marker(t, *next_id, ARROW, to, String::new(), red));
            *next_id += 1;
        }
    }
    MarkerArray { markers }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kidnap_gives_a_text_and_an_arrow() {
        let ev = [
            LogEvent::Kidnap {
                from: Pose2::new(1.0, 1.0, 0.0),
                to: Pose2::new(5.0, 2.0, 1.0),
            },
            LogEvent::Door {
                id: "room_b".into(),
                open: false,
            },
        ];
        let mut id = 7;
        let m = event_markers(3.0, &Pose2::new(1.0, 1.0, 0.0), &ev, &mut id);
        assert_eq!(id, 10);
        assert_eq!(m.markers.len(), 3);
        assert_eq!(m.markers[1].kind, ARROW);
        assert_eq!(m.markers[1].pose.position.x, 5.0);
        assert_eq!(m.markers[2].text, "door room_b closed");
    }

    #[test]
    fn covariance_lands_in_x_y_yaw() {
        let e = TrackEstimate {
            pose: Pose2::new(0.0, 0.0, 0.0),
            covariance: [[1.0, 2.0, 3.0], [2.0, 4.0, 5.0], [3.0, 5.0, 6.0]],
        };
        let c = estimate_msg(0.0, &e).pose.covariance.0;
        assert_eq!(
            (c[0], c[1], c[5], c[7], c[11], c[35]),
            (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
        );
        assert_eq!(c[30], 3.0);
        assert_eq!(c.iter().filter(|v| **v != 0.0).count(), 9);
    }
}
