//! Map file types. Every struct refuses unknown keys so a typo is an error, not a silently
//! ignored field. Coordinates: metres, REP-103 (x right, y up), origin wherever the author puts
//! it (the Apartment: its outer lower-left corner).

use serde::{Deserialize, Serialize};

use crate::geometry::{Obstacle, Rect};

fn default_wall_thickness() -> f64 {
    0.10
}

fn default_friction() -> f64 {
    0.8
}

/// A whole map: the static world plus the floor's friction and named rooms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapSpec {
    /// A short name, e.g. `apartment`.
    pub name: String,
    /// Wall thickness used when a wall does not give its own, metres (default 0.10).
    #[serde(default = "default_wall_thickness")]
    pub wall_thickness: f64,
    /// Floor friction coefficient outside every friction zone (default 0.8).
    #[serde(default = "default_friction")]
    pub default_friction: f64,
    /// Extent to rasterize `[x0, y0, x1, y1]`; when absent, the bounding box of all solids.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<Rect>,
    /// Walls: segments with a thickness, centred on the segment.
    #[serde(default)]
    pub walls: Vec<WallSpec>,
    /// Furniture and other solid axis-aligned boxes.
    #[serde(default)]
    pub boxes: Vec<BoxSpec>,
    /// Doors: boxes that are solid when closed and absent when open; switchable by id.
    #[serde(default)]
    pub doors: Vec<DoorSpec>,
    /// Floor regions with their own friction coefficient (the first zone containing a point wins).
    #[serde(default)]
    pub friction_zones: Vec<FrictionZone>,
    /// Named regions of the floor (for reports, rendering and "inside room X" tests).
    #[serde(default)]
    pub rooms: Vec<RoomSpec>,
    /// Space the map does not know (a map_server file's unknown cells), as axis-aligned boxes:
    /// solid to robots and people (nothing drives into space nobody has seen), transparent to
    /// the LiDAR (it is not a wall: a ray goes on to the next real solid), and unknown (-1)
    /// when rasterized, so the localizers' map and an export keep Nav2's third state.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unknown_boxes: Vec<BoxSpec>,
    /// Unknown space as rotated strips (an imported map with a yawed origin); as
    /// `unknown_boxes` otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unknown_walls: Vec<WallSpec>,
    /// The cell size of the grid this map was imported from, metres (a map_server file's
    /// `resolution`); absent for drawn maps. Exporting at another cell size resamples.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell_size: Option<f64>,
}

/// A wall: the solid of `thickness` swept along the segment `from`-`to`, ends not extended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallSpec {
    /// Optional name (used in error messages).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    /// Start point `[x, y]`, metres.
    pub from: [f64; 2],
    /// End point `[x, y]`, metres.
    pub to: [f64; 2],
    /// Thickness, metres; the map's `wall_thickness` when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
}

/// A solid axis-aligned box (furniture, counters, imported map cells).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Name, e.g. `bed_a`.
    pub id: String,
    /// `[x0, y0, x1, y1]`, metres.
    #[serde(rename = "box")]
    pub rect: Rect,
}

/// A door: solid when closed, absent when open, switchable at run time by `id`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoorSpec {
    /// Unique id, e.g. `room_b`.
    pub id: String,
    /// The solid the closed door occupies, `[x0, y0, x1, y1]`.
    #[serde(rename = "box")]
    pub rect: Rect,
    /// Initial state.
    pub open: bool,
}

/// A floor region with its own Coulomb friction coefficient (e.g. wet tiles).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionZone {
    /// Name, e.g. `wet_kitchen`.
    pub id: String,
    /// `[x0, y0, x1, y1]`.
    #[serde(rename = "box")]
    pub rect: Rect,
    /// Friction coefficient (dimensionless, >= 0).
    pub friction: f64,
}

/// A named region of the floor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoomSpec {
    /// Name, e.g. `room_a`.
    pub id: String,
    /// `[x0, y0, x1, y1]`.
    #[serde(rename = "box")]
    pub rect: Rect,
}

