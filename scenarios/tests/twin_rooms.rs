//! The twin rooms in the simulated Apartment: why translated pairs (not mirrored ones) are the
//! chapter's ambiguity, and that a particle filter whose likelihood does not over-count the
//! twins' few differing beams holds both rooms for a while.
//!
//! One simulated trial of the built-in `twin_rooms_translated` (route cut to 18 s: the loop in
//! the east half of room A, before the doorway), seed 1, from the scenario's start without its
//! per-trial jitter.

use localizers::{LikelihoodField, LikelihoodFieldParams, SensorModel};
use localizers::{LocalizerSpec, Pose2};
use scenarios::log::SensorLog;
use scenarios::runner::{prepare, replay, simulate};
use scenarios::scoring::{LocalizedCriterion, score_global};
use scenarios::spec::{LoadedScenario, builtin};

fn scenario(seconds: f64) -> LoadedScenario {
    let mut sc = builtin("twin_rooms_translated").unwrap().unwrap();
    sc.spec.duration_s.value = seconds;
    // The scenario's own start (its trials jitter it so that they are distinct samples; the
    // figures here are of this one pose).
    let start = &mut sc.spec.start.as_mut().unwrap().value;
    start.jitter_xy_m = 0.0;
    start.jitter_yaw_deg = 0.0;
    sc
}

fn log(sc: &LoadedScenario) -> SensorLog {
    simulate(&prepare(sc).unwrap(), 1, 0).unwrap()
}

#[test]
fn translated_twin_sees_the_same_scan_and_the_mirrored_twin_does_not() {
    let sc = scenario(12.0);
    let log = log(&sc);
    let lf = LikelihoodField::new(&log.map, log.mount, LikelihoodFieldParams::default()).unwrap();
    let mut translate_gaps = Vec::new();
    let mut least_mirror = f64::INFINITY;
    for tick in &log.ticks {
        let scan = lf.prepare(&tick.scan);
        let q = tick.true_pose;
        let truth = lf.log_likelihood(&scan, &q);
        let translate = lf.log_likelihood(&scan, &Pose2::new(q.x + 8.0, q.y, q.theta));
        let mirror = lf.log_likelihood(
            &scan,
            &Pose2::new(12.0 - q.x, q.y, std::f64::consts::PI - q.theta),
        );
        translate_gaps.push((truth - translate).abs());
        least_mirror = least_mirror.min(truth - mirror);
    }
    translate_gaps.sort_by(f64::total_cmp);
    let n = translate_gaps.len();
    let (median, p90) = (translate_gaps[n / 2], translate_gaps[n * 9 / 10]);
    println!(
        "{n} scans: |ll(truth) - ll(translate)| median {median:.2}, p90 {p90:.2}, max {:.2}; \
         ll(truth) - ll(mirror) >= {least_mirror:.2} nats",
        translate_gaps[n - 1]
    );
    assert!(n >= 100);
    // The translate differs only through the doorway, which the east half of room A sees
    // little of: under a nat at most scans (of ~60 beams), ~5 where the doorway's edges show.
    assert!(median < 1.0 && p90 < 6.0, "{median} {p90}");
    assert!(translate_gaps[n - 1] < least_mirror / 3.0);
    // The mirror image of a scan is a different scan.
    assert!(least_mirror > 20.0, "{least_mirror}");
}

#[test]
fn translated_pairs_keep_both_rooms_for_a_flat_likelihood() {
    let sc = scenario(18.0);
    let log = log(&sc);
    let spec: LocalizerSpec = serde_json::from_value(serde_json::json!({
        "type": "mcl", "max_particles": 2000, "laser_model_type": "likelihood_field"
    }))
    .unwrap();
    let r = replay(&log, &spec, 7, &sc.spec.regions, None);
    assert!(r.failure.is_none(), "{:?}", r.failure);
    let first = r.steps[0].region_mass.clone().unwrap();
    let g = score_global(&r.steps, &LocalizedCriterion::default());
    println!(
        "first masses A/C {first:?}; bimodal {:?} s of {} s",
        g.bimodal_s, 18
    );
    // Exact pairs: the two rooms hold the same particles but for the shift, and the first
    // update barely tells them apart.
    assert!(
        first[0] > 0.1 && (first[0] - first[1]).abs() < 0.05,
        "{first:?}"
    );
    // Both rooms hold >= 20% for most of the loop in the east half of room A.
    let b = g.bimodal_s.unwrap();
    assert!(b >= 9.0, "bimodal {b} s");
    // And the estimate never claims confidence (mass >= 0.7) on the wrong twin for 2 s.
    assert!(!g.wrong_mode);
}
