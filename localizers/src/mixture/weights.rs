//! Mixing the two streams of Mixture-MCL with correctly normalised weights.
//!
//! # Estimator
//! Both streams are self-normalised importance samplers of the same target
//! `f(x) = eta p(z | x, m)^(1/kappa) bel(x)` (the chapter's derivation, step 1):
//! - motion stream: `x ~ bel(x)` (the propagated set), weight `f / bel = p(z | x)^(1/kappa)`
//!   (times the particle's previous weight when the filter did not resample);
//! - sensor stream: `x ~ g(x)`, weight `f / g`; the general ratio is
//!   [`sensor_log_weight`]`(ln bel, ln p^(1/kappa), ln g)`, which for the ideal sensor proposal
//!   `g = eta p(z | x)^(1/kappa)` is `bel(x)` alone.
//!
//! Each stream's weights are normalised within the stream, then scaled by `1 - phi` and `phi`:
//! the union is a convex combination of two consistent estimators of `f`, hence consistent,
//! and the share of the sensor stream is exactly `phi` whatever its raw weights (Thrun, Fox,
//! Burgard & Dellaert 2001). Everything is done in log space so that streams whose raw weights
//! underflow (a sharp likelihood, a sensor pose far from the prediction) stay finite.

use crate::core::LocalizerError;

/// `ln(sum exp(v))`, stable; `-inf` for an empty slice or all `-inf`.
pub fn log_sum_exp(values: &[f64]) -> f64 {
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if max == f64::NEG_INFINITY {
        return f64::NEG_INFINITY;
    }
    max + values.iter().map(|v| (v - max).exp()).sum::<f64>().ln()
}

/// The importance log-weight of a sensor-stream sample: target over proposal,
/// `ln bel(x) + ln p(z | x)^(1/kappa) - ln g(x)`. All three are logs of densities (or of
/// tempered likelihoods) at the sample.
pub fn sensor_log_weight(log_prior: f64, log_likelihood_tempered: f64, log_proposal: f64) -> f64 {
    log_prior + log_likelihood_tempered - log_proposal
}

/// Normalises each stream in place in log space and scales it by its share: afterwards
/// `sum exp(motion) = 1 - phi` and `sum exp(sensor) = phi`. An empty sensor stream leaves the
/// motion stream with the whole mass (the update is then plain MCL).
///
/// Refuses `phi` outside [0, 1), NaN log-weights, an empty or all-impossible motion stream,
/// and a non-empty sensor stream whose weights are all `-inf` (the caller must give its
/// density estimate a floor; see `MixtureParams::kidnap_prior`).
pub fn mix_streams(motion: &mut [f64], sensor: &mut [f64], phi: f64) -> Result<(), LocalizerError> {
    if !(0.0..1.0).contains(&phi) {
        return Err(LocalizerError::invalid(
            "phi",
            "a sensor-stream share in [0, 1)",
            phi,
        ));
    }
    if motion.iter().chain(sensor.iter()).any(|v| v.is_nan()) {
        return Err(LocalizerError::Diverged(
            "NaN log-weight in a mixture stream".into(),
        ));
    }
    let lse_m = log_sum_exp(motion);
    if lse_m == f64::NEG_INFINITY || lse_m.is_nan() {
        return Err(LocalizerError::Diverged(
            "the motion stream has no particle with a positive weight".into(),
        ));
    }
    let (share_m, share_s) = if sensor.is_empty() || phi == 0.0 {
        (1.0, 0.0)
    } else {
        (1.0 - phi, phi)
    };
    let shift_m = share_m.ln() - lse_m;
    motion.iter_mut().for_each(|v| *v += shift_m);
    if sensor.is_empty() {
        return Ok(());
    }
    let lse_s = log_sum_exp(sensor);
    if lse_s == f64::NEG_INFINITY {
        return Err(LocalizerError::Diverged(
            "every sensor-stream particle has zero weight (no density floor)".into(),
        ));
    }
    let shift_s = share_s.ln() - lse_s;
    sensor.iter_mut().for_each(|v| *v += shift_s);
    Ok(())
}
