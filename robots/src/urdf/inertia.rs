//! Planar mass properties of the whole robot from the links' `<inertial>` elements.
//!
//! The chassis is one rigid body in the simulation, so it carries the mass of every link
//! (wheels, casters and sensors ride along). Each link's inertia tensor `I` is given in its
//! inertial frame; in the base frame it is `R I R^T` (R = that frame's rotation in the base
//! frame), of which only the zz (yaw) entry matters in 2-D, moved to the robot's centre of
//! mass with the parallel-axis theorem `I_zz + m d^2` (d = horizontal distance).

use super::transform::Transform3;
use super::tree::LinkTree;

/// Mass, centre of mass and yaw inertia of the robot in the base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarMass {
    /// Total mass, kg.
    pub mass: f64,
    /// Centre of mass in the base frame (x, y), m.
    pub center_of_mass: [f64; 2],
    /// Moment of inertia about the vertical axis through the centre of mass, kg m^2.
    pub yaw_inertia: f64,
}

/// Sums the links' inertials as seen from link `base`.
pub fn planar_mass(tree: &LinkTree<'_>, base: usize) -> PlanarMass {
    // (mass, x, y, own yaw inertia about own centre) per link.
    let mut parts = Vec::new();
    for (i, link) in tree.robot().links.iter().enumerate() {
        let inertial = &link.inertial;
        let m = inertial.mass.value;
        if m <= 0.0 {
            continue;
        }
        let frame = tree.pose_in(i, base).compose(&Transform3::from_xyz_rpy(
            inertial.origin.xyz.0,
            inertial.origin.rpy.0,
        ));
        let t = &inertial.inertia;
        let tensor = [
            [t.ixx, t.ixy, t.ixz],
            [t.ixy, t.iyy, t.iyz],
            [t.ixz, t.iyz, t.izz],
        ];
        // (R I R^T)_zz = sum_jk R_zj I_jk R_zk.
        let rz = frame.rotation[2];
        let izz: f64 = (0..3)
            .flat_map(|j| (0..3).map(move |k| (j, k)))
            .map(|(j, k)| rz[j] * tensor[j][k] * rz[k])
            .sum();
        parts.push((m, frame.translation[0], frame.translation[1], izz));
    }
    let mass: f64 = parts.iter().map(|p| p.0).sum();
    if mass <= 0.0 {
        return PlanarMass {
            mass: 0.0,
            center_of_mass: [0.0, 0.0],
            yaw_inertia: 0.0,
        };
    }
    let cx = parts.iter().map(|p| p.0 * p.1).sum::<f64>() / mass;
    let cy = parts.iter().map(|p| p.0 * p.2).sum::<f64>() / mass;
    let yaw_inertia = parts
        .iter()
        .map(|&(m, x, y, izz)| izz + m * ((x - cx).powi(2) + (y - cy).powi(2)))
        .sum();
    PlanarMass {
        mass,
        center_of_mass: [cx, cy],
        yaw_inertia,
    }
}
