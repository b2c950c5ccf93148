//! Drive wheels and support points.
//!
//! A drive joint is a `continuous` or `revolute` joint whose axis, expressed in the base frame,
//! is the wheel axle (the base's y axis, either sign, within 18 degrees). By default exactly two
//! such joints must exist, one on each side (left = larger y); otherwise the caller names them.
//! Wheel positions are the joint origins in the base frame (the wheel centre), the separation
//! is the horizontal distance between them (REP-103: x forward, y left), and the radius comes
//! from the wheel link's cylinder or sphere, collision before visual. The sign of each joint's
//! axis is irrelevant: the simulation's wheel speed is positive when it rolls the robot forward.

use serde::{Deserialize, Serialize};
use urdf_rs::JointType;

use super::error::UrdfError;
use super::geometry::wheel_radius;
use super::transform::Transform3;
use super::tree::LinkTree;

/// One drive wheel in the base frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelSpec {
    /// The URDF joint driving it.
    pub joint: String,
    /// The wheel link.
    pub link: String,
    /// Wheel centre x in the base frame, m.
    pub x: f64,
    /// Wheel centre y in the base frame, m (positive = left).
    pub y: f64,
    /// Rolling radius, m.
    pub radius: f64,
}

/// Smallest |axis . y| for an axle joint (cos 18 deg).
const AXLE_ALIGNMENT: f64 = 0.95;

/// Finds `[left, right]` drive wheels of link `base`, by name when `named` is given.
pub fn derive_wheels(
    tree: &LinkTree<'_>,
    base: usize,
    named: Option<&[String; 2]>,
    source_name: &str,
) -> Result<[WheelSpec; 2], UrdfError> {
    let robot = tree.robot();
    let pair = match named {
        Some([left, right]) => {
            let mut found = [0; 2];
            for (slot, name) in found.iter_mut().zip([left, right]) {
                let j = robot
                    .joints
                    .iter()
                    .position(|j| &j.name == name)
                    .ok_or_else(|| UrdfError::BadDriveJoint {
                        source_name: source_name.to_string(),
                        joint: name.clone(),
                        problem: "no joint has this name".to_string(),
                    })?;
                if let Err(problem) = axle_check(tree, base, j) {
                    return Err(UrdfError::BadDriveJoint {
                        source_name: source_name.to_string(),
                        joint: name.clone(),
                        problem,
                    });
                }
                *slot = j;
            }
            found
        }
        None => {
            let candidates: Vec<usize> = (0..robot.joints.len())
                // Caster wheels also spin about an axle but are passive.
                .filter(|&j| {
                    !robot.joints[j]
                        .child
                        .link
                        .to_ascii_lowercase()
                        .contains("caster")
                })
                .filter(|&j| axle_check(tree, base, j).is_ok())
                .collect();
            let names = |js: &[usize]| -> String {
                let n: Vec<&str> = js.iter().map(|&j| robot.joints[j].name.as_str()).collect();
                if n.is_empty() {
                    "none".to_string()
                } else {
                    n.join(", ")
                }
            };
            if candidates.len() > 2 {
                return Err(UrdfError::AmbiguousDriveJoints {
                    source_name: source_name.to_string(),
                    candidates: names(&candidates),
                });
            }
            let &[a, b] = candidates.as_slice() else {
                return Err(UrdfError::NoDriveJoints {
                    source_name: source_name.to_string(),
                    found: names(&candidates),
                });
            };
            let (ya, yb) = (
                joint_frame(tree, base, a).translation[1],
                joint_frame(tree, base, b).translation[1],
            );
            if ya.signum() == yb.signum() || ya == 0.0 || yb == 0.0 {
                return Err(UrdfError::NoDriveJoints {
                    source_name: source_name.to_string(),
                    found: format!("{} (both on the same side of the base)", names(&candidates)),
                });
            }
            if ya > yb { [a, b] } else { [b, a] }
        }
    };
    let spec = |j: usize| -> Result<WheelSpec, UrdfError> {
        let joint = &robot.joints[j];
        let child = tree.link(&joint.child.link).expect("tree checked");
        let link = &robot.links[child];
        let radius = link
            .collision
            .iter()
            .map(|c| &c.geometry)
            .chain(link.visual.iter().map(|v| &v.geometry))
            .find_map(wheel_radius)
            .ok_or_else(|| UrdfError::NoWheelRadius {
                source_name: source_name.to_string(),
                link: link.name.clone(),
            })?;
        let at = joint_frame(tree, base, j).translation;
        Ok(WheelSpec {
            joint: joint.name.clone(),
            link: link.name.clone(),
            x: at[0],
            y: at[1],
            radius,
        })
    };
    let (left, right) = (spec(pair[0])?, spec(pair[1])?);
    if left.y <= right.y {
        return Err(UrdfError::BadDriveJoint {
            source_name: source_name.to_string(),
            joint: left.joint,
            problem: format!(
                "named as the left wheel but it is at y = {} m, not left of {:?} at y = {} m",
                left.y, right.joint, right.y
            ),
        });
    }
    Ok([left, right])
}

/// The joint frame (its origin, at position zero) in the base frame.
fn joint_frame(tree: &LinkTree<'_>, base: usize, j: usize) -> Transform3 {
    let child = tree
        .link(&tree.robot().joints[j].child.link)
        .expect("tree checked");
    tree.pose_in(child, base)
}

/// Ok when joint `j` is a rotary joint about the base's y axis, hung rigidly off the base.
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
    if let Some(moving) = tree.first_moving_joint_between(parent, base) {
        return Err(format!(
            "hangs off the base through the moving joint {:?}",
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
