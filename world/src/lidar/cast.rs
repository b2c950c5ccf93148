//! Ray casting for the LiDAR. `World::scan` serves a whole scan at once by the edge sweep
//! ([`super::sweep`]: each static edge facing the sensor against only the beams it spans, then
//! each moving shape against only the beams its bounding circle spans; ranges within 1e-5 m of
//! rapier's query). Single rays (`World::cast_ray`, [`RayCaster`]) and a scan from inside a
//! static solid walk the uniform grid built once in `World::new` ([`super::static_grid`]; bit
//! for bit rapier's query). Closed doors, parentless colliders inserted later and every
//! collider attached to a rigid body (people, robots) are tested at their CURRENT pose, so a
//! door switched or a body teleported a moment ago is seen correctly without waiting for a
//! physics step. Moving shapes always get parry's exact `Shape::cast_ray`; the grid, the
//! bearing intervals and a bounding-circle check only skip shapes a ray cannot hit. A scan
//! works in per-thread buffers ([`super::scratch`]) and allocates only the ranges it returns.

use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::parry::shape::Shape;
use rapier2d::prelude::*;

use super::noise::{Draw, measure_scan};
use super::scan::LaserScan;
use super::scratch::{Scratch, with_scratch};
use super::spec::LidarSpec;
use super::static_grid::Mailbox;
use super::sweep::{Beams, fill_beams, movable_hits, static_hits_into};
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::physics::{ColliderKind, World};

/// Margin of the bounding-circle rejection, metres (far above f32 rounding at map scale).
const CULL_MARGIN: f64 = 1e-3;

/// A shape that is not in the static grid (borrowed from its collider), posed for one scan,
/// with its bounding circle (centre x, y and radius, metres) for a cheap per-ray rejection.
pub(super) struct Movable<'w> {
    pub(super) shape: &'w dyn Shape,
    pub(super) pose: Pose,
    pub(super) circle: (f64, f64, f64),
}

/// The shapes that are not in the static grid, posed for one scan.
pub(super) struct Movables<'w> {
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

