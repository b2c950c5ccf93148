//! The chassis footprint: the 2-D shape the rapier body collides with.
//!
//! Taken from the base link's `<collision>` primitives (box -> rectangle, vertical cylinder,
//! capsule or sphere -> circle), placed in the base frame. When the base link's collision is
//! only meshes (the Neobotix MP-400 ships a `.dae`), the footprint falls back, in order, to the
//! base link's `<visual>` primitives, then to the rectangle enclosing every other link's
//! collision primitives (wheels, casters, sensors). The fallback used is recorded in
//! [`FootprintSource`] and printed by `locbench robot inspect`, so nothing is silently guessed.

use serde::{Deserialize, Serialize};
use urdf_rs::Geometry;

use super::error::UrdfError;
use super::geometry::{kind, xy_bounds};
use super::provenance::Derived;
use super::transform::Transform3;
use super::tree::LinkTree;

/// One 2-D primitive of the footprint, in the base frame (metres, radians).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum FootprintShape {
    /// A disc centred at (x, y).
    Circle {
        /// Centre x, m.
        x: f64,
        /// Centre y, m.
        y: f64,
        /// Radius, m.
        radius: f64,
    },
    /// A rectangle centred at (x, y), its `length` along the direction `yaw`.
    Rectangle {
        /// Centre x, m.
        x: f64,
        /// Centre y, m.
        y: f64,
        /// Heading of the length axis, rad.
        yaw: f64,
        /// Extent along `yaw`, m.
        length: f64,
        /// Extent across, m.
        width: f64,
    },
    /// A convex polygon, vertices `[x, y]` in order (either direction), as Nav2's
    /// `footprint` parameter gives it.
    Polygon {
        /// The vertices, m.
        points: Vec<[f64; 2]>,
    },
}

impl FootprintShape {
    /// Radius of the smallest base-frame-origin-centred circle containing the shape, m.
    pub fn reach(&self) -> f64 {
        match *self {
            FootprintShape::Circle { x, y, radius } => x.hypot(y) + radius,
            FootprintShape::Rectangle {
                x,
                y,
                length,
                width,
                ..
            } => x.hypot(y) + (length / 2.0).hypot(width / 2.0),
            FootprintShape::Polygon { ref points } => {
                points.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max)
            }
        }
    }

    /// Ok when the shape has an area: finite numbers, positive radius and sides, a polygon of
    /// at least three vertices that is convex (the collider is its hull: a concave outline
    /// would silently become a bigger one). `Err` says what was expected.
    pub fn check(&self) -> Result<(), &'static str> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            FootprintShape::Circle { x, y, radius } => {
                if finite(&[*x, *y, *radius]) && *radius > 0.0 {
                    return Ok(());
                }
                Err("a circle with a finite centre and a finite radius > 0")
            }
            FootprintShape::Rectangle {
                x,
                y,
                yaw,
                length,
                width,
            } => {
                if finite(&[*x, *y, *yaw, *length, *width]) && *length > 0.0 && *width > 0.0 {
                    return Ok(());
                }
                Err("a rectangle with finite numbers and sides > 0")
            }
            FootprintShape::Polygon { points } => {
                let flat: Vec<f64> = points.iter().flatten().copied().collect();
                if points.len() < 3 || !finite(&flat) {
                    return Err("a polygon of at least three finite [x, y] vertices");
                }
                let n = points.len();
                let turns: Vec<f64> = (0..n)
                    .map(|i| {
                        let [a, b, c] = [points[i], points[(i + 1) % n], points[(i + 2) % n]];
                        (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
                    })
                    .collect();
                let left = turns.iter().all(|&t| t > 0.0);
                let right = turns.iter().all(|&t| t < 0.0);
                if left || right {
                    Ok(())
                } else {
                    Err("a convex polygon with no repeated or collinear vertices")
                }
            }
        }
    }
}

/// Where the footprint came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FootprintSource {
    /// The base link's collision primitives.
    BaseCollision,
    /// The base link's visual primitives (its collision had none).
    BaseVisual,
    /// The rectangle enclosing the other links' collision primitives (the base had none).
    EnclosingLinks,
    /// Given in [`crate::UrdfOptions::footprint`].
    Options,
}

/// The chassis outline: one or more primitives (a compound collider) and their origin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Footprint {
    /// The primitives, base frame.
    pub shapes: Vec<FootprintShape>,
    /// Which rule produced them.
    pub source: FootprintSource,
}

