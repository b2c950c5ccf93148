//! How much structure a map offers a LiDAR: from free poses spread over the map, the share
//! of beams that return within the sensor's range. A localizer can only track what its beams
//! see; on an open field with a few obstacles (a keep-out mask, say) most beams return
//! nothing and the position along a free direction is unobservable, whatever the filter.

use world::{MapSpec, World, WorldConfig, WorldError};

/// Below this median share of returning beams a map is too open to demand tracking on it.
pub const MIN_RETURN_SHARE: f64 = 0.5;

/// Clearance of the sample poses, metres (a small robot's).
const SAMPLE_CLEARANCE_M: f64 = 0.2;

/// The beam-return measure of one map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamReturns {
    /// Sample poses (free cells at 0.2 m clearance, evenly spaced in the cell list).
    pub poses: usize,
    /// Median over the poses of the share of beams that hit something within the range.
    pub median_share: f64,
    /// The sensor range, metres.
    pub range_m: f64,
}

impl BeamReturns {
    /// Whether the map has enough structure: a median share of at least
    /// [`MIN_RETURN_SHARE`].
    pub fn has_structure(&self) -> bool {
        self.median_share >= MIN_RETURN_SHARE
    }
}

/// The measure on `map`: up to `poses` free poses, `beams` noise-free beams each, all doors as
/// the map has them, no people. Deterministic (no random draw): poses are every k-th free cell.
pub fn beam_returns(
    map: &MapSpec,
    range_m: f64,
    poses: usize,
    beams: usize,
) -> Result<BeamReturns, WorldError> {
    let mut world = World::new(map, WorldConfig::default())?;
    let nav = world.nav_grid();
    let cells = nav.passable_cells(SAMPLE_CLEARANCE_M);
    let stride = (cells.len() / poses.max(1)).max(1);
    let mut caster = world.ray_caster(None);
    let mut shares: Vec<f64> = cells
        .iter()
        .step_by(stride)
        .take(poses)
        .map(|&(cx, cy)| {
            let (x, y) = nav.center(cx, cy);
            let hits = (0..beams)
                .filter(|k| {
                    let a = *k as f64 * std::f64::consts::TAU / beams as f64;
                    caster.cast(x, y, a, range_m).is_some()
                })
                .count();
            hits as f64 / beams.max(1) as f64
        })
        .collect();
    shares.sort_by(f64::total_cmp);
    let median_share = if shares.is_empty() {
        0.0
    } else {
        shares[shares.len() / 2]
    };
    Ok(BeamReturns {
        poses: shares.len(),
        median_share,
        range_m,
    })
}