impl World {
    pub(super) fn movables(&self, exclude: Option<RigidBodyHandle>) -> Movables<'_> {
        let mut m = Movables { shapes: Vec::new() };
        for d in &self.doors {
            if let Some(c) = self.physics.colliders.get(d.collider)
                && !d.open
            {
                m.push(c.shape(), *c.position());
            }
        }
        let mut attached = 0;
        for (h, rb) in self.physics.bodies.iter() {
            attached += rb.colliders().len();
            if Some(h) == exclude || !rb.is_enabled() {
                continue;
            }
            for ch in rb.colliders() {
                let Some(c) = self.physics.colliders.get(*ch) else {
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
        let known = self.static_colliders.len() + self.doors.len() + attached;
        if self.physics.colliders.len() > known {
            for (_, c) in self.physics.colliders.iter() {
                if c.parent().is_none()
                    && !c.is_sensor()
                    && c.is_enabled()
                    && !matches!(
                        ColliderKind::of(c),
                        ColliderKind::Door(_) | ColliderKind::Static(_)
                    )
                {
                    m.push(c.shape(), *c.position());
                }
            }
        }
        m
    }

    fn first_hit(
        &self,
        movables: &Movables,
        mailbox: &mut Mailbox,
        ray: &Ray,
        max_toi: f32,
    ) -> Option<f32> {
        let mut best = self.static_grid.cast(ray, max_toi, mailbox);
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

    /// The noise-free distance from `(x, y)` along world heading `angle` to the first solid
    /// within `max_range`, ignoring the colliders of `exclude`; `None` when there is none.
    /// For several rays at the same instant, [`World::ray_caster`] lists the moving shapes
    /// once instead of per ray.
    pub fn cast_ray(
        &self,
        x: f64,
        y: f64,
        angle: f64,
        max_range: f64,
        exclude: Option<RigidBodyHandle>,
    ) -> Option<f64> {
        self.ray_caster(exclude).cast(x, y, angle, max_range)
    }

    /// A caster for many rays against the world as it is now (ignoring the colliders of
    /// `exclude`): the doors, people and robots are posed once, so each ray costs only its
    /// own tests. Every ray gives exactly what [`World::cast_ray`] gives.
    pub fn ray_caster(&self, exclude: Option<RigidBodyHandle>) -> RayCaster<'_> {
        RayCaster {
            world: self,
            movables: self.movables(exclude),
            mailbox: Mailbox::new(&self.static_grid),
        }
    }

    /// A scan from a LiDAR at `sensor_pose` (world frame). `inverted` = mounted upside down
    /// (roll = pi): bearing `b` then points at world heading `yaw - b`, so the scan runs
    /// clockwise as seen from above. `exclude` is the robot's own body (its colliders would
    /// otherwise block every beam). `rng` drives the noise (untouched when noise is off).
    pub fn scan(
        &self,
        sensor_pose: Pose2,
        inverted: bool,
        spec: &LidarSpec,
        exclude: Option<RigidBodyHandle>,
        rng: &mut Xoshiro256PlusPlus,
    ) -> Result<LaserScan, WorldError> {
        spec.validate("<lidar spec>")?;
        if !sensor_pose.is_finite() {
            return Err(WorldError::invalid(
                "<scan>",
                "sensor_pose",
                "finite x, y, yaw",
                format!("{sensor_pose:?}"),
            ));
        }
        let movables = self.movables(exclude);
        let ranges = with_scratch(|scratch| {
            self.ranges(sensor_pose, inverted, spec, &movables, rng, scratch)
        });
        Ok(LaserScan {
            angle_min: spec.angle_min,
            angle_increment: spec.angle_increment(),
            range_min: spec.range_min,
            range_max: spec.range_max,
            ranges,
        })
    }

    /// The measured ranges of a scan (see [`World::scan`]), worked out in `scratch`.
    fn ranges(
        &self,
        sensor_pose: Pose2,
        inverted: bool,
        spec: &LidarSpec,
        movables: &Movables,
        rng: &mut Xoshiro256PlusPlus,
        scratch: &mut Scratch,
    ) -> Vec<f32> {
        let Scratch {
            rays,
            dx,
            dy,
            best,
            draws,
            runs,
            pending,
        } = scratch;
        let noise = &spec.noise;
        if noise.is_off() {
            fill_beams(sensor_pose, inverted, spec, rays, dx, dy, |_| ());
        } else {
            // The whole scan's noise words, drawn in beam order (as measuring beam after beam
            // would) inside the rotation loop; the generator works on a local copy so its
            // state stays in registers there.
            draws.clear();
            draws.resize(spec.beams, Draw::default());
            let mut local = rng.clone();
            fill_beams(sensor_pose, inverted, spec, rays, dx, dy, |i| {
                draws[i] = Draw::next(&mut local);
            });
            *rng = local;
        }
        let beams = Beams::new(rays, sensor_pose, inverted, spec);
        // The whole-scan edge sweep ([`super::sweep`]); the per-beam grid walk only when the
        // sweep cannot serve the pose (sensor inside a static solid).
        if static_hits_into(&self.static_grid, &beams, (dx, dy), best, runs) {
            movable_hits(movables, &beams, best);
        } else {
            let mut mailbox = Mailbox::new(&self.static_grid);
            best.clear();
            best.extend(rays.iter().map(|ray| {
                self.first_hit(movables, &mut mailbox, ray, spec.range_max as f32)
                    .map_or(spec.range_max, |t| t as f64)
            }));
        }
        // A return at or beyond range_max is "no return" (LaserScan: valid is < range_max).
        let mut ranges = Vec::with_capacity(best.len());
        if noise.is_off() {
            ranges.extend(best.iter().map(|&t| {
                if t < spec.range_max {
                    t as f32
                } else {
                    f32::INFINITY
                }
            }));
        } else {
            let limits = (spec.range_min, spec.range_max);
            measure_scan(best, draws, noise, limits, &mut ranges, pending);
        }
        ranges
    }
}

/// Ray casts against one instant of a [`World`] (see [`World::ray_caster`]).
pub struct RayCaster<'w> {
    world: &'w World,
    movables: Movables<'w>,
    mailbox: Mailbox,
}

impl RayCaster<'_> {
    /// The noise-free distance from `(x, y)` along world heading `angle` to the first solid
    /// within `max_range`; `None` when there is none (as [`World::cast_ray`]).
    pub fn cast(&mut self, x: f64, y: f64, angle: f64, max_range: f64) -> Option<f64> {
        let (s, c) = angle.sin_cos();
        let ray = Ray::new(
            Vector::new(x as f32, y as f32),
            Vector::new(c as f32, s as f32),
        );
        self.world
            .first_hit(&self.movables, &mut self.mailbox, &ray, max_range as f32)
            .map(|t| t as f64)
    }
}
