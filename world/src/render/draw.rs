//! What goes on the picture, in painting order: floor, rooms, friction zones, a 1 m grid,
//! furniture, walls, doors, the scan, people, the robot.

use std::path::Path;

use super::canvas::Canvas;
use crate::error::WorldError;
use crate::geometry::{Obstacle, Pose2, Rect};
use crate::lidar::LaserScan;
use crate::map::MapSpec;

const FLOOR: [u8; 3] = [252, 251, 247];
const GRID: [u8; 3] = [228, 228, 228];
const WALL: [u8; 3] = [40, 40, 48];
const FURNITURE: [u8; 3] = [166, 134, 102];
/// Unknown space: mid grey, as RViz and map_server's 205 draw it, far from the walls' near
/// black so nobody reads it as a wall.
const UNKNOWN: [u8; 3] = [160, 160, 160];
const DOOR_CLOSED: [u8; 3] = [222, 120, 20];
const DOOR_OPEN: [u8; 3] = [250, 200, 140];
const ZONE: [u8; 3] = [160, 205, 245];
const ROOM_TINTS: [[u8; 3]; 6] = [
    [247, 238, 238],
    [238, 246, 238],
    [238, 240, 250],
    [246, 246, 236],
    [240, 236, 246],
    [236, 246, 246],
];
const PERSON: [u8; 3] = [210, 40, 60];
const ROBOT: [u8; 3] = [30, 90, 200];
const BEAM: [u8; 3] = [150, 220, 150];
const HIT: [u8; 3] = [0, 150, 40];

/// What to draw besides the map.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Scale, pixels per metre (default 60: the Apartment becomes about 730 x 550 pixels).
    pub pixels_per_metre: f64,
    /// Margin around the map's extent, metres.
    pub margin: f64,
    /// Door states to draw (`(id, open)`); doors not listed use the map's state.
    pub doors: Vec<(String, bool)>,
    /// People as `(x, y, radius)`.
    pub people: Vec<(f64, f64, f64)>,
    /// A robot as `(pose, radius)`, drawn as a disc with a heading tick.
    pub robot: Option<(Pose2, f64)>,
    /// A scan and the world pose of its sensor (and whether it is mounted upside down).
    pub scan: Option<(Pose2, bool, LaserScan)>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            pixels_per_metre: 60.0,
            margin: 0.25,
            doors: Vec::new(),
            people: Vec::new(),
            robot: None,
            scan: None,
        }
    }
}

fn fill_obstacle(c: &mut Canvas, o: &Obstacle, colour: [u8; 3]) {
    c.fill_where(&o.aabb(), colour, |x, y| o.contains(x, y));
}

/// Draws `spec` (and the extras in `opts`) onto a canvas.
pub fn render(spec: &MapSpec, opts: &RenderOptions) -> Result<Canvas, WorldError> {
    let view = view_of(spec, opts)?;
    let mut c = Canvas::new(view, opts.pixels_per_metre, FLOOR);
    paint_floor(&mut c, spec, &view, opts.pixels_per_metre);
    paint_solids(&mut c, spec, opts);
    if let Some((pose, inverted, scan)) = &opts.scan {
        paint_scan(&mut c, pose, *inverted, scan, opts.pixels_per_metre);
    }
    for &(x, y, r) in &opts.people {
        c.disc(x, y, r, PERSON);
    }
    if let Some((p, r)) = opts.robot {
        c.disc(p.x, p.y, r, ROBOT);
        c.line(
            (p.x, p.y),
            (p.x + r * p.yaw.cos(), p.y + r * p.yaw.sin()),
            2.0,
            FLOOR,
        );
    }
    Ok(c)
}

/// The part of the world the picture shows: the map's extent with the margin. Refuses a scale
/// outside (0, 1000] pixels per metre and pictures over 64 megapixels.
fn view_of(spec: &MapSpec, opts: &RenderOptions) -> Result<Rect, WorldError> {
    if !(opts.pixels_per_metre.is_finite()
        && opts.pixels_per_metre > 0.0
        && opts.pixels_per_metre <= 1000.0)
    {
        return Err(WorldError::invalid(
            "<render>",
            "pixels_per_metre",
            "a scale in (0, 1000]",
            opts.pixels_per_metre.to_string(),
        ));
    }
    let e = spec.extent();
    let m = opts.margin.max(0.0);
    let view = Rect::new(e.x0 - m, e.y0 - m, e.x1 + m, e.y1 + m);
    if view.width() * view.height() * opts.pixels_per_metre.powi(2) > 64e6 {
        return Err(WorldError::invalid(
            "<render>",
            "pixels_per_metre",
            "a picture of at most 64 megapixels",
            format!(
                "{:.0} m x {:.0} m at {} px/m",
                view.width(),
                view.height(),
                opts.pixels_per_metre
            ),
        ));
    }
    Ok(view)
}

