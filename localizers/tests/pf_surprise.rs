//! Augmented MCL's surprise detector: the chapter's worked example to the printed digits, the
//! single glitch, the blind detector, and the filter-level property that injection reacts to
//! a drop in likelihood and not to a change in particle count.

mod pf_support;

use std::sync::Arc;

use localizers::{
    AugmentedRecovery, FilterConfig, FreeSpace, KldParams, ParticleFilter, SurpriseDetector,
    UniformFree,
};
use localizers::{LikelihoodField, LikelihoodFieldParams};
use localizers::{LocalizerError, OdometryControl, Pose2};

fn round_to(x: f64, digits: i32) -> f64 {
    let s = 10f64.powi(digits);
    (x * s).round() / s
}

#[test]
fn worked_example_kidnap_schedule_to_the_printed_digits() {
    let mut d = SurpriseDetector::new(0.5, 0.05);
    d.seed(1.0);
    // (w_fast, digits), (w_slow, digits), (p_inject to 3 digits), injected at M = 1000.
    let table = [
        (0.6, 1, 0.96, 2, 0.375, 375),
        (0.4, 1, 0.922, 3, 0.566, 566),
        (0.3, 1, 0.8859, 4, 0.661, 661),
        (0.25, 2, 0.85161, 5, 0.706, 706),
        (0.225, 3, 0.81903, 5, 0.725, 725),
    ];
    for (t, &(wf, fd, ws, sd, p, inj)) in table.iter().enumerate() {
        let p_inject = d.update(0.2);
        assert_eq!(round_to(d.w_fast, fd), wf, "w_fast at t = {}", t + 1);
        // The chapter chains rounded values: its t = 5 entry 0.81903 is 0.85161 - 0.05 * 0.65161,
        // while the exact recursion gives 0.81902475. Every entry agrees to within one unit of
        // its last printed digit; t = 1..4 round exactly to the printed value.
        assert!(
            (d.w_slow - ws).abs() <= 10f64.powi(-sd),
            "w_slow at t = {}",
            t + 1
        );
        if t < 4 {
            assert_eq!(round_to(d.w_slow, sd), ws, "w_slow at t = {}", t + 1);
        } else {
            assert!((d.w_slow - 0.819_024_75).abs() < 1e-12);
        }
        assert_eq!(round_to(p_inject, 3), p, "p_inject at t = {}", t + 1);
        assert_eq!(
            (1000.0 * p_inject).round() as usize,
            inj,
            "injected at t = {}",
            t + 1
        );
    }
}

#[test]
fn single_glitch_schedule_and_waste() {
    let mut d = SurpriseDetector::new(0.5, 0.05);
    d.seed(1.0);
    let mut ps = vec![d.update(0.2)];
    ps.extend((0..4).map(|_| d.update(1.0)));
    let printed = [0.375, 0.1684, 0.0663, 0.0163, 0.0000];
    for (t, (&p, &want)) in ps.iter().zip(&printed).enumerate() {
        assert_eq!(round_to(p, 4), want, "glitch p_inject at t = {}", t + 1);
    }
    assert_eq!(ps[4], 0.0, "injection must switch itself off");
    let wasted: f64 = ps.iter().sum();
    assert!(wasted < 0.63, "{wasted} M particles wasted");
    assert!(wasted > 0.62, "{wasted}: the chapter's total is 0.626 M");
}

#[test]
fn equal_gains_make_the_detector_blind() {
    let mut d = SurpriseDetector::new(0.3, 0.3);
    d.seed(1.0);
    for w in [0.2, 0.01, 5.0, 1e-9, 0.7, 0.0, 3.0] {
        assert_eq!(d.update(w), 0.0);
        assert_eq!(d.w_fast, d.w_slow);
    }
    // A filter accepts it (the chapter's exercise); an inverted detector, long-term gain
    // above the short-term one, is refused, naming the parameter.
    assert!(SurpriseDetector::validated(0.3, 0.3).is_ok());
    match SurpriseDetector::validated(0.01, 0.3) {
        Err(LocalizerError::InvalidParameter { name, .. }) => {
            assert_eq!(name, "recovery_alpha_slow")
        }
        other => panic!("{other:?}"),
    }
    assert!(SurpriseDetector::validated(0.1, 0.001).is_ok());
}

#[test]
fn first_update_seeds_the_detector() {
    let mut d = SurpriseDetector::new(0.5, 0.05);
    assert!(!d.is_seeded());
    assert_eq!(d.update(0.37), 0.0);
    assert_eq!((d.w_fast, d.w_slow), (0.37, 0.37));
}

