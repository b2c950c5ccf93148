//! Mixture-MCL as the particle filter's recovery part: the one `ParticleFilter` with a sensor
//! stream plugged in after weighting.
//!
//! Per update (after the filter has propagated and weighted its M particles):
//! 1. the KDE of the predicted belief is built over the propagated particles with their
//!    previous weights ([`PoseKde`], O(M log M));
//! 2. `round(phi * target)` poses are drawn from the sensor proposal ([`FromSensor`]);
//! 3. each is weighted by `ln((1 - eps) bel_kde(x) + eps / V)`, `V` the free area times 2 pi:
//!    the kernel estimate plus a small uniform "kidnap" component (Thrun et al. 2001 assume the
//!    robot can be kidnapped; without the floor the sensor stream's weights are 0 / 0 right
//!    after a kidnap, when no predicted particle is near any sensor pose);
//! 4. the two streams are normalised separately and mixed with shares `1 - phi` and `phi`
//!    ([`mix_streams`]), and the filter resamples M particles from the union.
//!
//! The sensor-stream weight is the predicted belief alone because the proposal is treated as
//! `g = eta p(z | x)^(1/kappa)` (the chapter's swap of roles). Our proposal is sharper than
//! that (it polishes candidates to the likelihood's modes), so the stream over-represents the
//! modes slightly; the next update's motion-stream weighting corrects that.

use serde::{Deserialize, Serialize};

use crate::core::Diagnostics;
use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::Pose2;
use crate::core::{CellState, OccupancyGrid};
use crate::models::PreparedScan;
use crate::pf::{Recovery, RecoveryPlan, WeightingContext};
use crate::proposal::BaseScan;
use crate::proposal::FromSensor;
use crate::proposal::FromSensorConfig;

use super::bandwidth::KdeConfig;
use super::kde::PoseKde;
use super::weights::mix_streams;

/// Mixture-MCL's own parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MixtureParams {
    /// Share of each update's particle mass proposed by the sensor, in [0, 1) (Thrun's phi).
    pub phi: f64,
    /// Weight `eps` of the uniform kidnap component in the predicted belief, in [0, 1).
    pub kidnap_prior: f64,
    /// Bandwidth limits and truncation of the predicted-belief KDE.
    pub kde: KdeConfig,
    /// The sensor proposal.
    pub from_sensor: FromSensorConfig,
}

impl Default for MixtureParams {
    fn default() -> Self {
        Self {
            phi: 0.05,
            kidnap_prior: 1e-3,
            kde: KdeConfig::default(),
            from_sensor: FromSensorConfig::default(),
        }
    }
}

impl MixtureParams {
    /// Refuses parameters outside their ranges, naming the parameter.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        if !(0.0..1.0).contains(&self.phi) {
            return Err(LocalizerError::invalid(
                "phi",
                "a share in [0, 1)",
                self.phi,
            ));
        }
        if !(0.0..1.0).contains(&self.kidnap_prior) {
            return Err(LocalizerError::invalid(
                "kidnap_prior",
                "a weight in [0, 1)",
                self.kidnap_prior,
            ));
        }
        self.kde.validate()?;
        self.from_sensor.validate()
    }
}

/// The recovery part that turns the particle filter into Mixture-MCL.
#[derive(Debug, Clone)]
pub struct MixtureRecovery {
    params: MixtureParams,
    proposal: FromSensor,
    /// ln(eps / V): the kidnap floor's log density, 1 / (m^2 rad).
    log_floor: f64,
    last_sensor: usize,
    last_bandwidth: Option<super::bandwidth::Bandwidth>,
}

impl MixtureRecovery {
    /// Precomputes the proposal for `map` (`laser_max_range` in m, for the scoring field).
    pub fn new(
        map: &OccupancyGrid,
        laser_max_range: f64,
        params: MixtureParams,
    ) -> Result<Self, LocalizerError> {
        params.validate()?;
        let free = map
            .cells()
            .iter()
            .filter(|c| **c == CellState::Free)
            .count();
        if free == 0 {
            return Err(LocalizerError::NoFreeSpace);
        }
        let volume = free as f64 * map.resolution().powi(2) * 2.0 * std::f64::consts::PI;
        let proposal = FromSensor::new(map, laser_max_range, params.from_sensor.clone())?;
        Ok(Self {
            log_floor: (params.kidnap_prior / volume).ln(),
            params,
            proposal,
            last_sensor: 0,
            last_bandwidth: None,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &MixtureParams {
        &self.params
    }

    /// Sensor-stream particles added by the last update.
    pub fn last_sensor_count(&self) -> usize {
        self.last_sensor
    }

    /// Approximate heap bytes of the precomputed proposal tables.
    pub fn memory_bytes(&self) -> usize {
        self.proposal.memory_bytes()
    }

    /// The KDE bandwidth of the last update.
    pub fn last_bandwidth(&self) -> Option<super::bandwidth::Bandwidth> {
        self.last_bandwidth
    }

    /// Log of the predicted-belief density with the kidnap floor at each of `poses`.
    fn log_prior(&self, kde: &PoseKde, poses: &[Pose2]) -> Vec<f64> {
        let eps = self.params.kidnap_prior;
        poses
            .iter()
            .map(|p| {
                let d = (1.0 - eps) * kde.density(p);
                // ln(d + floor) without underflow when d is 0.
                let floor = self.log_floor;
                if d > 0.0 {
                    let ld = d.ln();
                    let (hi, lo) = if ld > floor { (ld, floor) } else { (floor, ld) };
                    hi + (lo - hi).exp().ln_1p()
                } else {
                    floor
                }
            })
            .collect()
    }
}

impl Recovery for MixtureRecovery {
    fn reset(&mut self) {
        self.last_sensor = 0;
        self.last_bandwidth = None;
    }

    fn after_weighting(
        &mut self,
        ctx: WeightingContext<'_>,
    ) -> Result<RecoveryPlan, LocalizerError> {
        self.last_sensor = 0;
        let n_prior = ctx.prior_poses.len();
        let wanted = (self.params.phi * ctx.target_count as f64).round() as usize;
        if wanted == 0 || n_prior == 0 || ctx.poses.len() != n_prior {
            return Ok(RecoveryPlan::default());
        }
        let kde = PoseKde::from_particles(
            &ctx.poses[..n_prior],
            &ctx.prior_weights[..n_prior],
            &self.params.kde,
        )?;
        self.last_bandwidth = Some(kde.bandwidth());
        let base = BaseScan::from_prepared(ctx.scan);
        let batch = self.proposal.propose(&base, wanted, ctx.rng);
        if batch.poses.is_empty() {
            // No anchor in this scan: the update is plain MCL.
            return Ok(RecoveryPlan::default());
        }
        let mut sensor = self.log_prior(&kde, &batch.poses);
        mix_streams(
            &mut ctx.log_weights[..n_prior],
            &mut sensor,
            self.params.phi,
        )?;
        self.last_sensor = batch.poses.len();
        ctx.poses.extend_from_slice(&batch.poses);
        ctx.log_weights.extend_from_slice(&sensor);
        Ok(RecoveryPlan {
            p_inject: 0.0,
            force_resample: true,
        })
    }

    fn inject(&mut self, _: usize, _: &PreparedScan, _: &mut FilterRng, _: &mut Vec<Pose2>) {}

    fn report(&self, d: &mut Diagnostics) {
        // The sensor stream is mixed in before resampling rather than injected after it;
        // `injected` reports its size. There is no surprise detector, so `p_inject`, `w_fast`
        // and `w_slow` stay `None` (a constant phi would read as a detection at every step).
        d.injected = self.last_sensor;
    }
}
