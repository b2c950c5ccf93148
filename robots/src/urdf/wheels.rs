//! Drive wheels: which joints drive, on which side, and how the robot is driven.
//!
//! A drive joint is a `continuous` or `revolute` joint whose axis, expressed in the base frame,
//! is the wheel axle (the base's y axis, either sign, within 18 degrees), and whose child is
//! not named like a caster (casters spin about an axle too, but are passive). Between the base
//! and the wheel there may be suspension: prismatic or revolute joints (the TurtleBot 4's
//! `wheel_drop_*_joint`), taken at their zero position like every pose here; a continuous,
//! floating or planar joint on the way means the wheel is not carried by the chassis.
//!
//! By default the candidates decide the drive: one per side is a differential drive, the same
//! number (two or more) per side a skid steer with every wheel driven (the ROSbot 2 and 2R);
//! anything else must be named ([`crate::UrdfOptions::drive_joints`], which always makes a
//! differential drive of the two named). Left is positive y (REP-103: x forward, y left).
//! Wheel positions are the joint origins in the base frame (the wheel centre); the radius is
//! [`super::wheel_radius`]'s. The sign of a joint's axis is irrelevant: the simulation's wheel
//! speed is positive when it rolls the robot forward.

use serde::{Deserialize, Serialize};
use urdf_rs::JointType;

use super::error::UrdfError;
use super::provenance::DriveKind;
use super::transform::Transform3;
use super::tree::LinkTree;

/// Which side of the robot a wheel is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Positive y.
    Left,
    /// Negative y.
    Right,
}

/// One drive wheel in the base frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelSpec {
    /// The URDF joint driving it.
    pub joint: String,
    /// The wheel link.
    pub link: String,
    /// Which side's command drives it.
    pub side: Side,
    /// Wheel centre x in the base frame, m.
    pub x: f64,
    /// Wheel centre y in the base frame, m (positive = left).
    pub y: f64,
    /// Height of the wheel centre in the base frame, m (for the radius fallback).
    pub z: f64,
    /// Rolling radius, m.
    pub radius: f64,
}

/// The driven joints, by side, each side front wheel first.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveJoints {
    /// Differential or skid steer.
    pub kind: DriveKind,
    /// Left joints (indices into the URDF's joints).
    pub left: Vec<usize>,
    /// Right joints.
    pub right: Vec<usize>,
}

/// Smallest |axis . y| for an axle joint (cos 18 deg).
const AXLE_ALIGNMENT: f64 = 0.95;

/// Finds the drive joints of link `base`: the two `named` ones, or by the rules above.
pub fn derive_drive_joints(
    tree: &LinkTree<'_>,
    base: usize,
    named: Option<&[String; 2]>,
    source_name: &str,
) -> Result<DriveJoints, UrdfError> {
    let robot = tree.robot();
    let candidates: Vec<usize> = (0..robot.joints.len())
        .filter(|&j| {
            !robot.joints[j]
                .child
                .link
                .to_ascii_lowercase()
                .contains("caster")
        })
        .filter(|&j| axle_check(tree, base, j).is_ok())
        .collect();
    let listed = describe(tree, base, &candidates);
    let y = |j: usize| joint_frame(tree, base, j).translation[1];
    if let Some(pair) = named {
        return named_pair(tree, base, pair, &listed, source_name);
    }
    let side = |keep: fn(f64) -> bool| -> Vec<usize> {
        let mut s: Vec<usize> = candidates.iter().copied().filter(|&j| keep(y(j))).collect();
        // Front wheel first: the side's representative in reports.
        s.sort_by(|&a, &b| {
            let x = |j: usize| joint_frame(tree, base, j).translation[0];
            x(b).total_cmp(&x(a))
        });
        s
    };
    let (left, right) = (side(|y| y > 0.0), side(|y| y < 0.0));
    let centred = candidates.len() - left.len() - right.len();
    match (left.len(), right.len(), centred) {
        (1, 1, 0) => Ok(DriveJoints {
            kind: DriveKind::Differential,
            left,
            right,
        }),
        (l, r, 0) if l == r && l >= 2 => Ok(DriveJoints {
            kind: DriveKind::SkidSteer,
            left,
            right,
        }),
        (l, r, _) if candidates.len() > 2 && l > 0 && r > 0 => {
            Err(UrdfError::AmbiguousDriveJoints {
                source_name: source_name.to_string(),
                candidates: listed,
            })
        }
        (l, r, _) => {
            let names: Vec<&str> = candidates
                .iter()
                .map(|&j| robot.joints[j].name.as_str())
                .collect();
            let names = if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            };
            Err(UrdfError::NoDriveJoints {
                source_name: source_name.to_string(),
                found: if candidates.len() >= 2 && (l == 0 || r == 0) {
                    format!("{names} (both on the same side of the base)")
                } else {
                    names
                },
            })
        }
    }
}

