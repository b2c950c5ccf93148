//! Random tours: a start drawn in free space (or given) and goals drawn in the start's own
//! connected free region, planned one after the other on the world's [`NavGrid`] (the planner
//! the people walk by), so every goal is reachable by construction and every seed drives a
//! different route on any map (the Apartment, or a ROS map_server file).

use rand::RngExt;
use world::{NavGrid, Pose2, Xoshiro256PlusPlus};

/// Why no random tour could be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TourError {
    /// No cell of the map fits the robot at the tour's clearance.
    #[error("no free start pose for the random tour")]
    NoFreeStart,
    /// No goal drawn in the start's region could be planned to.
    #[error(
        "no goal of the random tour could be planned to from ({:.2}, {:.2}), start \
         ({:.2}, {:.2})", at.0, at.1, start.x, start.y
    )]
    NoGoal {
        /// Where the tour had got to, world frame (m).
        at: (f64, f64),
        /// The tour's start.
        start: Pose2,
    },
    /// Every start drawn (or the one given) lies in a pocket of free space.
    #[error(
        "every one of {draws} start pose(s) of the random tour lies in a pocket of less than \
         {MIN_REGION_M2} m^2 of free space at clearance {clearance_m:.2} m{}",
        last.map_or(String::new(), |p| format!(", the last at ({:.2}, {:.2})", p.x, p.y))
    )]
    Pocket {
        /// Starts tried.
        draws: usize,
        /// The tour's clearance, m.
        clearance_m: f64,
        /// The last start tried.
        last: Option<Pose2>,
    },
}

/// A drawn tour.
#[derive(Debug, Clone, PartialEq)]
pub struct Tour {
    /// Where the robot starts (drawn, or the one given).
    pub start: Pose2,
    /// The goals in visiting order (world frame, m); each is the last waypoint of its leg.
    pub goals: Vec<(f64, f64)>,
    /// The planned waypoints from the start through every goal (start excluded).
    pub waypoints: Vec<(f64, f64)>,
}

/// A uniformly drawn cell centre where a disc of `r` fits, with a uniform heading.
pub fn random_free_pose(nav: &NavGrid, r: f64, rng: &mut Xoshiro256PlusPlus) -> Option<Pose2> {
    let cells = nav.passable_cells(r);
    if cells.is_empty() {
        return None;
    }
    let (cx, cy) = cells[rng.random_range(0..cells.len())];
    let (x, y) = nav.center(cx, cy);
    Some(Pose2::new(
        x,
        y,
        rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
    ))
}

/// Draws a start (unless `fixed`) and a tour through `goals` goals drawn in the start's own
/// connected free region ([`NavGrid::region`] at clearance `r`), so every goal is reachable
/// by construction. A drawn start whose region is a pocket (smaller than [`MIN_REGION_M2`]
/// m^2, behind furniture) is drawn again, up to [`START_DRAWS`] times: the harness must not
/// hand a localizer a failed simulation. A fixed start in such a pocket is refused; callers
/// check it up front with [`tour_region_cells`]. Only `rng` decides, so the same seed gives
/// the same tour.
pub fn random_tour(
    nav: &NavGrid,
    r: f64,
    goals: u32,
    fixed: Option<Pose2>,
    rng: &mut Xoshiro256PlusPlus,
) -> Result<Tour, TourError> {
    let draws = if fixed.is_some() { 1 } else { START_DRAWS };
    let mut last = None;
    for _ in 0..draws {
        let start = match fixed {
            Some(p) => p,
            None => random_free_pose(nav, r, rng).ok_or(TourError::NoFreeStart)?,
        };
        last = Some(start);
        let region = tour_region_cells(nav, (start.x, start.y), r);
        if region_too_small(nav, region.len()) {
            continue;
        }
        let mut tour = Tour {
            start,
            goals: Vec::with_capacity(goals as usize),
            waypoints: Vec::new(),
        };
        let mut at = (start.x, start.y);
        for _ in 0..goals {
            // The planner's string pulling may cut corners the 4-connected region does not;
            // a goal it cannot plan to is drawn again (never seen in the Apartment).
            let mut leg = None;
            for _ in 0..50 {
                let (cx, cy) = region[rng.random_range(0..region.len())];
                if let Some(l) = world::plan_path(nav, at, nav.center(cx, cy), r) {
                    leg = Some(l);
                    break;
                }
            }
            let leg = leg.ok_or(TourError::NoGoal { at, start })?;
            at = *leg.last().unwrap_or(&at);
            tour.goals.push(at);
            tour.waypoints.extend(leg);
        }
        return Ok(tour);
    }
    Err(TourError::Pocket {
        draws,
        clearance_m: r,
        last,
    })
}

/// The cells of the free region a random tour from `start` can drive at clearance `r`: the
/// region of the start's cell, or, where the tour's clearance does not fit there (it may be
/// wider than the robot), of the nearest cell within 4 cells where it does, as the planner
/// snaps its start; empty when there is none.
pub fn tour_region_cells(nav: &NavGrid, start: (f64, f64), r: f64) -> Vec<(usize, usize)> {
    let Some((cx, cy)) = nav.cell(start.0, start.1) else {
        return Vec::new();
    };
    let mut best: Option<(usize, (usize, usize))> = None;
    for dy in -4i64..=4 {
        for dx in -4i64..=4 {
            let (x, y) = (cx as i64 + dx, cy as i64 + dy);
            if x < 0 || y < 0 || x as usize >= nav.width || y as usize >= nav.height {
                continue;
            }
            let d = (dx * dx + dy * dy) as usize;
            if nav.passable(x as usize, y as usize, r) && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, (x as usize, y as usize)));
            }
        }
    }
    best.map_or_else(Vec::new, |(_, (x, y))| nav.region(x, y, r))
}

/// The smallest free region a random tour is drawn in, m^2: a smaller one is a pocket behind
/// furniture, not somewhere to drive.
pub const MIN_REGION_M2: f64 = 1.0;

/// The area of `cells` cells of `nav`, m^2.
pub fn region_area_m2(nav: &NavGrid, cells: usize) -> f64 {
    cells as f64 * nav.resolution * nav.resolution
}

/// Whether a region of `cells` cells of `nav` is below [`MIN_REGION_M2`].
pub fn region_too_small(nav: &NavGrid, cells: usize) -> bool {
    region_area_m2(nav, cells) < MIN_REGION_M2
}

/// Start poses drawn for a random tour before giving up.
pub const START_DRAWS: usize = 20;
