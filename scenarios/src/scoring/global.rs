//! Global localization: how long until the belief settles on the truth, and whether it
//! settled confidently on the wrong place first.

use serde::{Deserialize, Serialize};

use super::criterion::{LocalizedCriterion, first_held};
use super::trace::{StepRecord, corrections_between, step_duration};

/// Global-localization scores of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GlobalScore {
    /// Localized and staying so for `hold_s` within the horizon.
    pub success: bool,
    /// Time from the first filter step to the start of the held localized run, seconds
    /// (`None`: never converged within the horizon, censored).
    pub time_to_converge_s: Option<f64>,
    /// Filter corrections up to and including the first step of the held run (see
    /// [`corrections_between`]).
    pub steps_to_converge: Option<u32>,
    /// A confident (mass >= `confident_mass`) but wrong estimate held for `hold_s`.
    pub wrong_mode: bool,
    /// Time from the first step to the onset of the first held wrong-mode run, seconds.
    pub wrong_mode_onset_s: Option<f64>,
    /// Total time during which at least two mode regions each held >= `mode_mass` of the
    /// belief, seconds (`None` when the scenario has no regions or no particles were given).
    pub bimodal_s: Option<f64>,
    /// The filter corrections at which two mode regions each held >= `mode_mass`: the
    /// chapter's "two clusters coexist for a dozen steps" in its own unit.
    #[serde(default)]
    pub bimodal_steps: Option<u32>,
}

/// Scores a global-localization trace.
pub fn score_global(steps: &[StepRecord], c: &LocalizedCriterion) -> GlobalScore {
    let t0 = steps.first().map_or(0.0, |s| s.t);
    let conv = first_held(steps, 0, c.hold_s, |s| c.is_localized(s));
    let wrong = first_held(steps, 0, c.hold_s, |s| c.is_wrong_confident(s));
    GlobalScore {
        success: conv.is_some(),
        time_to_converge_s: conv.map(|i| steps[i].t - t0),
        steps_to_converge: conv.map(|i| corrections_between(steps, 0, i)),
        wrong_mode: wrong.is_some(),
        wrong_mode_onset_s: wrong.map(|i| steps[i].t - t0),
        bimodal_s: bimodal_duration(steps, c.mode_mass),
        bimodal_steps: bimodal_corrections(steps, c.mode_mass),
    }
}

/// Total duration of the steps at which at least two regions each held >= `mode_mass` of
/// the mass; `None` when no step carries region masses.
pub fn bimodal_duration(steps: &[StepRecord], mode_mass: f64) -> Option<f64> {
    let mut any = false;
    let mut total = 0.0;
    for (i, s) in steps.iter().enumerate() {
        any |= s.region_mass.is_some();
        if two_modes(s, mode_mass) {
            total += step_duration(steps, i);
        }
    }
    any.then_some(total)
}

/// The correcting steps at which at least two regions each held >= `mode_mass`; `None` when
/// no step carries region masses.
pub fn bimodal_corrections(steps: &[StepRecord], mode_mass: f64) -> Option<u32> {
    steps.iter().any(|s| s.region_mass.is_some()).then(|| {
        steps
            .iter()
            .filter(|s| s.corrected && two_modes(s, mode_mass))
            .count() as u32
    })
}

/// Whether at least two regions each held >= `mode_mass` at this step.
fn two_modes(s: &StepRecord, mode_mass: f64) -> bool {
    s.region_mass
        .as_ref()
        .is_some_and(|m| m.iter().filter(|&&x| x >= mode_mass).count() >= 2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scoring::criterion::tests::step;

    #[test]
    fn converges_at_the_start_of_the_held_run() {
        // 10 Hz for 6 s: lost for 1.0 s, localized 1.0-1.5 (too short), lost, then localized
        // from 2.0 s on.
        let steps: Vec<_> = (0..60)
            .map(|i| {
                let t = i as f64 * 0.1;
                let ok = (0.95..1.55).contains(&t) || t >= 1.95;
                step(t, Some(if ok { 0.1 } else { 3.0 }), 0.0)
            })
            .collect();
        let g = score_global(&steps, &LocalizedCriterion::default());
        assert!(g.success);
        assert_eq!(g.steps_to_converge, Some(21));
        assert!((g.time_to_converge_s.unwrap() - 2.0).abs() < 1e-9);
        // mass 1.0 and wrong from 0 to 0.9 s only: not held for 2 s.
        assert!(!g.wrong_mode);
        assert_eq!(g.bimodal_s, None);
    }

    #[test]
    fn confident_wrong_mode_is_flagged_and_never_converging_is_censored() {
        let steps: Vec<_> = (0..40)
            .map(|i| step(i as f64 * 0.1, Some(8.0), 0.0))
            .collect();
        let g = score_global(&steps, &LocalizedCriterion::default());
        assert!(!g.success);
        assert_eq!(g.time_to_converge_s, None);
        assert!(g.wrong_mode);
        assert_eq!(g.wrong_mode_onset_s, Some(0.0));
        // Same but unconfident (mass 0.5): not a wrong mode.
        let low: Vec<_> = steps
            .iter()
            .cloned()
            .map(|mut s| {
                s.mass = 0.5;
                s
            })
            .collect();
        assert!(!score_global(&low, &LocalizedCriterion::default()).wrong_mode);
    }

    #[test]
    fn bimodal_time_counts_steps_with_two_modes_over_threshold() {
        let masses = [[0.5, 0.4], [0.3, 0.2], [0.79, 0.19], [0.1, 0.1]];
        let steps: Vec<_> = masses
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let mut s = step(i as f64 * 0.1, Some(0.0), 0.0);
                s.region_mass = Some(m.to_vec());
                s
            })
            .collect();
        // Steps 0 and 1 qualify (0.2 is inclusive), 0.1 s each.
        let b = bimodal_duration(&steps, 0.2).unwrap();
        assert!((b - 0.2).abs() < 1e-9);
    }
}