/// The two `named` joints as a differential drive, each checked as an axle and the left one
/// left of the right one; errors list the `listed` candidates.
fn named_pair(
    tree: &LinkTree<'_>,
    base: usize,
    [left, right]: &[String; 2],
    listed: &str,
    source_name: &str,
) -> Result<DriveJoints, UrdfError> {
    let robot = tree.robot();
    let y = |j: usize| joint_frame(tree, base, j).translation[1];
    let mut found = [0; 2];
    for (slot, name) in found.iter_mut().zip([left, right]) {
        let bad = |problem: String| UrdfError::BadDriveJoint {
            source_name: source_name.to_string(),
            joint: name.clone(),
            problem,
            candidates: listed.to_string(),
        };
        let j = robot
            .joints
            .iter()
            .position(|j| &j.name == name)
            .ok_or_else(|| bad("no joint has this name".to_string()))?;
        axle_check(tree, base, j).map_err(bad)?;
        *slot = j;
    }
    let (yl, yr) = (y(found[0]), y(found[1]));
    if yl <= yr {
        return Err(UrdfError::BadDriveJoint {
            source_name: source_name.to_string(),
            joint: left.clone(),
            problem: format!(
                "named as the left wheel but it is at y = {yl} m, not left of {right:?} at \
                 y = {yr} m"
            ),
            candidates: listed.to_string(),
        });
    }
    Ok(DriveJoints {
        kind: DriveKind::Differential,
        left: vec![found[0]],
        right: vec![found[1]],
    })
}

/// `name at (x, y)` for each joint, comma-separated, or `none`.
fn describe(tree: &LinkTree<'_>, base: usize, joints: &[usize]) -> String {
    if joints.is_empty() {
        return "none".to_string();
    }
    joints
        .iter()
        .map(|&j| {
            let t = joint_frame(tree, base, j).translation;
            format!(
                "{} at ({:.4}, {:.4})",
                tree.robot().joints[j].name,
                t[0],
                t[1]
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The joint frame (its origin, every joint at position zero) in the base frame.
pub fn joint_frame(tree: &LinkTree<'_>, base: usize, j: usize) -> Transform3 {
    let child = tree
        .link(&tree.robot().joints[j].child.link)
        .expect("tree checked");
    tree.pose_in(child, base)
}

/// Ok when joint `j` is a rotary joint about the base's y axis, carried by the base through
/// fixed joints or suspension (see the module docs).
fn axle_check(tree: &LinkTree<'_>, base: usize, j: usize) -> Result<(), String> {
    let joint = &tree.robot().joints[j];
    if !matches!(
        joint.joint_type,
        JointType::Continuous | JointType::Revolute
    ) {
        return Err(format!(
            "is {:?}, expected a continuous or revolute joint",
            joint.joint_type
        ));
    }
    let parent = tree.link(&joint.parent.link).expect("tree checked");
    if let Some(moving) = tree.first_unfollowable_joint_between(parent, base) {
        return Err(format!(
            "hangs off the base through the {:?} joint {:?}",
            tree.robot().joints[moving].joint_type,
            tree.robot().joints[moving].name
        ));
    }
    let a = joint.axis.xyz.0;
    let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    if norm == 0.0 {
        return Err("has a zero axis".to_string());
    }
    let axis = joint_frame(tree, base, j).rotate([a[0] / norm, a[1] / norm, a[2] / norm]);
    if axis[1].abs() < AXLE_ALIGNMENT {
        return Err(format!(
            "turns about ({:.3}, {:.3}, {:.3}) in the base frame, expected the wheel axle (0, +-1, 0)",
            axis[0], axis[1], axis[2]
        ));
    }
    Ok(())
}

/// Ground-contact points of the passive supports: every link named like a caster, at its
/// origin in the base frame (x, y), m. Used to share the weight between wheels and casters.
pub fn caster_points(tree: &LinkTree<'_>, base: usize) -> Vec<[f64; 2]> {
    tree.robot()
        .links
        .iter()
        .enumerate()
        .filter(|(_, l)| l.name.to_ascii_lowercase().contains("caster"))
        .map(|(i, _)| {
            let t = tree.pose_in(i, base).translation;
            [t[0], t[1]]
        })
        .collect()
}
