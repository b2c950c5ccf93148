//! Semantic checks the type system cannot express. The loader refuses bad input with an error
//! naming the file, the item and what was expected; it never swaps corners or drops items.

use std::collections::BTreeSet;

use super::spec::{MapSpec, WallSpec};
use crate::error::WorldError;
use crate::geometry::Rect;

/// Walls shorter than this are "zero-length" (metres).
const MIN_WALL_LENGTH: f64 = 1e-6;

fn check_number(
    file: &str,
    item: &str,
    v: f64,
    min_exclusive: Option<f64>,
) -> Result<(), WorldError> {
    if !v.is_finite() {
        return Err(WorldError::invalid(
            file,
            item,
            "a finite number",
            v.to_string(),
        ));
    }
    if let Some(m) = min_exclusive
        && v <= m
    {
        return Err(WorldError::invalid(
            file,
            item,
            format!("a number > {m}"),
            v.to_string(),
        ));
    }
    Ok(())
}

fn check_rect(file: &str, item: &str, r: &Rect) -> Result<(), WorldError> {
    if r.as_array().iter().any(|v| !v.is_finite()) {
        return Err(WorldError::invalid(
            file,
            item,
            "four finite numbers [x0, y0, x1, y1]",
            format!("{:?}", r.as_array()),
        ));
    }
    if r.x1 <= r.x0 {
        return Err(WorldError::invalid(
            file,
            item,
            "x1 > x0 (boxes are [x0, y0, x1, y1], lower-left then upper-right)",
            format!("x0 = {}, x1 = {}", r.x0, r.x1),
        ));
    }
    if r.y1 <= r.y0 {
        return Err(WorldError::invalid(
            file,
            item,
            "y1 > y0 (boxes are [x0, y0, x1, y1], lower-left then upper-right)",
            format!("y0 = {}, y1 = {}", r.y0, r.y1),
        ));
    }
    Ok(())
}

fn unique<'a>(
    file: &str,
    list: &str,
    ids: impl Iterator<Item = &'a str>,
) -> Result<(), WorldError> {
    let mut seen = BTreeSet::new();
    for (i, id) in ids.enumerate() {
        if id.is_empty() {
            return Err(WorldError::invalid(
                file,
                format!("{list}[{i}].id"),
                "a non-empty id",
                "\"\"",
            ));
        }
        if !seen.insert(id) {
            return Err(WorldError::invalid(
                file,
                format!("{list}[{i}] (id {id:?})"),
                format!("ids unique within {list}"),
                format!("a second {list} entry with id {id:?}"),
            ));
        }
    }
    Ok(())
}

/// Checks a list of walls (`list` names it: `walls` or `unknown_walls`).
fn check_walls(file: &str, list: &str, walls: &[WallSpec]) -> Result<(), WorldError> {
    for (i, w) in walls.iter().enumerate() {
        let item = match &w.id {
            Some(id) => format!("{list}[{i}] (id {id:?})"),
            None => format!("{list}[{i}]"),
        };
        for v in w.from.iter().chain(w.to.iter()) {
            check_number(file, &item, *v, None)?;
        }
        let len = (w.to[0] - w.from[0]).hypot(w.to[1] - w.from[1]);
        if len < MIN_WALL_LENGTH {
            return Err(WorldError::invalid(
                file,
                item,
                "a wall of non-zero length (from != to)",
                format!("from {:?} to {:?} (length {len})", w.from, w.to),
            ));
        }
        if let Some(t) = w.thickness {
            check_number(file, &format!("{item}.thickness"), t, Some(0.0))?;
        }
    }
    Ok(())
}

impl MapSpec {
    /// Checks every item; `file` names the source in errors.
    pub fn validate(&self, file: &str) -> Result<(), WorldError> {
        check_number(file, "wall_thickness", self.wall_thickness, Some(0.0))?;
        check_number(file, "default_friction", self.default_friction, None)?;
        if self.default_friction < 0.0 {
            return Err(WorldError::invalid(
                file,
                "default_friction",
                "a coefficient >= 0",
                self.default_friction.to_string(),
            ));
        }
        if let Some(b) = &self.bounds {
            check_rect(file, "bounds", b)?;
        }
        check_walls(file, "walls", &self.walls)?;
        for (i, b) in self.boxes.iter().enumerate() {
            check_rect(file, &format!("boxes[{i}] (id {:?})", b.id), &b.rect)?;
        }
        unique(file, "boxes", self.boxes.iter().map(|b| b.id.as_str()))?;
        check_walls(file, "unknown_walls", &self.unknown_walls)?;
        for (i, b) in self.unknown_boxes.iter().enumerate() {
            check_rect(
                file,
                &format!("unknown_boxes[{i}] (id {:?})", b.id),
                &b.rect,
            )?;
        }
        unique(
            file,
            "unknown_boxes",
            self.unknown_boxes.iter().map(|b| b.id.as_str()),
        )?;
        if let Some(c) = self.cell_size {
            check_number(file, "cell_size", c, Some(0.0))?;
        }
        for (i, d) in self.doors.iter().enumerate() {
            check_rect(file, &format!("doors[{i}] (id {:?})", d.id), &d.rect)?;
        }
        unique(file, "doors", self.doors.iter().map(|d| d.id.as_str()))?;
        for (i, z) in self.friction_zones.iter().enumerate() {
            let item = format!("friction_zones[{i}] (id {:?})", z.id);
            check_rect(file, &item, &z.rect)?;
            check_number(file, &format!("{item}.friction"), z.friction, None)?;
            if z.friction < 0.0 {
                return Err(WorldError::invalid(
                    file,
                    format!("{item}.friction"),
                    "a coefficient >= 0",
                    z.friction.to_string(),
                ));
            }
        }
        unique(
            file,
            "friction_zones",
            self.friction_zones.iter().map(|z| z.id.as_str()),
        )?;
        for (i, r) in self.rooms.iter().enumerate() {
            check_rect(file, &format!("rooms[{i}] (id {:?})", r.id), &r.rect)?;
        }
        unique(file, "rooms", self.rooms.iter().map(|r| r.id.as_str()))?;
        Ok(())
    }
}
