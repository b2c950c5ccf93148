//! Rasterizing the static world (with a chosen door state) into an occupancy grid.
//!
//! A cell is occupied when a solid overlaps its interior by more than `EPS` (separating-axis
//! test), not when a solid covers its centre: a 0.10 m wall must still show at 0.20 m cells.
//! Faces that lie exactly on cell borders (the Apartment's, at 0.05 m) mark only the cells on
//! their solid side, so mirror-symmetric geometry rasterizes to a mirror-symmetric grid.
//!
//! A map's unknown space rasterizes to UNKNOWN (-1), under the solids (a cell both unknown and
//! covered by a wall is occupied): the localizers' map and an export keep the map file's three
//! states, as Nav2's map_server hands them to AMCL.

use super::occupancy::{FREE, OCCUPIED, OccupancyGrid, UNKNOWN};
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
    let mut g = free_grid(extent, resolution);
    paint(&mut g, obstacles, extent, OCCUPIED);
    g
}

/// A grid of free cells covering `extent` at `resolution` (at least one cell each way).
fn free_grid(extent: &Rect, resolution: f64) -> OccupancyGrid {
    let cells = |len: f64| ((len / resolution) - 1e-9).ceil().max(1.0) as usize;
    OccupancyGrid::filled(
        cells(extent.width()),
        cells(extent.height()),
        resolution,
        Pose2::new(extent.x0, extent.y0, 0.0),
        FREE,
    )
}

/// Sets to `value` every cell of `g` (whose lower-left corner is `extent`'s) that one of
/// `obstacles` overlaps.
fn paint(g: &mut OccupancyGrid, obstacles: &[Obstacle], extent: &Rect, value: i8) {
    let (w, h, resolution) = (g.width, g.height, g.resolution);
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
                    g.set(cx, cy, value);
                }
            }
        }
    }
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
    /// Rasterizes over [`MapSpec::extent`]: unknown space UNKNOWN, then walls, boxes and the
    /// doors that are closed (`door_open(id)` overrides the file's state; `None` keeps it)
    /// OCCUPIED, the rest FREE.
    pub fn rasterize(
        &self,
        resolution: f64,
        door_open: impl Fn(&str) -> Option<bool>,
    ) -> Result<OccupancyGrid, WorldError> {
        check_resolution(resolution)?;
        let extent = self.extent();
        let mut g = free_grid(&extent, resolution);
        paint(&mut g, &self.unknown_obstacles(), &extent, UNKNOWN);
        let mut solids = self.known_obstacles();
        solids.extend(
            self.doors
                .iter()
                .filter(|d| !door_open(&d.id).unwrap_or(d.open))
                .map(|d| Obstacle::from_rect(&d.rect)),
        );
        paint(&mut g, &solids, &extent, OCCUPIED);
        Ok(g)
    }
}
