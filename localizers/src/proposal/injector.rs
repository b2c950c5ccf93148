//! FromSensor as a pluggable injector of Augmented MCL, beside `UniformFree`.

use std::sync::Arc;

use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::OccupancyGrid;
use crate::core::Pose2;
use crate::models::PreparedScan;
use crate::pf::{FreeSpace, Injector, UniformFree};

use super::base_scan::BaseScan;
use super::config::FromSensorConfig;
use super::from_sensor::FromSensor;

/// Injects poses proposed by the current scan ([`FromSensor`]); when the scan offers no anchor
/// (no usable return, or no free cell at the anchor's distance from an obstacle) the missing
/// poses come from the uniform injector, so the requested count is always delivered.
#[derive(Debug, Clone)]
pub struct FromSensorInjector {
    proposal: Arc<FromSensor>,
    fallback: UniformFree,
    last_from_sensor: usize,
    last_fallback: usize,
}

impl FromSensorInjector {
    /// Precomputes the proposal for `map` (see [`FromSensor::new`]); `laser_max_range` in m.
    pub fn new(
        map: &OccupancyGrid,
        laser_max_range: f64,
        config: FromSensorConfig,
        free: Arc<FreeSpace>,
    ) -> Result<Self, LocalizerError> {
        Ok(Self::with_proposal(
            Arc::new(FromSensor::new(map, laser_max_range, config)?),
            free,
        ))
    }

    /// An injector sharing an already built proposal.
    pub fn with_proposal(proposal: Arc<FromSensor>, free: Arc<FreeSpace>) -> Self {
        Self {
            proposal,
            fallback: UniformFree::new(free),
            last_from_sensor: 0,
            last_fallback: 0,
        }
    }

    /// The proposal.
    pub fn proposal(&self) -> &FromSensor {
        &self.proposal
    }

    /// Approximate heap bytes of the precomputed proposal tables.
    pub fn memory_bytes(&self) -> usize {
        self.proposal.memory_bytes()
    }

    /// Poses the last call took from the sensor proposal and from the uniform fallback.
    pub fn last_counts(&self) -> (usize, usize) {
        (self.last_from_sensor, self.last_fallback)
    }
}

impl Injector for FromSensorInjector {
    fn inject(
        &mut self,
        count: usize,
        scan: &PreparedScan,
        rng: &mut FilterRng,
        out: &mut Vec<Pose2>,
    ) {
        let base = BaseScan::from_prepared(scan);
        let batch = self.proposal.propose(&base, count, rng);
        let got = batch.poses.len().min(count);
        out.extend(batch.poses.into_iter().take(got));
        self.last_from_sensor = got;
        self.last_fallback = count - got;
        if got < count {
            self.fallback.inject(count - got, scan, rng, out);
        }
    }

    // Without this the trait's default (0) answered through `Box<dyn Injector>`, and an amcl
    // with `injector: from_sensor` reported none of its ~1 MB proposal tables.
    fn memory_bytes(&self) -> usize {
        self.proposal.memory_bytes()
    }
}