impl FootprintSource {
    /// Whether the URDF gave it, the caller did, or a fallback rule.
    pub fn derived(self) -> Derived {
        match self {
            FootprintSource::BaseCollision => Derived::Urdf,
            FootprintSource::BaseVisual | FootprintSource::EnclosingLinks => Derived::Fallback,
            FootprintSource::Options => Derived::Option,
        }
    }
}

impl Footprint {
    /// Radius of the base-frame-origin-centred circle containing the whole footprint, m.
    pub fn reach(&self) -> f64 {
        self.shapes
            .iter()
            .map(FootprintShape::reach)
            .fold(0.0, f64::max)
    }
}

/// Derives the footprint of link `base` (see the module docs for the fallbacks).
pub fn derive_footprint(
    tree: &LinkTree<'_>,
    base: usize,
    source_name: &str,
) -> Result<Footprint, UrdfError> {
    let link = &tree.robot().links[base];
    let bad = |problem: String| UrdfError::BadFootprint {
        source_name: source_name.to_string(),
        link: link.name.clone(),
        problem,
    };
    let collisions: Vec<(&Geometry, [f64; 3], [f64; 3])> = link
        .collision
        .iter()
        .map(|c| (&c.geometry, c.origin.xyz.0, c.origin.rpy.0))
        .collect();
    let visuals: Vec<(&Geometry, [f64; 3], [f64; 3])> = link
        .visual
        .iter()
        .map(|v| (&v.geometry, v.origin.xyz.0, v.origin.rpy.0))
        .collect();
    for (elements, source) in [
        (collisions, FootprintSource::BaseCollision),
        (visuals, FootprintSource::BaseVisual),
    ] {
        let mut shapes = Vec::new();
        for (geometry, xyz, rpy) in elements {
            if let Some(shape) = planar_shape(geometry, &Transform3::from_xyz_rpy(xyz, rpy))
                .map_err(|p| bad(format!("{} {p}", kind(geometry))))?
            {
                shapes.push(shape);
            }
        }
        if !shapes.is_empty() {
            return Ok(Footprint { shapes, source });
        }
    }
    enclosing_links(tree, base)
        .map(|shapes| Footprint {
            shapes,
            source: FootprintSource::EnclosingLinks,
        })
        .ok_or_else(|| {
            bad(
                "has no box, cylinder or sphere geometry, and no other link has any either; \
                 give the footprint in the options"
                    .to_string(),
            )
        })
}

/// The footprint primitive of one URDF geometry placed at `pose` (base link frame), or None
/// for a mesh. Tilted boxes and cylinders are refused: their outline is not what they declare.
fn planar_shape(geometry: &Geometry, pose: &Transform3) -> Result<Option<FootprintShape>, String> {
    let [x, y, _] = pose.translation;
    let upright = pose.rotation[2][2].abs() > 0.999;
    // Heading of the primitive's own x axis projected on the ground.
    let yaw = pose.rotation[1][0].atan2(pose.rotation[0][0]);
    match geometry {
        Geometry::Sphere { radius } => Ok(Some(FootprintShape::Circle {
            x,
            y,
            radius: *radius,
        })),
        _ if !upright => Err(
            "is tilted (its z axis is not vertical); give the footprint in the \
                              options"
                .to_string(),
        ),
        Geometry::Cylinder { radius, .. } | Geometry::Capsule { radius, .. } => {
            Ok(Some(FootprintShape::Circle {
                x,
                y,
                radius: *radius,
            }))
        }
        Geometry::Box { size } => Ok(Some(FootprintShape::Rectangle {
            x,
            y,
            yaw,
            length: size[0],
            width: size[1],
        })),
        Geometry::Mesh { .. } => Ok(None),
    }
}

/// The axis-aligned rectangle around every other link's collision primitives.
fn enclosing_links(tree: &LinkTree<'_>, base: usize) -> Option<Vec<FootprintShape>> {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for (i, link) in tree.robot().links.iter().enumerate() {
        let link_pose = tree.pose_in(i, base);
        for c in &link.collision {
            let pose = link_pose.compose(&Transform3::from_xyz_rpy(c.origin.xyz.0, c.origin.rpy.0));
            if let Some(e) = xy_bounds(&c.geometry, &pose) {
                b = [
                    b[0].min(e[0]),
                    b[1].min(e[1]),
                    b[2].max(e[2]),
                    b[3].max(e[3]),
                ];
            }
        }
    }
    b[0].is_finite().then(|| {
        vec![FootprintShape::Rectangle {
            x: (b[0] + b[2]) / 2.0,
            y: (b[1] + b[3]) / 2.0,
            yaw: 0.0,
            length: b[2] - b[0],
            width: b[3] - b[1],
        }]
    })
}
