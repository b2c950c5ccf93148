//! URDF primitive geometry placed in the base frame: the shared helper for footprints, wheel
//! radii and caster positions.

use urdf_rs::Geometry;

use super::transform::Transform3;

/// The ground-plane extent of a primitive: the xy bounding box of its 3-D bounding box, as
/// `[min_x, min_y, max_x, max_y]` in the frame `pose` maps into. Meshes have no extent here.
pub fn xy_bounds(geometry: &Geometry, pose: &Transform3) -> Option<[f64; 4]> {
    let half = match geometry {
        Geometry::Box { size } => [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0],
        Geometry::Cylinder { radius, length } => [*radius, *radius, length / 2.0],
        Geometry::Capsule { radius, length } => [*radius, *radius, length / 2.0 + radius],
        Geometry::Sphere { radius } => [*radius; 3],
        Geometry::Mesh { .. } => return None,
    };
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for corner in 0..8 {
        let local = [
            if corner & 1 == 0 { -half[0] } else { half[0] },
            if corner & 2 == 0 { -half[1] } else { half[1] },
            if corner & 4 == 0 { -half[2] } else { half[2] },
        ];
        let p = pose.apply(local);
        b = [
            b[0].min(p[0]),
            b[1].min(p[1]),
            b[2].max(p[0]),
            b[3].max(p[1]),
        ];
    }
    Some(b)
}

/// The rolling radius of a wheel-like primitive (cylinder, sphere or capsule).
pub fn wheel_radius(geometry: &Geometry) -> Option<f64> {
    match geometry {
        Geometry::Cylinder { radius, .. }
        | Geometry::Sphere { radius }
        | Geometry::Capsule { radius, .. } => Some(*radius),
        Geometry::Box { .. } | Geometry::Mesh { .. } => None,
    }
}

/// Name of the primitive kind, for messages.
pub fn kind(geometry: &Geometry) -> &'static str {
    match geometry {
        Geometry::Box { .. } => "box",
        Geometry::Cylinder { .. } => "cylinder",
        Geometry::Capsule { .. } => "capsule",
        Geometry::Sphere { .. } => "sphere",
        Geometry::Mesh { .. } => "mesh",
    }
}

/// The lowest point of a primitive placed at `pose` (z in the frame `pose` maps into); `None`
/// for a mesh, whose extent is unknown here.
pub fn z_min(geometry: &Geometry, pose: &Transform3) -> Option<f64> {
    let half = match geometry {
        Geometry::Box { size } => [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0],
        Geometry::Cylinder { radius, length } => [*radius, *radius, length / 2.0],
        Geometry::Capsule { radius, length } => [*radius, *radius, length / 2.0 + radius],
        // A sphere's lowest point does not depend on its orientation.
        Geometry::Sphere { radius } => return Some(pose.translation[2] - radius),
        Geometry::Mesh { .. } => return None,
    };
    // The bounding box's corners bound a cylinder's lowest point from below by at most its
    // rim's overhang; exact for the upright and lying-down cylinders URDFs use.
    (0..8)
        .map(|corner| {
            pose.apply([
                if corner & 1 == 0 { -half[0] } else { half[0] },
                if corner & 2 == 0 { -half[1] } else { half[1] },
                if corner & 4 == 0 { -half[2] } else { half[2] },
            ])[2]
        })
        .reduce(f64::min)
}
