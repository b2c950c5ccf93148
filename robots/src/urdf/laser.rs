//! The LiDAR mount: the laser link's pose in the base frame.
//!
//! Resolved through the fixed-joint chain to any depth (`base_link -> laser_mount -> laser`,
//! or via a `base_footprint` above or below the base). A mount rolled by pi (upside down, the
//! MP-400's `rpy="0 3.14 3.14"` is the same rotation) has its z axis pointing down, so its scan
//! angles run clockwise seen from above: [`LaserMount::inverted`].

use serde::{Deserialize, Serialize};

use super::error::UrdfError;
use super::tree::LinkTree;

/// Pose of the laser link in the base frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaserMount {
    /// The laser link's name.
    pub link: String,
    /// Position in the base frame, m.
    pub x: f64,
    /// Position in the base frame, m.
    pub y: f64,
    /// Height above the base frame, m.
    pub z: f64,
    /// Roll (about x), rad, URDF convention `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub roll: f64,
    /// Pitch (about y), rad.
    pub pitch: f64,
    /// Yaw (about z), rad.
    pub yaw: f64,
}

impl LaserMount {
    /// True when the laser's z axis points down (mounted upside down): its scan runs clockwise.
    pub fn inverted(&self) -> bool {
        // z-component of the laser's z axis in the base frame, R[2][2] = cos(pitch) cos(roll).
        self.pitch.cos() * self.roll.cos() < 0.0
    }

    /// The mount as a planar pose `(x, y, yaw)`: the heading of the laser's x axis (its angle 0
    /// ray) projected on the ground, rad.
    pub fn planar(&self) -> (f64, f64, f64) {
        // Column 0 of R is (cos y cos p, sin y cos p, -sin p); cos p >= 0 for pitch in
        // [-pi/2, pi/2], so its ground heading is the yaw.
        (self.x, self.y, self.yaw)
    }
}

/// ROS names tried in order when the caller does not name the laser link.
pub const LASER_NAMES: [&str; 10] = [
    "base_scan",
    "laser",
    "laser_link",
    "lidar_link",
    "base_laser",
    "base_laser_link",
    "laser_frame",
    "lidar",
    "scan",
    "lidar_frame",
];

/// The laser mount, and a warning when the chain to it passes a moving joint taken at zero.
#[derive(Debug, Clone, PartialEq)]
pub struct DerivedLaser {
    /// The mount.
    pub mount: LaserMount,
    /// Set when the link hangs on prismatic or revolute joints (taken at position zero).
    pub warning: Option<String>,
}

/// Finds the laser link (named, or by the rules in [`LASER_NAMES`]) and its mount pose.
///
/// Prismatic and revolute joints on the way are taken at their zero position (with a
/// warning); a continuous, floating or planar one is refused, as what hangs on it spins.
pub fn derive_laser(
    tree: &LinkTree<'_>,
    base: usize,
    named: Option<&str>,
    source_name: &str,
) -> Result<DerivedLaser, UrdfError> {
    let robot = tree.robot();
    let link = match named {
        Some(name) => tree.link(name).ok_or_else(|| UrdfError::UnknownLink {
            source_name: source_name.to_string(),
            name: name.to_string(),
            role: "laser link",
            known: tree.link_names(),
        })?,
        None => find_laser_link(tree, base, source_name)?,
    };
    if let Some(j) = tree.first_unfollowable_joint_between(link, base) {
        return Err(UrdfError::NotRigid {
            source_name: source_name.to_string(),
            link: robot.links[link].name.clone(),
            joint: robot.joints[j].name.clone(),
        });
    }
    let moving: Vec<&str> = tree
        .moving_joints_between(link, base)
        .into_iter()
        .map(|j| robot.joints[j].name.as_str())
        .collect();
    let warning = (!moving.is_empty()).then(|| {
        format!(
            "laser link {:?} hangs on the moving joint(s) {}: taken at position zero",
            robot.links[link].name,
            moving.join(", ")
        )
    });
    Ok(DerivedLaser {
        mount: mount(tree, base, link),
        warning,
    })
}

/// The pose of link `link` in the base frame, as a mount.
fn mount(tree: &LinkTree<'_>, base: usize, link: usize) -> LaserMount {
    let pose = tree.pose_in(link, base);
    let [roll, pitch, yaw] = pose.rpy();
    let [x, y, z] = pose.translation;
    LaserMount {
        link: tree.robot().links[link].name.clone(),
        x,
        y,
        z,
        roll,
        pitch,
        yaw,
    }
}

/// The laser link by the rules in [`LASER_NAMES`]; several laser-like links are refused with
/// their poses, so the caller can choose.
fn find_laser_link(
    tree: &LinkTree<'_>,
    base: usize,
    source_name: &str,
) -> Result<usize, UrdfError> {
    let robot = tree.robot();
    Ok(match LASER_NAMES.iter().find_map(|n| tree.link(n)) {
        Some(l) => l,
        None => {
            let like: Vec<usize> = (0..robot.links.len())
                .filter(|&i| {
                    let n = robot.links[i].name.to_ascii_lowercase();
                    ["laser", "lidar", "scan"].iter().any(|k| n.contains(k))
                })
                .collect();
            match like.as_slice() {
                [one] => *one,
                [] => {
                    return Err(UrdfError::NoLaserLink {
                        source_name: source_name.to_string(),
                        tried: format!(
                            "{}, or any name containing laser/lidar/scan",
                            LASER_NAMES.join(", ")
                        ),
                    });
                }
                many => {
                    let n: Vec<String> = many
                        .iter()
                        .map(|&i| {
                            let m = mount(tree, base, i);
                            format!(
                                "{} at (x {:.4}, y {:.4}, z {:.4}, yaw {:.1} deg)",
                                m.link,
                                m.x,
                                m.y,
                                m.z,
                                m.yaw.to_degrees()
                            )
                        })
                        .collect();
                    return Err(UrdfError::AmbiguousLaserLink {
                        source_name: source_name.to_string(),
                        candidates: n.join(", "),
                        links: many.iter().map(|&i| mount(tree, base, i).link).collect(),
                    });
                }
            }
        }
    })
}
