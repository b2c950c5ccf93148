//! [`build`], the one factory the harness calls: a spec, the localizer's map and the sensor
//! mount in, a boxed [`Localizer`] out. Every particle-filter kind is the one
//! [`ParticleFilter`] with a sensor model and a recovery part plugged in.

use std::sync::Arc;

use crate::core::{Localizer, LocalizerError, OccupancyGrid, SensorMount};
use crate::grid::GridLocalizer;
use crate::mixture::{MixtureParams, MixtureRecovery};
use crate::models::{BeamModel, LikelihoodField, SensorModel};
use crate::pf::{
    AugmentedRecovery, FilterConfig, FreeSpace, Injector, NoRecovery, ParticleFilter, Recovery,
    SurpriseDetector, UniformFree,
};
use crate::proposal::FromSensorInjector;

use super::configs::AmclConfig;
use super::localizer_spec::LocalizerSpec;
use super::model_types::{InjectorKind, LaserModelType};
use super::shared::{Shared, shared_of};
use super::validate::check_shared;

/// Builds the localizer `spec` describes for `map` and a sensor at `mount`, seeded by `seed`.
/// Refuses bad parameters with an error naming the parameter.
pub fn build(
    spec: &LocalizerSpec,
    map: Arc<OccupancyGrid>,
    mount: SensorMount,
    seed: u64,
) -> Result<Box<dyn Localizer>, LocalizerError> {
    spec.validate()?;
    let free = Arc::new(FreeSpace::new(&map)?);
    let parts = Parts {
        map: &map,
        mount,
        free,
        seed,
    };
    let name = spec.kind();
    match spec {
        LocalizerSpec::Grid(c) => Ok(Box::new(GridLocalizer::new(map, mount, c.clone())?)),
        LocalizerSpec::Mcl(c) => parts.assemble(name, shared_of!(c), NoRecovery),
        LocalizerSpec::Amcl(c) => {
            let recovery = augmented(c, &parts)?;
            parts.assemble(name, shared_of!(c), recovery)
        }
        LocalizerSpec::Nav2Amcl(n) => {
            let c = &AmclConfig::from(n.clone());
            if c.recovery_off() {
                return parts.assemble(name, shared_of!(c), NoRecovery);
            }
            let recovery = augmented(c, &parts)?;
            parts.assemble(name, shared_of!(c), recovery)
        }
        LocalizerSpec::MixtureMcl(c) => {
            let params = MixtureParams {
                phi: c.phi,
                kidnap_prior: c.kidnap_prior,
                kde: c.kde.clone(),
                from_sensor: c.from_sensor.clone(),
            };
            let recovery = MixtureRecovery::new(&map, c.laser_max_range, params)?;
            parts.assemble(name, shared_of!(c), recovery)
        }
    }
}

/// What every particle-filter kind is built over.
struct Parts<'a> {
    map: &'a Arc<OccupancyGrid>,
    mount: SensorMount,
    free: Arc<FreeSpace>,
    seed: u64,
}

impl Parts<'_> {
    /// The one particle filter with the sensor model `s` names and `recovery` plugged in.
    fn assemble<R: Recovery + 'static>(
        &self,
        name: &str,
        s: Shared<'_>,
        recovery: R,
    ) -> Result<Box<dyn Localizer>, LocalizerError> {
        check_shared(&s)?;
        let range_model = match s.filter.range_test {
            Some(_) => Some(BeamModel::new(self.map.clone(), self.mount, s.beam)?),
            None => None,
        };
        match s.model {
            LaserModelType::Beam => {
                let sensor = BeamModel::new(self.map.clone(), self.mount, s.beam)?;
                self.boxed(name, s.filter, sensor, recovery, range_model)
            }
            LaserModelType::LikelihoodFieldProb | LaserModelType::LikelihoodField => {
                let sensor = LikelihoodField::new(self.map, self.mount, s.lf)?;
                self.boxed(name, s.filter, sensor, recovery, range_model)
            }
        }
    }

    fn boxed<S: SensorModel + 'static, R: Recovery + 'static>(
        &self,
        name: &str,
        config: FilterConfig,
        sensor: S,
        recovery: R,
        range_model: Option<BeamModel>,
    ) -> Result<Box<dyn Localizer>, LocalizerError> {
        Ok(Box::new(ParticleFilter::new(
            name,
            config,
            sensor,
            recovery,
            range_model,
            self.free.clone(),
            self.seed,
        )?))
    }
}

/// Augmented MCL's recovery part (Table 8.3): the surprise detector and `c.injector`.
fn augmented(
    c: &AmclConfig,
    parts: &Parts<'_>,
) -> Result<AugmentedRecovery<Box<dyn Injector>>, LocalizerError> {
    let detector = SurpriseDetector::validated(c.recovery_alpha_fast, c.recovery_alpha_slow)?;
    let injector: Box<dyn Injector> = match c.injector {
        InjectorKind::Uniform => Box::new(UniformFree::new(parts.free.clone())),
        InjectorKind::FromSensor => Box::new(FromSensorInjector::new(
            parts.map,
            c.laser_max_range,
            c.from_sensor.clone(),
            parts.free.clone(),
        )?),
    };
    Ok(AugmentedRecovery::new(detector, injector))
}
