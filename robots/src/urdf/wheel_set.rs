//! The drive wheels as the simulation uses them: positions, radii and the derived separation,
//! with the caller's overrides applied and where each number came from.
//!
//! A wheel's radius is its link's cylinder or sphere (collision before visual). A wheel drawn
//! only as a mesh gets the height of its axle above the ground plane instead (a wheel touches
//! the ground): the ground is the `base_footprint` link when the file has one (REP-120: it is
//! the ground under the base), else the lowest point of the robot's collision primitives. That
//! fallback is reported as such, and `wheel_radius` overrides it. The separation is the
//! distance between the left and right wheel centres, and for a skid steer the distance
//! between the two sides' mean lines (the geometric track).

use super::error::UrdfError;
use super::geometry::{wheel_radius, z_min};
use super::options::UrdfOptions;
use super::provenance::{Derived, DriveKind};
use super::transform::Transform3;
use super::tree::LinkTree;
use super::wheels::{Side, WheelSpec, derive_drive_joints, joint_frame};

/// The drive wheels of a robot.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelSet {
    /// Differential or skid steer.
    pub kind: DriveKind,
    /// Every driven wheel, left side first, each side front first.
    pub wheels: Vec<WheelSpec>,
    /// Distance between the sides, m.
    pub separation: f64,
    /// Mean rolling radius, m.
    pub radius: f64,
    /// Where the joints, the radius and the separation came from.
    pub joints_from: Derived,
    /// See [`WheelSet::joints_from`].
    pub radius_from: Derived,
    /// See [`WheelSet::joints_from`].
    pub separation_from: Derived,
}

/// Finds and measures the drive wheels of link `base` (see the module docs).
pub fn derive_wheel_set(
    tree: &LinkTree<'_>,
    base: usize,
    options: &UrdfOptions,
    source_name: &str,
) -> Result<WheelSet, UrdfError> {
    let joints = derive_drive_joints(tree, base, options.drive_joints.as_ref(), source_name)?;
    let mut radius_from = Derived::Urdf;
    let mut wheels = Vec::new();
    for (side, list) in [(Side::Left, &joints.left), (Side::Right, &joints.right)] {
        for &j in list {
            let (wheel, from) = wheel_spec(tree, base, j, side, options, source_name)?;
            if from == Derived::Fallback {
                radius_from = Derived::Fallback;
            }
            wheels.push(wheel);
        }
    }
    if options.wheel_radius.is_some() {
        radius_from = Derived::Option;
    }
    let mean_y = |side: Side| {
        let ys: Vec<f64> = wheels
            .iter()
            .filter(|w| w.side == side)
            .map(|w| w.y)
            .collect();
        ys.iter().sum::<f64>() / ys.len() as f64
    };
    let separation = match (joints.kind, options.wheel_separation) {
        (_, Some(s)) => {
            let mid = (mean_y(Side::Left) + mean_y(Side::Right)) / 2.0;
            for w in &mut wheels {
                w.y = match w.side {
                    Side::Left => mid + s / 2.0,
                    Side::Right => mid - s / 2.0,
                };
            }
            s
        }
        // The distance between the two centres, as the differential drive has always had it.
        (DriveKind::Differential, None) => {
            let (l, r) = (&wheels[0], &wheels[1]);
            (l.x - r.x).hypot(l.y - r.y)
        }
        (DriveKind::SkidSteer, None) => mean_y(Side::Left) - mean_y(Side::Right),
    };
    let radius = match joints.kind {
        DriveKind::Differential => (wheels[0].radius + wheels[1].radius) / 2.0,
        DriveKind::SkidSteer => wheels.iter().map(|w| w.radius).sum::<f64>() / wheels.len() as f64,
    };
    let given = |o: bool| if o { Derived::Option } else { Derived::Urdf };
    Ok(WheelSet {
        kind: joints.kind,
        wheels,
        separation,
        radius,
        joints_from: given(options.drive_joints.is_some()),
        radius_from,
        separation_from: given(options.wheel_separation.is_some()),
    })
}

/// The wheel on joint `j`: its centre in the base frame and its radius (given, from a
/// primitive, or the axle-height fallback, said by the second value).
fn wheel_spec(
    tree: &LinkTree<'_>,
    base: usize,
    j: usize,
    side: Side,
    options: &UrdfOptions,
    source_name: &str,
) -> Result<(WheelSpec, Derived), UrdfError> {
    let robot = tree.robot();
    let joint = &robot.joints[j];
    let child = tree.link(&joint.child.link).expect("tree checked");
    let [x, y, z] = joint_frame(tree, base, j).translation;
    let link = &robot.links[child];
    let primitive = link
        .collision
        .iter()
        .map(|c| &c.geometry)
        .chain(link.visual.iter().map(|v| &v.geometry))
        .find_map(wheel_radius);
    let (radius, from) = match (primitive, options.wheel_radius) {
        (_, Some(r)) => (r, Derived::Option),
        (Some(r), None) => (r, Derived::Urdf),
        (None, None) => {
            let h = axle_height(tree, base, z).map_err(|why| UrdfError::NoWheelRadius {
                source_name: source_name.to_string(),
                link: link.name.clone(),
                why,
            })?;
            (h, Derived::Fallback)
        }
    };
    let wheel = WheelSpec {
        joint: joint.name.clone(),
        link: link.name.clone(),
        side,
        x,
        y,
        z,
        radius,
    };
    Ok((wheel, from))
}

/// The height `axle_z` (base frame) above the ground plane, or why it cannot be had.
fn axle_height(tree: &LinkTree<'_>, base: usize, axle_z: f64) -> Result<f64, String> {
    let ground = match tree.link("base_footprint") {
        Some(f) => tree.pose_in(f, base).translation[2],
        None => {
            let robot = tree.robot();
            let lowest = (0..robot.links.len())
                .flat_map(|i| {
                    let at = tree.pose_in(i, base);
                    robot.links[i].collision.iter().filter_map(move |c| {
                        let o = Transform3::from_xyz_rpy(c.origin.xyz.0, c.origin.rpy.0);
                        z_min(&c.geometry, &at.compose(&o))
                    })
                })
                .reduce(f64::min);
            lowest.ok_or(
                "the robot has neither a base_footprint link nor a collision primitive to find \
                 the ground by",
            )?
        }
    };
    let h = axle_z - ground;
    if h.is_finite() && h > 0.0 {
        Ok(h)
    } else {
        Err(format!(
            "its axle is not above the ground plane (axle z {axle_z} m, ground z {ground} m)"
        ))
    }
}
