//! Rasterizing the static world (with a chosen door state) into an occupancy grid.
//!
//! A cell is occupied when a solid overlaps its interior by more than `EPS` (separating-axis
//! test), not when a solid covers its centre: a 0.10 m wall must still show at 0.20 m cells.
//! Faces that lie exactly on cell borders (the Apartment's, at 0.05 m) mark only the cells on
//! their solid side, so mirror-symmetric geometry rasterizes to a mirror-symmetric grid.

use super::occupancy::{FREE, OCCUPIED, OccupancyGrid};
use crate::error::WorldError;
use crate::geometry::{Obstacle, Pose2, Rect};
use crate::map::MapSpec;

/// Overlap tolerance, metres: well above f64 noise on coordinates of a few metres, well below
/// any real overlap.
const EPS: f64 = 1e-7;

/// Rasterizes `obstacles` over `extent` at `resolution`; cells not covered are free.
pub fn rasterize_obstacles(
    obstacles: &[Obstacle],
    extent: &Rect,
    resolution: f64,
) -> OccupancyGrid {
    let cells = |len: f64| ((len / resolution) - 1e-9).ceil().max(1.0) as usize;
    let (w, h) = (cells(extent.width()), cells(extent.height()));
    let mut g = OccupancyGrid::filled(
        w,
        h,
        resolution,
        Pose2::new(extent.x0, extent.y0, 0.0),
        FREE,
    );
    for o in obstacles {
        let bb = o.aabb();
        let lo = |v: f64, o0: f64| (((v - o0) / resolution).floor().max(0.0)) as usize;
        let (cx0, cy0) = (lo(bb.x0, extent.x0), lo(bb.y0, extent.y0));
        let cx1 = ((((bb.x1 - extent.x0) / resolution).ceil()) as usize).min(w);
        let cy1 = ((((bb.y1 - extent.y0) / resolution).ceil()) as usize).min(h);
        for cy in cy0..cy1 {
            for cx in cx0..cx1 {
                let x0 = extent.x0 + cx as f64 * resolution;
                let y0 = extent.y0 + cy as f64 * resolution;
                let cell = Rect::new(x0, y0, x0 + resolution, y0 + resolution);
                if o.overlaps(&cell, EPS) {
                    g.set(cx, cy, OCCUPIED);
                }
            }
        }
    }
    g
}

fn check_resolution(resolution: f64) -> Result<(), WorldError> {
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(WorldError::invalid(
            "<rasterize>",
            "resolution",
            "a cell size > 0 metres",
            resolution.to_string(),
        ));
    }
    Ok(())
}

impl MapSpec {
    /// Rasterizes walls, boxes and the doors that are closed (`door_open(id)` overrides the
    /// file's state; `None` keeps it) over [`MapSpec::extent`].
    pub fn rasterize(
        &self,
        resolution: f64,
        door_open: impl Fn(&str) -> Option<bool>,
    ) -> Result<OccupancyGrid, WorldError> {
        check_resolution(resolution)?;
        Ok(rasterize_obstacles(
            &self.obstacles_with_doors(door_open),
            &self.extent(),
            resolution,
        ))
    }
}
