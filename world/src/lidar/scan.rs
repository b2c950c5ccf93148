//! A whole scan at once: the edge sweep ([`super::sweep`]: each static edge facing the sensor
//! against only the beams it spans, then each moving shape against only the beams its bounding
//! circle spans; ranges within 1e-5 m of rapier's query), or, from inside a static solid, the
//! per-beam walk of [`super::cast`]; then the noise. A scan works in per-thread buffers
//! ([`super::scratch`]) and allocates only the ranges it returns.

use rand_xoshiro::Xoshiro256PlusPlus;
use rapier2d::prelude::*;

use super::beams::{Beams, fill_beams};
use super::cast::first_hit;
use super::laser_scan::LaserScan;
use super::noise::{Draw, measure_scan};
use super::scene::{Movables, Scene};
use super::scratch::{Scratch, with_scratch};
use super::spec::LidarSpec;
use super::static_grid::Mailbox;
use super::sweep::{movable_hits, static_hits_into};
use crate::error::WorldError;
use crate::geometry::Pose2;

impl Scene<'_> {
    /// A scan from a LiDAR at `sensor_pose` (world frame). `inverted` = mounted upside down
    /// (roll = pi): bearing `b` then points at world heading `yaw - b`, so the scan runs
    /// clockwise as seen from above. `exclude` is the robot's own body (its colliders would
    /// otherwise block every beam). `rng` drives the noise (untouched when noise is off).
    pub(crate) fn scan(
        self,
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

    /// The measured ranges of a scan (see [`Scene::scan`]), worked out in `scratch`.
    fn ranges(
        self,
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
        if static_hits_into(self.grid, &beams, (dx, dy), best, runs) {
            movable_hits(movables, &beams, best);
        } else {
            let mut mailbox = Mailbox::new(self.grid);
            best.clear();
            best.extend(rays.iter().map(|ray| {
                first_hit(
                    self.grid,
                    movables,
                    &mut mailbox,
                    ray,
                    spec.range_max as f32,
                )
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
