//! A loaded map_server grid as a world `MapSpec`: occupied cells become solids and unknown
//! cells become unknown space, each merged into few rectangles so a large scanned map stays
//! cheap.

use super::boxes::merge_cells;
use super::load::RosMap;
use crate::geometry::Rect;
use crate::grid::{OCCUPIED, UNKNOWN};
use crate::map::{BoxSpec, MapSpec, WallSpec};

/// What unknown cells (-1) of an imported map become in the world.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UnknownCells {
    /// Unknown space (`MapSpec::unknown_boxes`): solid to robots and people, so nothing drives,
    /// walks or is kidnapped into space the map does not know; transparent to the LiDAR (it is
    /// not a wall); unknown again when rasterized, so the localizers' map and an export keep
    /// the file's three states. The default.
    #[default]
    Solid,
    /// Open floor.
    Open,
}

impl RosMap {
    /// The map as a world: occupied cells (value 100) become solids and unknown cells (-1)
    /// unknown space (or open floor, as `unknown` says), each merged into rectangles; the rest
    /// is open floor. Scale-mode values between 0 and 100 are open. With a yawed origin the
    /// rectangles are rotated about the origin (written as walls, whose solid may be rotated);
    /// without, they are axis-aligned boxes. The map remembers its cell size.
    pub fn to_map_spec(&self, name: &str, unknown: UnknownCells) -> MapSpec {
        let (walls, boxes) = self.rectangles(|v| v == OCCUPIED, "cells");
        let (unknown_walls, unknown_boxes) = match unknown {
            UnknownCells::Solid => self.rectangles(|v| v == UNKNOWN, "unknown"),
            UnknownCells::Open => (Vec::new(), Vec::new()),
        };
        let g = &self.grid;
        let (w, h) = (
            g.width as f64 * g.resolution,
            g.height as f64 * g.resolution,
        );
        let corners =
            [(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)].map(|(x, y)| g.origin.transform_point(x, y));
        let bounds = corners.iter().skip(1).fold(
            Rect::new(corners[0].0, corners[0].1, corners[0].0, corners[0].1),
            |r, p| r.union(&Rect::new(p.0, p.1, p.0, p.1)),
        );
        MapSpec {
            name: name.to_string(),
            wall_thickness: g.resolution,
            default_friction: 0.8,
            bounds: Some(bounds),
            walls,
            boxes,
            doors: Vec::new(),
            friction_zones: Vec::new(),
            rooms: Vec::new(),
            unknown_boxes,
            unknown_walls,
            cell_size: Some(g.resolution),
        }
    }

    /// The cells whose value satisfies `take`, merged into rectangles named `prefix_k`: as
    /// rotated walls when the origin is yawed, else as boxes.
    fn rectangles(&self, take: impl Fn(i8) -> bool, prefix: &str) -> (Vec<WallSpec>, Vec<BoxSpec>) {
        let g = &self.grid;
        let res = g.resolution;
        let yawed = g.origin.yaw != 0.0;
        let mut walls = Vec::new();
        let mut boxes = Vec::new();
        for (k, (c0, r0, c1, r1)) in merge_cells(g, take).into_iter().enumerate() {
            let (gx0, gy0) = (c0 as f64 * res, r0 as f64 * res);
            let (gx1, gy1) = ((c1 + 1) as f64 * res, (r1 + 1) as f64 * res);
            if yawed {
                let ym = 0.5 * (gy0 + gy1);
                let a = g.origin.transform_point(gx0, ym);
                let b = g.origin.transform_point(gx1, ym);
                walls.push(WallSpec {
                    id: Some(format!("{prefix}_{k}")),
                    from: [a.0, a.1],
                    to: [b.0, b.1],
                    thickness: Some(gy1 - gy0),
                });
            } else {
                let (ox, oy) = (g.origin.x, g.origin.y);
                boxes.push(BoxSpec {
                    id: format!("{prefix}_{k}"),
                    rect: Rect::new(ox + gx0, oy + gy0, ox + gx1, oy + gy1),
                });
            }
        }
        (walls, boxes)
    }
}
