//! `Obstacle`: an oriented rectangle, the one solid shape the static world is made of. Walls
//! (segments with a thickness), furniture boxes, doors and imported map cells all become one.

use super::rect::Rect;

/// A solid oriented rectangle: centre, half extents along its own axes, and rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    /// Centre x, metres.
    pub cx: f64,
    /// Centre y, metres.
    pub cy: f64,
    /// Half extent along the rectangle's own x axis, metres.
    pub hx: f64,
    /// Half extent along the rectangle's own y axis, metres.
    pub hy: f64,
    /// Rotation of the rectangle's x axis, radians counter-clockwise.
    pub angle: f64,
    /// The exact corners of an axis-aligned solid, as written in the map (centre and half
    /// extents would round them: 6.0 - 6.05 is not -0.05 in floating point).
    pub exact: Option<Rect>,
}

impl Obstacle {
    /// The solid swept by a wall of `thickness` centred on segment `a`-`b`. The ends are NOT
    /// extended by half the thickness: a doorway between two wall pieces is exactly as wide as
    /// the gap between their end points (the Apartment's door box fills it exactly).
    pub fn from_wall(a: (f64, f64), b: (f64, f64), thickness: f64) -> Obstacle {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (cx, cy) = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        // Axis-aligned walls get angle 0 and swapped extents, so their corners are exact
        // (cos(pi/2) is not 0 in floating point).
        let t = 0.5 * thickness;
        if dy == 0.0 {
            return Obstacle::from_rect(&Rect::new(a.0.min(b.0), a.1 - t, a.0.max(b.0), a.1 + t));
        }
        if dx == 0.0 {
            return Obstacle::from_rect(&Rect::new(a.0 - t, a.1.min(b.1), a.0 + t, a.1.max(b.1)));
        }
        Obstacle {
            cx,
            cy,
            hx: 0.5 * dx.hypot(dy),
            hy: 0.5 * thickness,
            angle: dy.atan2(dx),
            exact: None,
        }
    }

    /// An axis-aligned rectangle.
    pub fn from_rect(r: &Rect) -> Obstacle {
        let (cx, cy) = r.center();
        Obstacle {
            cx,
            cy,
            hx: 0.5 * r.width(),
            hy: 0.5 * r.height(),
            angle: 0.0,
            exact: Some(*r),
        }
    }

    /// The corners, counter-clockwise, starting at the rectangle's local (-hx, -hy).
    pub fn corners(&self) -> [(f64, f64); 4] {
        if let Some(r) = self.exact {
            return [(r.x0, r.y0), (r.x1, r.y0), (r.x1, r.y1), (r.x0, r.y1)];
        }
        let (s, c) = self.angle.sin_cos();
        let local = [
            (-self.hx, -self.hy),
            (self.hx, -self.hy),
            (self.hx, self.hy),
            (-self.hx, self.hy),
        ];
        local.map(|(x, y)| (self.cx + c * x - s * y, self.cy + s * x + c * y))
    }

    /// Axis-aligned bounding box.
    pub fn aabb(&self) -> Rect {
        let cs = self.corners();
        let mut r = Rect::new(cs[0].0, cs[0].1, cs[0].0, cs[0].1);
        for &(x, y) in &cs[1..] {
            r = r.union(&Rect::new(x, y, x, y));
        }
        r
    }

    /// The point in the rectangle's own frame.
    fn local_coords(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.angle.sin_cos();
        let (dx, dy) = (x - self.cx, y - self.cy);
        (c * dx + s * dy, -s * dx + c * dy)
    }

    /// Euclidean distance from `(x, y)` to the solid (0 inside).
    pub fn distance(&self, x: f64, y: f64) -> f64 {
        if let Some(r) = self.exact {
            let ex = (r.x0 - x).max(x - r.x1).max(0.0);
            let ey = (r.y0 - y).max(y - r.y1).max(0.0);
            return ex.hypot(ey);
        }
        let (lx, ly) = self.local_coords(x, y);
        let ex = (lx.abs() - self.hx).max(0.0);
        let ey = (ly.abs() - self.hy).max(0.0);
        ex.hypot(ey)
    }

    /// True when `(x, y)` is inside or on the boundary.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        if let Some(r) = self.exact {
            return r.contains(x, y);
        }
        let (lx, ly) = self.local_coords(x, y);
        lx.abs() <= self.hx && ly.abs() <= self.hy
    }

    /// True when the solid overlaps the axis-aligned rectangle `cell` by more than `eps`
    /// along every separating axis (separating-axis theorem for two convex quadrilaterals).
    /// Touching edges do not count, so a wall whose face lies on a cell border does not mark
    /// the neighbouring cell; `eps` absorbs floating-point noise on such borders.
    pub fn overlaps(&self, cell: &Rect, eps: f64) -> bool {
        let mine = self.corners();
        let theirs = [
            (cell.x0, cell.y0),
            (cell.x1, cell.y0),
            (cell.x1, cell.y1),
            (cell.x0, cell.y1),
        ];
        let (s, c) = self.angle.sin_cos();
        let axes = [(1.0, 0.0), (0.0, 1.0), (c, s), (-s, c)];
        axes.iter().all(|&(ax, ay)| {
            let proj = |pts: &[(f64, f64); 4]| {
                pts.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                        let d = p.0 * ax + p.1 * ay;
                        (lo.min(d), hi.max(d))
                    })
            };
            let (a0, a1) = proj(&mine);
            let (b0, b1) = proj(&theirs);
            a1.min(b1) - a0.max(b0) > eps
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_is_not_extended_past_its_end_points() {
        let w = Obstacle::from_wall((0.0, 5.5), (1.5, 5.5), 0.1);
        let r = w.aabb();
        assert!((r.x0 - 0.0).abs() < 1e-12 && (r.x1 - 1.5).abs() < 1e-12);
        assert!((r.y0 - 5.45).abs() < 1e-12 && (r.y1 - 5.55).abs() < 1e-12);
    }

    #[test]
    fn touching_cells_do_not_overlap() {
        let o = Obstacle::from_rect(&Rect::new(1.0, 1.0, 2.0, 2.0));
        assert!(!o.overlaps(&Rect::new(2.0, 1.0, 2.05, 1.05), 1e-9));
        assert!(o.overlaps(&Rect::new(1.95, 1.0, 2.0, 1.05), 1e-9));
    }

    #[test]
    fn rotated_distance_and_overlap() {
        // A 2 x 0.2 bar rotated 45 degrees about (0, 0).
        let o = Obstacle {
            cx: 0.0,
            cy: 0.0,
            hx: 1.0,
            hy: 0.1,
            angle: std::f64::consts::FRAC_PI_4,
            exact: None,
        };
        assert!(o.contains(0.5, 0.5));
        assert!((o.distance(0.0, 1.0) - (0.5f64.sqrt() - 0.1)).abs() < 1e-12);
        // The cell at (0.6..0.7, 0.0..0.1) is far from the diagonal: no overlap.
        assert!(!o.overlaps(&Rect::new(0.6, 0.0, 0.7, 0.1), 1e-9));
        assert!(o.overlaps(&Rect::new(0.6, 0.6, 0.7, 0.7), 1e-9));
    }
}