/// Augmented MCL with KLD on the synthetic map, all particles at the true pose (so KLD shrinks
/// the set from `max_particles` to `min_particles` on the first resampling).
fn amcl_at(truth: Pose2) -> ParticleFilter<LikelihoodField, AugmentedRecovery<UniformFree>> {
    let map = pf_support::asymmetric_map(0.05);
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let sensor =
        LikelihoodField::new(&map, pf_support::mount(), LikelihoodFieldParams::default()).unwrap();
    let config = FilterConfig {
        max_particles: 2000,
        min_particles: 100,
        kld: Some(KldParams::default()),
        ..FilterConfig::default()
    };
    let recovery = AugmentedRecovery::new(
        SurpriseDetector::validated(0.5, 0.05).unwrap(),
        UniformFree::new(free.clone()),
    );
    let mut pf = ParticleFilter::new("amcl", config, sensor, recovery, None, free, 5).unwrap();
    pf.initialize_tracking(&truth, &[[0.0; 3]; 3]).unwrap();
    pf
}

#[test]
fn injection_ignores_a_change_in_particle_count_and_reacts_to_a_likelihood_drop() {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None);
    let mut pf = amcl_at(truth);
    let still = OdometryControl::default();
    // Step 1 seeds the detector with 2000 particles; KLD then keeps only 100 (one bin).
    let d1 = pf.step(&still, &scan, false).unwrap();
    assert_eq!(d1.p_inject, Some(0.0));
    assert_eq!(
        d1.particle_count, 100,
        "KLD shrinks a one-bin set to min_particles"
    );
    // Steps 2..4: 100 particles, same likelihood. A w_avg carrying a 1/M factor would have
    // jumped 20x here; ours is the weighted mean of per-particle levels and does not move.
    for _ in 0..3 {
        let d = pf.step(&still, &scan, false).unwrap();
        let (a, b) = (d.w_avg.unwrap(), d1.w_avg.unwrap());
        assert!((a - b).abs() < 1e-12 * b, "{a} vs {b}");
        // Up to rounding of the two sums (1e-14 here, against 0.95 for a 1/M factor).
        assert!(d.p_inject.unwrap() < 1e-12, "{:?}", d.p_inject);
        assert_eq!(d.injected, 0);
    }
    // Now the robot is elsewhere (a kidnap): same M, the likelihood collapses, injection fires.
    let elsewhere =
        pf_support::synth_scan(&map, &mount, &Pose2::new(1.5, 2.5, -2.0), 180, 0.0, None);
    let d = pf.step(&still, &elsewhere, false).unwrap();
    assert!(
        d.w_avg.unwrap() < 0.5 * d1.w_avg.unwrap(),
        "{:?} vs {:?}",
        d.w_avg,
        d1.w_avg
    );
    let p = d.p_inject.unwrap();
    assert!(p > 0.2, "p_inject {p}");
    assert!(d.injected > 0, "injected {}", d.injected);
}

#[test]
fn injected_count_is_binomial_in_p_inject() {
    // With the chapter's detector the first kidnap step has p_inject = 1 - w_fast/w_slow; over
    // 1000 slots the injected count must be within 4 binomial standard deviations of M p.
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let map_arc = Arc::new(map.clone());
    let free = Arc::new(FreeSpace::new(&map_arc).unwrap());
    let sensor = LikelihoodField::new(&map, mount, LikelihoodFieldParams::default()).unwrap();
    let config = FilterConfig {
        max_particles: 1000,
        ..FilterConfig::default()
    };
    let recovery = AugmentedRecovery::new(
        SurpriseDetector::validated(0.5, 0.05).unwrap(),
        UniformFree::new(free.clone()),
    );
    let mut pf = ParticleFilter::new("amcl", config, sensor, recovery, None, free, 9).unwrap();
    pf.initialize_tracking(&truth, &[[0.0; 3]; 3]).unwrap();
    let still = OdometryControl::default();
    pf.step(
        &still,
        &pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None),
        false,
    )
    .unwrap();
    let elsewhere =
        pf_support::synth_scan(&map, &mount, &Pose2::new(1.5, 2.5, -2.0), 180, 0.0, None);
    let d = pf.step(&still, &elsewhere, false).unwrap();
    let p = d.p_inject.unwrap();
    let mean = 1000.0 * p;
    let sd = (1000.0 * p * (1.0 - p)).sqrt();
    assert!(p > 0.1);
    assert!(
        (d.injected as f64 - mean).abs() < 4.0 * sd,
        "{} vs {mean} +- {sd}",
        d.injected
    );
    assert_eq!(d.particle_count, 1000);
}