impl WallSpec {
    /// The wall's solid, given the map's default thickness.
    pub fn obstacle(&self, default_thickness: f64) -> Obstacle {
        let t = self.thickness.unwrap_or(default_thickness);
        Obstacle::from_wall((self.from[0], self.from[1]), (self.to[0], self.to[1]), t)
    }
}

impl MapSpec {
    /// Solids that never change and that the LiDAR sees: walls and boxes (doors excluded).
    pub fn known_obstacles(&self) -> Vec<Obstacle> {
        let mut v: Vec<Obstacle> = self
            .walls
            .iter()
            .map(|w| w.obstacle(self.wall_thickness))
            .collect();
        v.extend(self.boxes.iter().map(|b| Obstacle::from_rect(&b.rect)));
        v
    }

    /// The unknown space (`unknown_walls`, then `unknown_boxes`) as solids.
    pub fn unknown_obstacles(&self) -> Vec<Obstacle> {
        let mut v: Vec<Obstacle> = self
            .unknown_walls
            .iter()
            .map(|w| w.obstacle(self.wall_thickness))
            .collect();
        v.extend(
            self.unknown_boxes
                .iter()
                .map(|b| Obstacle::from_rect(&b.rect)),
        );
        v
    }

    /// Solids that never change, as bodies feel them: walls, boxes and unknown space (doors
    /// excluded). Planners, placement and free-space tests use these.
    pub fn static_obstacles(&self) -> Vec<Obstacle> {
        let mut v = self.known_obstacles();
        v.extend(self.unknown_obstacles());
        v
    }

    /// Static solids plus every door that is closed under `door_open` (a function from door
    /// id to its state; return `None` to use the door's state in the file).
    pub fn obstacles_with_doors(&self, door_open: impl Fn(&str) -> Option<bool>) -> Vec<Obstacle> {
        let mut v = self.static_obstacles();
        for d in &self.doors {
            if !door_open(&d.id).unwrap_or(d.open) {
                v.push(Obstacle::from_rect(&d.rect));
            }
        }
        v
    }

    /// True when a disc of radius `clearance` at `(x, y)` touches no static solid and no door
    /// closed under `door_open` (as for [`MapSpec::obstacles_with_doors`]), and the point lies
    /// inside [`MapSpec::extent`].
    pub fn is_free(
        &self,
        x: f64,
        y: f64,
        clearance: f64,
        door_open: impl Fn(&str) -> Option<bool>,
    ) -> bool {
        if !self.extent().contains(x, y) {
            return false;
        }
        self.obstacles_with_doors(door_open)
            .iter()
            .all(|o| o.distance(x, y) > clearance)
    }

    /// The extent to rasterize: `bounds`, or the bounding box of walls, boxes and doors.
    pub fn extent(&self) -> Rect {
        if let Some(b) = self.bounds {
            return b;
        }
        let mut all = self.static_obstacles();
        all.extend(self.doors.iter().map(|d| Obstacle::from_rect(&d.rect)));
        let mut it = all.iter().map(|o| o.aabb());
        let first = it.next().unwrap_or(Rect::new(0.0, 0.0, 1.0, 1.0));
        it.fold(first, |a, b| a.union(&b))
    }

    /// Friction coefficient at `(x, y)`: the first zone containing the point, else the default.
    pub fn friction_at(&self, x: f64, y: f64) -> f64 {
        self.friction_zones
            .iter()
            .find(|z| z.rect.contains(x, y))
            .map_or(self.default_friction, |z| z.friction)
    }

    /// The room containing `(x, y)`, if any.
    pub fn room_at(&self, x: f64, y: f64) -> Option<&RoomSpec> {
        self.rooms.iter().find(|r| r.rect.contains(x, y))
    }

    /// The room with this id.
    pub fn room(&self, id: &str) -> Option<&RoomSpec> {
        self.rooms.iter().find(|r| r.id == id)
    }
}
