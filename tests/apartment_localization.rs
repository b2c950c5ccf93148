//! End-to-end properties in the simulated Apartment (not a synthetic map): MCL tracks
//! a known start, plain MCL rarely recovers from a kidnap, and Augmented MCL usually does with
//! either injector (uniform, Table 8.3 as written, and sensor-driven). Seeded (master seed 1),
//! so the counts are exact for this code; the bounds leave a margin around the counts measured
//! when the test was written (stated per test).

use scenarios::events::Silent;
use scenarios::report::Summary;
use scenarios::runner::{RunOptions, prepare, run};
use scenarios::spec::load_str;

fn run_text(text: &str) -> Summary {
    let sc = load_str(text, "<apartment test>", None).expect("valid scenario");
    let p = prepare(&sc).expect("prepares");
    let opts = RunOptions {
        master_seed: 1,
        git_revision: Some("test".into()),
        ..RunOptions::default()
    };
    run(&[p], &opts, &Silent)
}

/// The built-in tracking loop (living room, corridor, room B, kitchen) for 30 s, 6 seeds.
const TRACKING: &str = r#"
name: apartment_tracking
trials: 6
duration_s: 30
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [6.0, 4.75], [6.0, 7.0], [6.0, 4.75],
              [3.75, 4.75], [3.75, 3.2], [7.0, 3.2], [9.0, 3.2], [9.0, 1.35], [9.0, 3.2],
              [7.0, 3.2]]
  loop: true
  max_speed_mps: 0.6
task: {type: tracking, initial_sigma_xy_m: 0.1, initial_sigma_yaw_deg: 5}
localizers:
  - {name: mcl, spec: {type: mcl, max_particles: 1000}}
"#;

#[test]
fn mcl_tracks_a_known_start_in_the_apartment() {
    let s = run_text(TRACKING);
    let a = s.aggregate("apartment_tracking", "mcl").expect("aggregate");
    assert_eq!(a.failures, 0);
    // Measured when written: 6/6 seeds localized at >= 95% of scans, worst RMSE below 0.15 m.
    assert!(a.success.successes >= 5, "{:?}", a.success);
    let worst = a.rmse_position_m.max.expect("rmse");
    assert!(worst < 0.2, "worst position RMSE {worst} m");
}

/// The built-in kidnapped scenario (teleport >= 3 m at a seeded time in [15, 20] s), 50 seeds
/// (about 10 s in the test profile; 12 seeds cannot tell 4/12 from 7/12).
const KIDNAPPED: &str = r#"
name: kidnapped
trials: 50
duration_s: 45
lidar: {noise: {sigma_hit: 0.01, p_rand: 0.01, p_max: 0.01}}
route:
  random_tour: {goals: 8, clearance_m: 0.35}
  max_speed_mps: 0.5
task: {type: kidnapped, kidnap_window_s: [15, 20], min_distance_m: 3.0}
localizers:
  - {name: mcl, spec: {type: mcl, max_particles: 1000}}
  - {name: amcl, spec: {type: amcl, max_particles: 2000, min_particles: 300}}
  - {name: amcl_from_sensor, spec: {type: amcl, max_particles: 2000, min_particles: 300, injector: from_sensor}}
"#;

