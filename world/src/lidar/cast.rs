//! Single rays: `World::cast_ray` and [`RayCaster`] walk the uniform grid of the static solids
//! ([`super::static_grid`]; bit for bit rapier's query), then test every moving shape of the
//! [`Scene`] with parry's exact `Shape::cast_ray`. The grid and a bounding-circle check only
//! skip shapes a ray cannot hit. A scan from inside a static solid takes the same path, beam
//! by beam ([`super::scan`]).

use rapier2d::prelude::*;

use super::scene::{Movables, Scene};
use super::static_grid::{Mailbox, StaticGrid};

/// The nearest hit of `ray` with time of impact < `max_toi` on a static solid of `grid` or on
/// one of `movables`.
pub(super) fn first_hit(
    grid: &StaticGrid,
    movables: &Movables,
    mailbox: &mut Mailbox,
    ray: &Ray,
    max_toi: f32,
) -> Option<f32> {
    let mut best = grid.cast(ray, max_toi, mailbox);
    let (ox, oy) = (ray.origin.x as f64, ray.origin.y as f64);
    let (dx, dy) = (ray.dir.x as f64, ray.dir.y as f64);
    for m in &movables.shapes {
        let limit = best.unwrap_or(max_toi);
        // Bounding circle entirely off the ray's line, behind it or beyond the limit.
        let (cx, cy, r) = m.circle;
        let (px, py) = (cx - ox, cy - oy);
        let along = px * dx + py * dy;
        let across = px * dy - py * dx;
        if across.abs() > r || along < -r || along - r > limit as f64 {
            continue;
        }
        if let Some(t) = m.shape.cast_ray(&m.pose, ray, limit, true)
            && best.is_none_or(|b| t < b)
        {
            best = Some(t);
        }
    }
    best
}

impl<'w> Scene<'w> {
    /// The noise-free distance from `(x, y)` along world heading `angle` to the first solid
    /// within `max_range`, ignoring the colliders of `exclude`; `None` when there is none.
    pub(crate) fn cast_ray(
        self,
        x: f64,
        y: f64,
        angle: f64,
        max_range: f64,
        exclude: Option<RigidBodyHandle>,
    ) -> Option<f64> {
        self.ray_caster(exclude).cast(x, y, angle, max_range)
    }

    /// A caster for many rays against the scene as it is now (ignoring the colliders of
    /// `exclude`): the moving shapes are posed once, so each ray costs only its own tests.
    pub(crate) fn ray_caster(self, exclude: Option<RigidBodyHandle>) -> RayCaster<'w> {
        RayCaster {
            grid: self.grid,
            movables: self.movables(exclude),
            mailbox: Mailbox::new(self.grid),
        }
    }
}

/// Ray casts against one instant of a [`World`](crate::World) (see
/// [`World::ray_caster`](crate::World::ray_caster)).
pub struct RayCaster<'w> {
    grid: &'w StaticGrid,
    movables: Movables<'w>,
    mailbox: Mailbox,
}

impl RayCaster<'_> {
    /// The noise-free distance from `(x, y)` along world heading `angle` to the first solid
    /// within `max_range`; `None` when there is none (as
    /// [`World::cast_ray`](crate::World::cast_ray)).
    pub fn cast(&mut self, x: f64, y: f64, angle: f64, max_range: f64) -> Option<f64> {
        let (s, c) = angle.sin_cos();
        let ray = Ray::new(
            Vector::new(x as f32, y as f32),
            Vector::new(c as f32, s as f32),
        );
        first_hit(
            self.grid,
            &self.movables,
            &mut self.mailbox,
            &ray,
            max_range as f32,
        )
        .map(|t| t as f64)
    }
}