/// The floor: room tints, hatched friction zones and a 1 m grid over `view`.
fn paint_floor(c: &mut Canvas, spec: &MapSpec, view: &Rect, ppm: f64) {
    for (i, r) in spec.rooms.iter().enumerate() {
        c.fill_where(&r.rect, ROOM_TINTS[i % ROOM_TINTS.len()], |_, _| true);
    }
    for z in &spec.friction_zones {
        // Hatched, so the zone reads as "different floor" rather than as an obstacle.
        c.fill_where(&z.rect, ZONE, |x, y| {
            (((x + y) * ppm / 6.0).floor() as i64).rem_euclid(2) == 0
        });
    }
    for gx in (view.x0.ceil() as i64)..=(view.x1.floor() as i64) {
        c.line((gx as f64, view.y0), (gx as f64, view.y1), 1.0, GRID);
    }
    for gy in (view.y0.ceil() as i64)..=(view.y1.floor() as i64) {
        c.line((view.x0, gy as f64), (view.x1, gy as f64), 1.0, GRID);
    }
}

/// Unknown space, furniture, walls, and the doors in the state `opts.doors` gives them (else
/// the map's).
fn paint_solids(c: &mut Canvas, spec: &MapSpec, opts: &RenderOptions) {
    for o in spec.unknown_obstacles() {
        fill_obstacle(c, &o, UNKNOWN);
    }
    for b in &spec.boxes {
        fill_obstacle(c, &Obstacle::from_rect(&b.rect), FURNITURE);
    }
    for w in &spec.walls {
        fill_obstacle(c, &w.obstacle(spec.wall_thickness), WALL);
    }
    for d in &spec.doors {
        let open = opts
            .doors
            .iter()
            .rev()
            .find(|(id, _)| *id == d.id)
            .map_or(d.open, |(_, o)| *o);
        fill_obstacle(
            c,
            &Obstacle::from_rect(&d.rect),
            if open { DOOR_OPEN } else { DOOR_CLOSED },
        );
    }
}

/// Every beam of `scan` from its sensor at `pose` (to `range_max` where nothing returned),
/// then a dot on every return.
fn paint_scan(c: &mut Canvas, pose: &Pose2, inverted: bool, scan: &LaserScan, ppm: f64) {
    let sign = if inverted { -1.0 } else { 1.0 };
    let mut hits = Vec::new();
    for (i, r) in scan.ranges.iter().enumerate() {
        let heading = pose.yaw + sign * scan.bearing(i);
        let r = *r as f64;
        let len = if r.is_finite() { r } else { scan.range_max };
        let end = (pose.x + len * heading.cos(), pose.y + len * heading.sin());
        c.line((pose.x, pose.y), end, 1.0, BEAM);
        if r.is_finite() {
            hits.push(end);
        }
    }
    for (x, y) in hits {
        c.disc(x, y, 1.5 / ppm, HIT);
    }
}

/// Renders `spec` with `opts` to a PNG file.
pub fn render_png(
    spec: &MapSpec,
    opts: &RenderOptions,
    path: impl AsRef<Path>,
) -> Result<(), WorldError> {
    render(spec, opts)?.write_png(path.as_ref())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_space_is_grey_not_a_wall() {
        let spec = MapSpec::from_yaml_str(
            "name: t\nbounds: [0, 0, 4, 4]\nwalls: [{from: [0, 0], to: [4, 0]}]\nunknown_boxes: [{id: u, box: [1, 1, 2, 2]}]\n",
            "<test>",
        )
        .unwrap();
        let c = render(&spec, &RenderOptions::default()).unwrap();
        let at = |x: f64, y: f64| {
            let (px, py) = c.to_pixel(x, y);
            c.get(px as usize, py as usize)
        };
        assert_eq!(at(1.5, 1.5), UNKNOWN);
        assert_eq!(at(2.0, 0.0), WALL);
        assert_eq!(at(3.5, 3.5), FLOOR);
        assert_ne!(UNKNOWN, WALL);
    }

    #[test]
    fn apartment_picture_shows_walls_furniture_and_door_state() {
        let spec = MapSpec::apartment();
        let mut opts = RenderOptions::default();
        let c = render(&spec, &opts).unwrap();
        assert_eq!((c.width, c.height), (756, 576)); // (12.1 + 0.5) m x (9.1 + 0.5) m at 60 px/m
        let at = |c: &Canvas, x: f64, y: f64| {
            let (px, py) = c.to_pixel(x, y);
            c.get(px as usize, py as usize)
        };
        assert_eq!(at(&c, 6.0, 0.0), WALL);
        assert_eq!(at(&c, 2.0, 8.0), FURNITURE); // bed A
        assert_eq!(at(&c, 6.0, 5.5), DOOR_OPEN);
        opts.doors = vec![("room_b".into(), false)];
        assert_eq!(at(&render(&spec, &opts).unwrap(), 6.0, 5.5), DOOR_CLOSED);
        assert!(
            render(
                &spec,
                &RenderOptions {
                    pixels_per_metre: 0.0,
                    ..RenderOptions::default()
                }
            )
            .is_err()
        );
    }
}