/// The chapter's "plain MCL rarely recovers from a kidnap while Augmented MCL usually does", with
/// uniform injection (Table 8.3 as written) and with the sensor-driven injector. Counts
/// measured when written (50 seeds, master seed 1, with the runner from a704454 on, where the
/// robot rejoins its route after the teleport) are printed by the test and stated at the
/// asserts; the bounds leave a margin for unrelated changes to the simulation. For scale, on the same simulation the earlier
/// resampler (KLD on the resampled set, then p_inject of those slots replaced) recovered 33/50
/// with uniform injection, median 16.2 s, against 46/50, median 7.0 s, now; that difference is
/// pinned without the simulator in `localizers/tests/pf_injection.rs`.
#[test]
fn plain_mcl_rarely_recovers_from_a_kidnap_while_augmented_mcl_usually_does() {
    let s = run_text(KIDNAPPED);
    let mcl = s.aggregate("kidnapped", "mcl").expect("mcl");
    let uniform = s.aggregate("kidnapped", "amcl").expect("amcl");
    let sensor = s
        .aggregate("kidnapped", "amcl_from_sensor")
        .expect("amcl_from_sensor");
    let n = |a: &scenarios::report::Aggregate| a.success.successes;
    eprintln!(
        "kidnap recoveries of 50: mcl {}, amcl (uniform) {}, amcl_from_sensor {}",
        n(mcl),
        n(uniform),
        n(sensor)
    );
    // Measured when written: mcl 6/50, amcl 46/50, amcl_from_sensor 47/50; since the random
    // tour no longer fails two of these trials: 6, 47 and 49 of 50; since its goals are drawn
    // in the start's own free region (other tours): 5, 43 and 50 of 50.
    assert!(n(mcl) <= 12, "mcl recovered {:?}", mcl.success);
    // "Usually": a clear majority (at least 76%) for both injectors; 38 also excludes the
    // earlier resampler's 33.
    assert!(n(uniform) >= 38, "amcl recovered {:?}", uniform.success);
    assert!(
        n(sensor) >= 40,
        "amcl_from_sensor recovered {:?}",
        sensor.success
    );
    assert!(
        n(uniform) >= n(mcl) + 25,
        "amcl {} vs mcl {}",
        n(uniform),
        n(mcl)
    );
    // The injection signal as a detector: it fires while tracking well (measured when written:
    // 3.7 and 4.0 false alarms per minute localized; with today's tours 3.7 and 3.8), so it
    // often is already on at the kidnap and a rise from 2 s of quiet after it is counted in
    // only about half the runs (21 and 27 of 50, today 26 and 33; every run counted
    // "detected" before false alarms were scored). Plain MCL has no detector at all.
    for a in [uniform, sensor] {
        let detected = a.detected.expect("detection rate");
        eprintln!(
            "{}: detected {}/50, {:.2} false alarms per minute",
            a.localizer,
            detected.successes,
            a.false_alarms_per_min.unwrap_or(f64::NAN)
        );
        assert!((10..=40).contains(&detected.successes), "{detected:?}");
        let fa = a.false_alarms_per_min.expect("false-alarm rate");
        assert!(fa > 1.0, "false alarms per minute {fa}");
    }
    assert_eq!(mcl.detected.map_or(0, |d| d.successes), 0);
    assert_eq!(mcl.false_alarms_per_min, Some(0.0));
}

/// The chapter's exercise "blind the detector on purpose" as the built-in `blind_detector`
/// scenario: `recovery_alpha_fast == recovery_alpha_slow` is accepted (it used to be refused
/// as an inverted detector) and behaves as the exercise predicts. On the 0.6 s LiDAR glitch
/// the usual gains inject while localized (false alarms) and the blind filter does not; on
/// the kidnap the usual gains recover and the blind filter, which can never inject, mostly
/// does not. Measured when written (12 trials, master seed 1): amcl 12/12 recovered, 3.2
/// false alarms per minute; amcl_blind 2/12, no detection, no false alarm; with the random
/// tour's goals drawn in the start's region (other tours): 11/12 and 3.7, against 0/12.
#[test]
fn a_blind_detector_never_injects_on_a_glitch_or_a_kidnap() {
    let sc = scenarios::spec::builtin("blind_detector")
        .expect("built in")
        .expect("valid");
    let p = prepare(&sc).expect("prepares");
    let opts = RunOptions {
        master_seed: 1,
        git_revision: Some("test".into()),
        ..RunOptions::default()
    };
    let s = run(&[p], &opts, &Silent);
    let amcl = s.aggregate("blind_detector", "amcl").expect("amcl");
    let blind = s.aggregate("blind_detector", "amcl_blind").expect("blind");
    eprintln!(
        "recovered of 12: amcl {}, amcl_blind {}; false alarms / min: {:?} vs {:?}",
        amcl.success.successes,
        blind.success.successes,
        amcl.false_alarms_per_min,
        blind.false_alarms_per_min
    );
    // Blind by construction: p_inject is 0 at every step of every run.
    for r in s.runs.iter().filter(|r| r.key.localizer == "amcl_blind") {
        let k = r.kidnap.as_ref().expect("kidnap score");
        assert!(!k.detected && k.false_alarms == 0, "{:?}: {k:?}", r.key);
    }
    assert_eq!(blind.false_alarms_per_min, Some(0.0));
    assert!(blind.success.successes <= 4, "{:?}", blind.success);
    // The usual gains see the glitch and the kidnap.
    assert!(amcl.false_alarms_per_min.expect("rate") > 0.5);
    assert!(amcl.success.successes >= 10, "{:?}", amcl.success);
}
