//! The map part of `World`'s API: the static world with the doors as they are now, as an
//! occupancy grid, a free-space test or a picture.

use std::path::Path;

use super::world::World;
use crate::error::WorldError;
use crate::grid::OccupancyGrid;
use crate::render::{RenderOptions, render_png};

impl World {
    /// Rasterizes the static world with the doors in their current state, except those named in
    /// `door_overrides` (`(id, open)`); people and robots are not drawn (the map a localizer is
    /// given shows only what never moves). An unknown door id is an error.
    pub fn rasterize(
        &self,
        resolution: f64,
        door_overrides: &[(String, bool)],
    ) -> Result<OccupancyGrid, WorldError> {
        for (id, _) in door_overrides {
            if self.door_open(id).is_none() {
                return Err(WorldError::UnknownDoor {
                    id: id.clone(),
                    known: self
                        .doors()
                        .into_iter()
                        .map(|d| d.0)
                        .collect::<Vec<_>>()
                        .join(", "),
                });
            }
        }
        self.spec.rasterize(resolution, |id| {
            door_overrides
                .iter()
                .rev()
                .find(|(d, _)| d == id)
                .map(|(_, open)| *open)
                .or_else(|| self.door_open(id))
        })
    }

    /// True when a disc of radius `clearance` at `(x, y)` touches no static solid and no closed
    /// door (people and robots are ignored), and the point lies inside the map's extent.
    pub fn is_free(&self, x: f64, y: f64, clearance: f64) -> bool {
        self.spec.is_free(x, y, clearance, |id| self.door_open(id))
    }

    /// Renders this world as it is now: current door states and people, plus `opts`' extras
    /// (robot, scan; `opts.doors` and `opts.people` are replaced by the world's).
    pub fn render_png(
        &self,
        opts: &RenderOptions,
        path: impl AsRef<Path>,
    ) -> Result<(), WorldError> {
        let mut o = opts.clone();
        o.doors = self.doors();
        o.people = self.people().iter().map(|p| (p.x, p.y, p.radius)).collect();
        render_png(&self.spec, &o, path)
    }
}
