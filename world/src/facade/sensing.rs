//! The LiDAR part of `World`'s API: scans and single rays against the world as it is now,
//! through a [`Scene`] of its rapier state and static grid.

use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::prelude::RigidBodyHandle;

use super::world::World;
use crate::error::WorldError;
use crate::geometry::Pose2;
use crate::lidar::{LaserScan, LidarSpec, RayCaster, Scene};

impl World {
    /// What the LiDAR casts against: the rapier state and the grid of its static solids.
    fn scene(&self) -> Scene<'_> {
        Scene::new(&self.physics, &self.static_grid)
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
        self.scene().cast_ray(x, y, angle, max_range, exclude)
    }

    /// A caster for many rays against the world as it is now (ignoring the colliders of
    /// `exclude`): the doors, people and robots are posed once, so each ray costs only its
    /// own tests. Every ray gives exactly what [`World::cast_ray`] gives.
    pub fn ray_caster(&self, exclude: Option<RigidBodyHandle>) -> RayCaster<'_> {
        self.scene().ray_caster(exclude)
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
        self.scene().scan(sensor_pose, inverted, spec, exclude, rng)
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;
    use rapier2d::prelude::*;

    use crate::World;
    use crate::geometry::Pose2;
    use crate::lidar::{Beams, LidarNoise, LidarSpec, beam_rays, movable_hits, static_hits};
    use crate::people::CrowdSpec;

    /// Tolerance of the sweep against rapier's query, metres: parry's f32 slab test rounds the
    /// hit by ~1e-6 m at map scale; the sweep's f64 edge hit on the same ray does not.
    const TOL: f64 = 1e-5;

    /// 300 seeded scans (360 or 1000 beams, random fields of view, a third inverted, range
    /// 3-15 m) from poses inside and outside the Apartment, with 10 people walking and room B's
    /// door closed half the time: every beam of the sweep equals rapier's broad-phase query
    /// over all enabled colliders (same f32 ray) to within `TOL`, hit for hit (108 000+ rays).
    #[test]
    fn sweep_scan_matches_rapier_query() {
        let mut w = World::apartment();
        w.add_crowd(&CrowdSpec {
            count: 10,
            radius: 0.22,
            speed: 1.0,
            pause: [0.5, 3.0],
            keep_clear: vec![],
        })
        .unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(21);
        let (mut hits, mut rays_total, mut people_hits, mut worst) = (0, 0, 0, 0.0f64);
        for k in 0..300 {
            if k % 10 == 0 {
                w.set_door("room_b", k % 20 == 0).unwrap();
                for _ in 0..25 {
                    w.step();
                }
            }
            let pose = Pose2::new(
                rng.random_range(-1.0..13.0),
                rng.random_range(-1.0..10.0),
                rng.random_range(-3.2..3.2),
            );
            let fov: f64 = rng.random_range(0.5..1.0) * std::f64::consts::TAU;
            let spec = LidarSpec {
                beams: if k % 4 == 0 { 1000 } else { 360 },
                angle_min: -0.5 * fov,
                angle_max: 0.5 * fov,
                range_max: rng.random_range(3.0..15.0),
                noise: LidarNoise::off(),
                ..LidarSpec::default()
            };
            let inverted = k % 3 == 0;
            let rays = beam_rays(pose, inverted, &spec);
            let beams = Beams::new(&rays, pose, inverted, &spec);
            let Some(mut best) = static_hits(&w.static_grid, &beams) else {
                continue; // inside a solid: the per-beam walk serves it (tested elsewhere)
            };
            movable_hits(&w.scene().movables(None), &beams, &mut best);
            let filter = QueryFilter::default();
            let rapier = w.physics();
            for (i, ray) in rays.iter().enumerate() {
                let want = rapier
                    .cast_ray(ray, spec.range_max as f32, true, filter)
                    .map(|(h, t)| (rapier.colliders[h].parent().is_some(), t as f64))
                    .filter(|&(_, t)| t < spec.range_max);
                let got = Some(best[i]).filter(|&t| t < spec.range_max);
                match (got, want) {
                    (None, None) => {}
                    (Some(g), Some((person, t))) => {
                        assert!((g - t).abs() <= TOL, "scan {k} beam {i}: {g} vs {t}");
                        worst = worst.max((g - t).abs());
                        hits += 1;
                        people_hits += usize::from(person);
                    }
                    _ => panic!("scan {k} beam {i} from {pose:?}: {got:?} vs {want:?}"),
                }
                rays_total += 1;
            }
        }
        println!("{rays_total} rays, {hits} hits ({people_hits} on people), worst {worst:e} m");
        assert!(rays_total > 100_000, "{rays_total}");
        assert!(
            hits > rays_total / 2 && people_hits > 500,
            "{hits} {people_hits}"
        );
    }
}
