//! `Scene`: what the LiDAR casts against at one instant, the rapier state plus the static grid
//! built over its map solids, and the moving shapes of that instant. Unknown space is never
//! cast against: it is solid to bodies but not a wall (the map does not know what is there). Closed doors, parentless
//! colliders inserted later and every collider attached to a rigid body (people, robots) are
//! posed at their CURRENT pose, so a door switched or a body teleported a moment ago is seen
//! correctly without waiting for a physics step.

use rapier2d::parry::shape::Shape;
use rapier2d::prelude::*;

use super::static_grid::StaticGrid;
use crate::physics::{ColliderKind, Physics};

/// Margin of the bounding-circle rejection, metres (far above f32 rounding at map scale).
const CULL_MARGIN: f64 = 1e-3;

/// The rapier state and the grid of its static solids, borrowed for casting.
#[derive(Clone, Copy)]
pub(crate) struct Scene<'w> {
    pub(super) physics: &'w Physics,
    pub(super) grid: &'w StaticGrid,
}

/// A shape that is not in the static grid (borrowed from its collider), posed for one scan,
/// with its bounding circle (centre x, y and radius, metres) for a cheap per-ray rejection.
pub(crate) struct Movable<'w> {
    pub(super) shape: &'w dyn Shape,
    pub(super) pose: Pose,
    pub(super) circle: (f64, f64, f64),
}

/// The shapes that are not in the static grid, posed for one scan.
pub(crate) struct Movables<'w> {
    pub(super) shapes: Vec<Movable<'w>>,
}

impl<'w> Movables<'w> {
    fn push(&mut self, shape: &'w dyn Shape, pose: Pose) {
        // A ball (every person) is its own bounding circle; anything else gets its box's
        // circumcircle. (Squares and sqrt rather than libm `hypot`: the margin dwarfs the
        // rounding.)
        let (cx, cy, r) = match shape.as_ball() {
            Some(b) => (
                pose.translation.x as f64,
                pose.translation.y as f64,
                b.radius as f64,
            ),
            None => {
                let a = shape.compute_aabb(&pose);
                let (w, h) = (
                    a.maxs.x as f64 - a.mins.x as f64,
                    a.maxs.y as f64 - a.mins.y as f64,
                );
                (
                    0.5 * (a.mins.x as f64 + a.maxs.x as f64),
                    0.5 * (a.mins.y as f64 + a.maxs.y as f64),
                    0.5 * (w * w + h * h).sqrt(),
                )
            }
        };
        self.shapes.push(Movable {
            shape,
            pose,
            circle: (cx, cy, r + CULL_MARGIN),
        });
    }
}

impl<'w> Scene<'w> {
    /// `physics` as the LiDAR sees it; `grid` must have been built over its static colliders.
    pub(crate) fn new(physics: &'w Physics, grid: &'w StaticGrid) -> Self {
        Scene { physics, grid }
    }

    /// Every enabled solid that is not in the static grid, at its current pose, but the
    /// colliders of `exclude`.
    pub(crate) fn movables(self, exclude: Option<RigidBodyHandle>) -> Movables<'w> {
        let rapier = self.physics.rapier();
        let doors = self.physics.door_states();
        let mut m = Movables { shapes: Vec::new() };
        for d in doors {
            if let Some(c) = rapier.colliders.get(d.collider)
                && !d.open
            {
                m.push(c.shape(), *c.position());
            }
        }
        let mut attached = 0;
        for (h, rb) in rapier.bodies.iter() {
            attached += rb.colliders().len();
            if Some(h) == exclude || !rb.is_enabled() {
                continue;
            }
            for ch in rb.colliders() {
                let Some(c) = rapier.colliders.get(*ch) else {
                    continue;
                };
                if c.is_sensor() || !c.is_enabled() {
                    continue;
                }
                let local = c.position_wrt_parent().copied().unwrap_or(Pose::IDENTITY);
                m.push(c.shape(), *rb.position() * local);
            }
        }
        // Parentless colliders someone inserted besides the map's (rare): listed only when the
        // collider count says there are any, so a scan stays O(bodies) on big imported maps.
        let known = self.physics.static_colliders().len()
            + self.physics.unknown_colliders().len()
            + doors.len()
            + attached;
        if rapier.colliders.len() > known {
            for (_, c) in rapier.colliders.iter() {
                if c.parent().is_none()
                    && !c.is_sensor()
                    && c.is_enabled()
                    && !matches!(
                        ColliderKind::of(c),
                        ColliderKind::Door(_) | ColliderKind::Static(_) | ColliderKind::Unknown(_)
                    )
                {
                    m.push(c.shape(), *c.position());
                }
            }
        }
        m
    }
}
