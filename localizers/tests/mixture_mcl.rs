//! Mixture-MCL and Augmented MCL with the FromSensor injector, built through
//! `localizers::build`, on a kidnap in the synthetic Apartment with noise-free scans.

mod proposal_support;

use std::sync::Arc;

use localizers::{
    AmclConfig, Initialization, InjectorKind, LocalizerSpec, MclConfig, MixtureMclConfig, Pose2,
    build,
};
use proposal_support::*;

const TEN_DEG: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// Tracks in room B for 4 updates, is teleported to the living room, drives on for 8 more.
/// Odometry is exact and continuous across the teleport (+0.3 m along x per update). Returns,
/// per update after the teleport, whether the estimate was within 0.3 m and 10 deg of the
/// truth, and the diagnostics' injected counts.
fn kidnap_run(spec: &LocalizerSpec, seed: u64) -> (Vec<bool>, Vec<usize>) {
    let map = Arc::new(apartment_like());
    let mount = front_mount();
    let mut loc = build(spec, map.clone(), mount, seed).unwrap();
    let before: Vec<Pose2> = (0..4)
        .map(|k| Pose2::new(5.0 + 0.3 * k as f64, 7.0, 0.0))
        .collect();
    let after: Vec<Pose2> = (0..8)
        .map(|k| Pose2::new(3.0 + 0.3 * k as f64, 3.0, 0.0))
        .collect();
    loc.initialize(&Initialization::Tracking {
        mean: before[0],
        covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.003]],
    })
    .unwrap();
    let mut near_truth = Vec::new();
    let mut injected = Vec::new();
    for (step, truth) in before.iter().chain(&after).enumerate() {
        let odom = Pose2::new(0.3 * step as f64, 0.0, 0.0);
        let scan = synth_scan(&map, truth, &mount, 360);
        let d = loc.update(&odom, &scan, false).unwrap();
        assert!(d.corrected, "every 0.3 m step corrects");
        if step == before.len() - 1 {
            let e = loc.estimate().unwrap();
            assert!(
                near(&e.pose, truth, 0.3, TEN_DEG),
                "lost before the kidnap: {e:?}"
            );
        }
        if step >= before.len() {
            let e = loc.estimate().unwrap();
            near_truth.push(near(&e.pose, truth, 0.3, TEN_DEG));
            injected.push(d.injected);
        }
    }
    (near_truth, injected)
}

fn steps_to_recover(near: &[bool]) -> Option<usize> {
    // Recovered at the first update from which the estimate stays near the truth.
    (0..near.len())
        .find(|&i| near[i..].iter().all(|&b| b))
        .map(|i| i + 1)
}

#[test]
fn mixture_mcl_recovers_from_a_kidnap_where_plain_mcl_does_not() {
    let mixture = LocalizerSpec::MixtureMcl(MixtureMclConfig {
        max_particles: 500,
        ..MixtureMclConfig::default()
    });
    let mcl = LocalizerSpec::Mcl(MclConfig {
        max_particles: 500,
        ..MclConfig::default()
    });
    // Three seeds each: Mixture-MCL must recover within 3 updates of the teleport in all three,
    // plain MCL in none within the 8 updates.
    for seed in [1, 2, 3] {
        let (near, injected) = kidnap_run(&mixture, seed);
        let steps = steps_to_recover(&near);
        println!(
            "mixture_mcl seed {seed}: {near:?}, recovered after {steps:?}, sensor {injected:?}"
        );
        assert!(steps.is_some_and(|s| s <= 3), "seed {seed}: {near:?}");
        // phi = 0.05 of 500: 25 sensor-stream particles every update.
        assert!(injected.iter().all(|&n| n == 25), "{injected:?}");
        let (near, _) = kidnap_run(&mcl, seed);
        println!("mcl seed {seed}: {near:?}");
        assert!(near.iter().all(|&b| !b), "plain MCL recovered: {near:?}");
    }
}

#[test]
fn augmented_mcl_with_the_from_sensor_injector_recovers_from_a_kidnap() {
    let spec = LocalizerSpec::Amcl(AmclConfig {
        max_particles: 1000,
        min_particles: 300,
        injector: InjectorKind::FromSensor,
        ..AmclConfig::default()
    });
    for seed in [1, 2, 3] {
        let (near, injected) = kidnap_run(&spec, seed);
        let steps = steps_to_recover(&near);
        println!("amcl+from_sensor seed {seed}: {near:?}, after {steps:?}, injected {injected:?}");
        assert!(steps.is_some_and(|s| s <= 4), "seed {seed}: {near:?}");
        assert!(
            injected[0] > 0,
            "the drop in likelihood must trigger injection"
        );
    }
}

#[test]
fn mixture_mcl_spec_round_trips_and_refuses_bad_values() {
    let spec: LocalizerSpec = serde_json::from_str(
        r#"{"type": "mixture_mcl", "phi": 0.1, "max_particles": 800,
            "kde": {"min_bandwidth_xy": 0.1}, "from_sensor": {"coarse_budget": 4096}}"#,
    )
    .unwrap();
    let LocalizerSpec::MixtureMcl(c) = &spec else {
        panic!("wrong variant {spec:?}");
    };
    assert_eq!((c.phi, c.max_particles), (0.1, 800));
    assert_eq!(c.kde.min_bandwidth_xy, 0.1);
    assert_eq!(c.from_sensor.coarse_budget, 4096);
    assert_eq!(c.from_sensor.max_beams, 60);
    let back: LocalizerSpec = serde_json::from_str(&serde_json::to_string(&spec).unwrap()).unwrap();
    assert_eq!(back, spec);
    assert!(
        serde_json::from_str::<LocalizerSpec>(r#"{"type": "mixture_mcl", "phy": 0.1}"#).is_err()
    );
    let amcl: LocalizerSpec =
        serde_json::from_str(r#"{"type": "amcl", "injector": "from_sensor"}"#).unwrap();
    let map = Arc::new(twin_rooms());
    assert!(build(&amcl, map.clone(), front_mount(), 1).is_ok());
    for (json, name) in [
        (r#"{"type": "mixture_mcl", "phi": 1.0}"#, "phi"),
        (
            r#"{"type": "mixture_mcl", "kidnap_prior": -0.5}"#,
            "kidnap_prior",
        ),
        (
            r#"{"type": "mixture_mcl", "from_sensor": {"sigma_hit": 0.0}}"#,
            "sigma_hit",
        ),
        (
            r#"{"type": "mixture_mcl", "kde": {"cutoff": 9.0}}"#,
            "cutoff",
        ),
    ] {
        let spec: LocalizerSpec = serde_json::from_str(json).unwrap();
        let err = build(&spec, map.clone(), front_mount(), 1)
            .err()
            .expect("refused");
        assert!(err.to_string().contains(name), "{json}: {err}");
    }
}
