//! The belief a localizer starts from: its own uniform initialization or seeded pairs of
//! particles for a global run, a Gaussian around a noisy copy of the start for tracking.

use std::sync::Arc;

use localizers::{Initialization, OccupancyGrid, Pose2};
use rand::RngExt;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::log::StartBelief;
use crate::runner::seeding::{mirrored_pairs, translated_pairs};
use crate::spec::{Seeding, TaskKind, TaskSpec};

/// What the localizers of a trial are given before its first tick: the map they know and the
/// belief they start from.
pub(super) struct Given {
    /// The localizers' map.
    pub map: Arc<OccupancyGrid>,
    /// The initial belief.
    pub belief: StartBelief,
}

/// A standard normal draw.
fn gaussian(rng: &mut Xoshiro256PlusPlus) -> f64 {
    // Box-Muller; 1 - u keeps the logarithm finite.
    let u: f64 = rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * (1.0 - u).ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The initial belief of a run that starts at `start` on `map`, a global one seeded by
/// `seeding` (draws from `rng`, the `init` stream). A tracking belief's mean is the start
/// moved by one draw of its own covariance, so a localizer is not handed the truth.
pub(super) fn initial_belief(
    task: &TaskSpec,
    seeding: Seeding,
    start: Pose2,
    map: &OccupancyGrid,
    rng: &mut Xoshiro256PlusPlus,
) -> StartBelief {
    match task.kind {
        TaskKind::Global => match seeding {
            Seeding::Uniform => StartBelief::Init(Initialization::Global),
            Seeding::MirroredPairs { axis_x, particles } => {
                StartBelief::Particles(mirrored_pairs(map, axis_x, particles, rng))
            }
            Seeding::TranslatedPairs { dx, dy, particles } => {
                StartBelief::Particles(translated_pairs(map, dx, dy, particles, rng))
            }
        },
        TaskKind::Tracking | TaskKind::Kidnapped => {
            let sxy = task.initial_sigma_xy_m;
            let sth = task.initial_sigma_yaw_deg.to_radians();
            let mean = Pose2::new(
                start.x + sxy * gaussian(rng),
                start.y + sxy * gaussian(rng),
                localizers::normalize_angle(start.theta + sth * gaussian(rng)),
            );
            StartBelief::Init(Initialization::Tracking {
                mean,
                covariance: [
                    [sxy * sxy, 0.0, 0.0],
                    [0.0, sxy * sxy, 0.0],
                    [0.0, 0.0, sth * sth],
                ],
            })
        }
    }
}
