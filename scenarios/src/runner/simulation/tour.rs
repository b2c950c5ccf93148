//! A random tour: a start drawn in free space (or given) and goals drawn in the start's own
//! connected free region, planned to one after the other, so every goal is reachable by
//! construction.

use rand::RngExt;
use rand_xoshiro::Xoshiro256PlusPlus;
use world::NavGrid;
use world::Pose2;

use crate::runner::prepare::SimError;

/// A uniformly drawn cell centre where a disc of `r` fits, with a uniform heading.
pub(super) fn random_free_pose(
    nav: &NavGrid,
    r: f64,
    rng: &mut Xoshiro256PlusPlus,
) -> Option<Pose2> {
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
/// hand a localizer a failed simulation. A fixed start in such a pocket is refused before
/// anything runs ([`tour_region_cells`], called by `prepare`).
pub(super) fn random_tour(
    nav: &NavGrid,
    r: f64,
    goals: u32,
    fixed: Option<Pose2>,
    rng: &mut Xoshiro256PlusPlus,
) -> Result<(Pose2, Vec<(f64, f64)>), SimError> {
    let draws = if fixed.is_some() { 1 } else { START_DRAWS };
    let mut last = None;
    for _ in 0..draws {
        let start = match fixed {
            Some(p) => p,
            None => random_free_pose(nav, r, rng)
                .ok_or_else(|| SimError::Setup("no free start pose for the random tour".into()))?,
        };
        last = Some(start);
        let region = tour_region_cells(nav, (start.x, start.y), r);
        if region_too_small(nav, region.len()) {
            continue;
        }
        let mut path = Vec::new();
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
            let Some(leg) = leg else {
                return Err(SimError::Setup(format!(
                    "no goal of the random tour could be planned to from ({:.2}, {:.2}), start \
                     ({:.2}, {:.2})",
                    at.0, at.1, start.x, start.y
                )));
            };
            at = *leg.last().unwrap_or(&at);
            path.extend(leg);
        }
        return Ok((start, path));
    }
    let at = last.map_or(String::new(), |p| {
        format!(", the last at ({:.2}, {:.2})", p.x, p.y)
    });
    Err(SimError::Setup(format!(
        "every one of {draws} start pose(s) of the random tour lies in a pocket of less than \
         {MIN_REGION_M2} m^2 of free space at clearance {r:.2} m{at}"
    )))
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
const START_DRAWS: usize = 20;
