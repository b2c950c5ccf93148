//! Ray casting for the LiDAR. Static solids are found through rapier's broad-phase BVH (they
//! never move, and `World::new` puts them there); closed doors and every collider attached to
//! a rigid body (people, robots) are tested directly at their CURRENT pose, so a door switched
//! or a body teleported a moment ago is seen correctly without waiting for a physics step.

use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::parry::shape::SharedShape;
use rapier2d::prelude::*;

use super::noise::measure;
use super::scan::LaserScan;
use super::spec::LidarSpec;
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::physics::{ColliderKind, World};

/// The shapes that are not in the broad phase's static part, posed for one scan.
struct Movables {
    shapes: Vec<(SharedShape, Pose)>,
}

impl World {
    fn movables(&self, exclude: Option<RigidBodyHandle>) -> Movables {
        let mut shapes = Vec::new();
        for d in &self.doors {
            if let Some(c) = self.physics.colliders.get(d.collider)
                && !d.open
            {
                shapes.push((c.shared_shape().clone(), *c.position()));
            }
        }
        for (h, rb) in self.physics.bodies.iter() {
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
                shapes.push((c.shared_shape().clone(), *rb.position() * local));
            }
        }
        Movables { shapes }
    }

    fn first_hit(&self, movables: &Movables, ray: &Ray, max_toi: f32) -> Option<f32> {
        let is_static = |_h: ColliderHandle, c: &Collider| {
            c.parent().is_none()
                && !c.is_sensor()
                && c.is_enabled()
                && !matches!(ColliderKind::of(c), ColliderKind::Door(_))
        };
        let filter = QueryFilter::default().predicate(&is_static);
        let mut best = self
            .physics
            .cast_ray(ray, max_toi, true, filter)
            .map(|(_, t)| t);
        for (shape, pose) in &movables.shapes {
            let limit = best.unwrap_or(max_toi);
            if let Some(t) = shape.cast_ray(pose, ray, limit, true)
                && best.is_none_or(|b| t < b)
            {
                best = Some(t);
            }
        }
        best
    }

    /// The noise-free distance from `(x, y)` along world heading `angle` to the first solid
    /// within `max_range`, ignoring the colliders of `exclude`; `None` when there is none.
    pub fn cast_ray(
        &self,
        x: f64,
        y: f64,
        angle: f64,
        max_range: f64,
        exclude: Option<RigidBodyHandle>,
    ) -> Option<f64> {
        let movables = self.movables(exclude);
        let ray = Ray::new(
            Vector::new(x as f32, y as f32),
            Vector::new(angle.cos() as f32, angle.sin() as f32),
        );
        self.first_hit(&movables, &ray, max_range as f32)
            .map(|t| t as f64)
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
        let origin = Vector::new(sensor_pose.x as f32, sensor_pose.y as f32);
        let inc = spec.angle_increment();
        let sign = if inverted { -1.0 } else { 1.0 };
        let ranges = (0..spec.beams)
            .map(|i| {
                let bearing = spec.angle_min + i as f64 * inc;
                let heading = sensor_pose.yaw + sign * bearing;
                let ray = Ray::new(
                    origin,
                    Vector::new(heading.cos() as f32, heading.sin() as f32),
                );
                let truth = self
                    .first_hit(&movables, &ray, spec.range_max as f32)
                    .map(|t| t as f64);
                // A return exactly at range_max is "no return" (LaserScan: valid is < range_max).
                let truth = truth.filter(|&r| r < spec.range_max);
                measure(truth, &spec.noise, spec.range_min, spec.range_max, rng)
            })
            .collect();
        Ok(LaserScan {
            angle_min: spec.angle_min,
            angle_increment: inc,
            range_min: spec.range_min,
            range_max: spec.range_max,
            ranges,
        })
    }
}
