//! [`LocalizerSpec::validate`]: every check [`super::build`] makes that needs no map, so a
//! scenario file can be refused before anything is simulated, and
//! [`LocalizerSpec::notes`]: legitimate values whose consequence a user should hear about.
//!
//! `build` runs `validate` first, so the two cannot disagree about a value.

use crate::core::LocalizerError;
use crate::mixture::MixtureParams;
use crate::models::check_mixture_sum;
use crate::pf::SurpriseDetector;

use super::configs::AmclConfig;
use super::localizer_spec::LocalizerSpec;
use super::model_types::{InjectorKind, LaserModelType, RobotModelType};
use super::shared::{Shared, shared_of};

impl LocalizerSpec {
    /// Refuses every value `build` would refuse whatever the map: ranges, orderings
    /// (`min_particles <= max_particles`, `recovery_alpha_slow <= recovery_alpha_fast`),
    /// finiteness and combinations (beam skipping only with `likelihood_field_prob`). The error
    /// names the parameter as the spec spells it (`kappa`, `from_sensor.cell_m`, ...).
    pub fn validate(&self) -> Result<(), LocalizerError> {
        match self {
            LocalizerSpec::Grid(c) => c.validate(),
            LocalizerSpec::Mcl(c) => check_shared(&shared_of!(c)),
            LocalizerSpec::Amcl(c) => {
                check_shared(&shared_of!(c))?;
                check_recovery(c)
            }
            LocalizerSpec::Nav2Amcl(n) => {
                let c = &AmclConfig::from(n.clone());
                check_shared(&shared_of!(c))?;
                // Nav2's gains 0 / 0 (its defaults) switch recovery off; nothing to check.
                if c.recovery_off() {
                    return Ok(());
                }
                check_recovery(c)
            }
            LocalizerSpec::MixtureMcl(c) => {
                check_shared(&shared_of!(c))?;
                if c.robot_model_type != RobotModelType::Differential {
                    return Err(LocalizerError::invalid(
                        "robot_model_type",
                        "differential (Mixture-MCL weights with the differential \
                                   model's density)",
                        format!("{:?}", c.robot_model_type),
                    ));
                }
                // The blocks one by one, so that an error names its block.
                c.kde.validate().map_err(|e| prefix(e, "kde"))?;
                c.from_sensor
                    .validate()
                    .map_err(|e| prefix(e, "from_sensor"))?;
                check_proposal_range(c.laser_max_range)?;
                MixtureParams {
                    phi: c.phi,
                    kidnap_prior: c.kidnap_prior,
                    ..MixtureParams::default()
                }
                .validate()
            }
        }
    }

    /// One line per value that is valid but makes the localizer behave in a way its name does
    /// not suggest: `recovery_alpha_fast == recovery_alpha_slow` (the chapter's exercise of a
    /// blind detector: `w_fast` equals `w_slow` at every step, so `p_inject` is 0 and nothing
    /// is ever injected).
    pub fn notes(&self) -> Vec<String> {
        let c = match self {
            LocalizerSpec::Amcl(c) => c.clone(),
            LocalizerSpec::Nav2Amcl(n) => AmclConfig::from(n.clone()),
            _ => return Vec::new(),
        };
        if c.recovery_alpha_fast == c.recovery_alpha_slow && !c.recovery_off() {
            vec![format!(
                "recovery_alpha_fast = recovery_alpha_slow = {}: w_fast equals w_slow at every \
                 step, so p_inject is 0 and the detector is blind by construction (no particle \
                 is ever injected)",
                c.recovery_alpha_fast
            )]
        } else {
            Vec::new()
        }
    }
}

/// The checks of the particle filter's shared part: the filter, the measurement model and
/// the combinations between them.
pub(super) fn check_shared(s: &Shared<'_>) -> Result<(), LocalizerError> {
    s.filter.validate()?;
    if s.lf.beam_skip.is_some() && s.model != LaserModelType::LikelihoodFieldProb {
        // Nav2 has beam skipping in `likelihood_field_model_prob.cpp` only.
        return Err(LocalizerError::invalid(
            "do_beamskip",
            "laser_model_type likelihood_field_prob (the only model Nav2 skips beams in)",
            format!("true with laser_model_type {:?}", s.model),
        ));
    }
    // The four-way mixture must be a distribution wherever it is a likelihood: the proper
    // likelihood field, the beam model, and the range test's p(short | z).
    if s.model != LaserModelType::LikelihoodField || s.filter.range_test.is_some() {
        check_mixture_sum(&s.four)?;
    }
    if s.model == LaserModelType::Beam || s.filter.range_test.is_some() {
        s.beam.validate()?;
    }
    // The likelihood field's own parameters matter only to the likelihood-field models.
    if s.model == LaserModelType::Beam {
        Ok(())
    } else {
        s.lf.validate()
    }
}

/// Augmented MCL's detector and injector. Equal gains are accepted (see
/// [`LocalizerSpec::notes`]); a long-term gain above the short-term one is refused.
fn check_recovery(c: &AmclConfig) -> Result<(), LocalizerError> {
    SurpriseDetector::validated(c.recovery_alpha_fast, c.recovery_alpha_slow)?;
    if c.injector == InjectorKind::FromSensor {
        c.from_sensor
            .validate()
            .map_err(|e| prefix(e, "from_sensor"))?;
        check_proposal_range(c.laser_max_range)?;
    }
    Ok(())
}

/// The sensor proposal needs the sensor's maximum range itself (its uniform `z_rand`
/// density), not "the scan's own" that a value <= 0 means to the measurement model.
fn check_proposal_range(laser_max_range: f64) -> Result<(), LocalizerError> {
    if laser_max_range.is_finite() && laser_max_range > 0.0 {
        Ok(())
    } else {
        Err(LocalizerError::invalid(
            "laser_max_range",
            "a finite range > 0 m (the sensor proposal needs it)",
            laser_max_range,
        ))
    }
}

/// Spells a nested parameter as the spec does (`kappa` of the sensor proposal ->
/// `from_sensor.kappa`).
fn prefix(e: LocalizerError, block: &str) -> LocalizerError {
    match e {
        LocalizerError::InvalidParameter {
            name,
            expected,
            got,
        } => LocalizerError::invalid(format!("{block}.{name}"), expected, got),
        other => other,
    }
}
