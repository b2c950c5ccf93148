//! The particle filter end to end on the synthetic asymmetric map with scans ray cast on the
//! grid: MCL tracks a known start, plain MCL rarely recovers from a kidnap while Augmented MCL
//! usually does (seeded counts stated below), rayon updates are bit-identical to
//! single-threaded ones, and the spec refuses bad parameters by name.

mod pf_support;

use std::sync::Arc;

use localizers::{
    AmclConfig, Initialization, LocalizerError, LocalizerSpec, MclConfig, Pose2, build, filter_rng,
    normalize_angle,
};

fn mcl_spec(particles: usize) -> MclConfig {
    MclConfig {
        max_particles: particles,
        max_beams: 30,
        update_min_d: 0.0,
        update_min_a: 0.0,
        parallel: false,
        ..MclConfig::default()
    }
}

fn amcl_spec(particles: usize) -> AmclConfig {
    AmclConfig {
        max_particles: particles,
        kld: false,
        max_beams: 30,
        update_min_d: 0.0,
        update_min_a: 0.0,
        parallel: false,
        ..AmclConfig::default()
    }
}

/// Runs `spec` along `truth` (odometry from `odom`), starting tracked at `truth[0]`.
/// Returns the per-step (position error m, heading error rad) of the estimate.
fn run(spec: &LocalizerSpec, truth: &[Pose2], odom: &[Pose2], seed: u64) -> Vec<(f64, f64)> {
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let mut loc = build(spec, map.clone(), mount, seed).unwrap();
    let c = 0.1f64 * 0.1;
    loc.initialize(&Initialization::Tracking {
        mean: truth[0],
        covariance: [[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, c]],
    })
    .unwrap();
    let mut scan_rng = filter_rng(seed ^ 0xABCD);
    truth
        .iter()
        .zip(odom)
        .map(|(t, o)| {
            let scan = pf_support::synth_scan(&map, &mount, t, 180, 0.02, Some(&mut scan_rng));
            loc.update(o, &scan, false).unwrap();
            let e = loc.estimate().unwrap();
            (
                e.pose.distance(t),
                normalize_angle(e.pose.theta - t.theta).abs(),
            )
        })
        .collect()
}

#[test]
fn mcl_tracks_a_known_start_along_the_tour() {
    let truth = pf_support::tour(0.25);
    let odom = pf_support::odometry(&truth, None);
    for seed in [1, 2, 3] {
        let err = run(&LocalizerSpec::Mcl(mcl_spec(500)), &truth, &odom, seed);
        let worst = err
            .iter()
            .skip(2)
            .fold((0.0f64, 0.0f64), |a, e| (a.0.max(e.0), a.1.max(e.1)));
        println!(
            "seed {seed}: {} steps, worst error {:.3} m / {:.3} rad",
            err.len(),
            worst.0,
            worst.1
        );
        assert!(
            worst.0 < 0.3 && worst.1 < 0.2,
            "seed {seed}: worst {worst:?}"
        );
    }
}

/// One kidnap: tracked for 10 steps shuttling in the left room, then teleported into the lower
/// right room (5 to 7 m away, odometry does not see it) where it shuttles for 70 more steps.
/// Recovered when the last 5 estimates are within 0.5 m and 0.3 rad of the truth.
fn kidnap_recovered(spec: &LocalizerSpec, seed: u64) -> (bool, Option<usize>) {
    let mut truth = pf_support::shuttle((1.5, 2.5), (3.0, 4.0), 0.25, 10);
    let offset = 0.1 * (seed % 5) as f64;
    truth.extend(pf_support::shuttle(
        (5.5 + offset, 2.0),
        (8.5, 2.6 - offset),
        0.25,
        70,
    ));
    let odom = pf_support::odometry(&truth, Some(10));
    let err = run(spec, &truth, &odom, seed);
    let ok = |&(d, a): &(f64, f64)| d < 0.5 && a < 0.3;
    let recovered = err[err.len() - 5..].iter().all(ok);
    // First step after the kidnap from which the estimate stays correct to the end.
    let since = (10..err.len())
        .find(|&i| err[i..].iter().all(ok))
        .map(|i| i - 10);
    (recovered, since)
}

#[test]
fn plain_mcl_rarely_recovers_from_a_kidnap_while_amcl_usually_does() {
    // Seeds 1..=8, M = 2000 fixed for both, 30 beams, uniform injection with
    // recovery_alpha_fast = 0.1, recovery_alpha_slow = 0.001.
    // Measured when this test was written: MCL 0 of 8; AMCL 8 of 8, staying correct from
    // 21, 13, 15, 16, 19, 1, 12 and 15 steps after the kidnap (median 15).
    let seeds = 1..=8u64;
    let mcl: Vec<_> = seeds
        .clone()
        .map(|s| kidnap_recovered(&LocalizerSpec::Mcl(mcl_spec(2000)), s))
        .collect();
    let amcl: Vec<_> = seeds
        .map(|s| kidnap_recovered(&LocalizerSpec::Amcl(amcl_spec(2000)), s))
        .collect();
    let count = |v: &[(bool, Option<usize>)]| v.iter().filter(|r| r.0).count();
    println!(
        "kidnap recoveries over 8 seeds: MCL {} {:?}",
        count(&mcl),
        mcl
    );
    println!(
        "                                AMCL {} {:?}",
        count(&amcl),
        amcl
    );
    assert!(count(&mcl) <= 1, "plain MCL recovered {} of 8", count(&mcl));
    assert!(
        count(&amcl) >= 6,
        "AMCL recovered only {} of 8",
        count(&amcl)
    );
}

#[test]
fn rayon_updates_are_bit_identical_to_single_threaded() {
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let truth = pf_support::tour(0.25);
    let odom = pf_support::odometry(&truth, None);
    let particles = |parallel: bool, threads: usize| {
        let spec = LocalizerSpec::Amcl(AmclConfig {
            max_particles: 3000,
            min_particles: 200,
            parallel,
            update_min_d: 0.0,
            update_min_a: 0.0,
            chi_rej: Some(0.6),
            ..AmclConfig::default()
        });
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut loc = build(&spec, map.clone(), mount, 77).unwrap();
            loc.initialize(&Initialization::Global).unwrap();
            let mut last = None;
            for (t, o) in truth.iter().zip(&odom).take(12) {
                let scan = pf_support::synth_scan(&map, &mount, t, 180, 0.0, None);
                last = Some(loc.update(o, &scan, true).unwrap());
            }
            last.unwrap()
        })
    };
    let single = particles(false, 1);
    let par2 = particles(true, 2);
    let par1 = particles(true, 1);
    let bits = |d: &localizers::Diagnostics| {
        d.particles
            .as_ref()
            .unwrap()
            .iter()
            .map(|w| {
                (
                    w.pose.x.to_bits(),
                    w.pose.y.to_bits(),
                    w.pose.theta.to_bits(),
                    w.weight.to_bits(),
                )
            })
            .collect::<Vec<_>>()
    };
    assert!(single.particle_count > 0);
    assert_eq!(bits(&single), bits(&par2));
    assert_eq!(bits(&single), bits(&par1));
    assert_eq!(single.w_avg.map(f64::to_bits), par2.w_avg.map(f64::to_bits));
}

#[test]
fn spec_round_trips_and_refuses_unknown_fields() {
    let spec: LocalizerSpec =
        serde_json::from_str(r#"{"type": "amcl", "max_particles": 800, "alpha1": 0.1}"#).unwrap();
    match &spec {
        LocalizerSpec::Amcl(c) => {
            assert_eq!(c.max_particles, 800);
            assert_eq!(c.alpha1, 0.1);
            assert_eq!(c.recovery_alpha_fast, 0.1);
            assert_eq!(c.recovery_alpha_slow, 0.001);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(spec.kind(), "amcl");
    let back: LocalizerSpec = serde_json::from_str(&serde_json::to_string(&spec).unwrap()).unwrap();
    assert_eq!(back, spec);
    // `alpha5` is Nav2's (omni model); `alpha6` is nobody's.
    let err = serde_json::from_str::<LocalizerSpec>(r#"{"type": "mcl", "alpha6": 0.1}"#);
    assert!(err.unwrap_err().to_string().contains("alpha6"));
    // `mcl` has no recovery gains.
    assert!(
        serde_json::from_str::<LocalizerSpec>(r#"{"type": "mcl", "recovery_alpha_fast": 0.1}"#)
            .is_err()
    );
    let mcl: LocalizerSpec = serde_json::from_str(r#"{"type": "mcl"}"#).unwrap();
    assert_eq!(mcl, LocalizerSpec::Mcl(MclConfig::default()));
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    let map = Arc::new(pf_support::asymmetric_map(0.1));
    let mount = pf_support::mount();
    let name_of = |spec: LocalizerSpec| match build(&spec, map.clone(), mount, 1) {
        Err(LocalizerError::InvalidParameter { name, .. }) => name,
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("accepted a bad spec: {spec:?}"),
    };
    let amcl = AmclConfig::default;
    let mcl = MclConfig::default;
    assert_eq!(
        name_of(LocalizerSpec::Mcl(MclConfig {
            alpha2: -0.01,
            ..mcl()
        })),
        "alpha2"
    );
    assert_eq!(
        name_of(LocalizerSpec::Amcl(AmclConfig {
            alpha4: -1.0,
            ..amcl()
        })),
        "alpha4"
    );
    assert_eq!(
        name_of(LocalizerSpec::Mcl(MclConfig {
            z_rand: 0.5,
            ..mcl()
        })),
        "z_hit + z_short + z_max + z_rand"
    );
    assert_eq!(
        name_of(LocalizerSpec::Mcl(MclConfig {
            laser_model_type: localizers::LaserModelType::Beam,
            z_hit: 0.9,
            ..mcl()
        })),
        "z_hit + z_short + z_max + z_rand"
    );
    assert_eq!(
        name_of(LocalizerSpec::Mcl(MclConfig {
            max_particles: 0,
            ..mcl()
        })),
        "max_particles"
    );
    assert_eq!(
        name_of(LocalizerSpec::Amcl(AmclConfig {
            min_particles: 0,
            ..amcl()
        })),
        "min_particles"
    );
    assert_eq!(
        name_of(LocalizerSpec::Mcl(MclConfig {
            kappa: 0.5,
            ..mcl()
        })),
        "kappa"
    );
    assert_eq!(
        name_of(LocalizerSpec::Amcl(AmclConfig {
            recovery_alpha_slow: 0.2,
            recovery_alpha_fast: 0.1,
            ..amcl()
        })),
        "recovery_alpha_slow"
    );
    assert_eq!(
        name_of(LocalizerSpec::Amcl(AmclConfig {
            pf_z: 1.5,
            ..amcl()
        })),
        "pf_z"
    );
    assert_eq!(
        name_of(LocalizerSpec::Mcl(MclConfig {
            chi_rej: Some(0.0),
            ..mcl()
        })),
        "chi_rej"
    );
    // Nav2's ad-hoc aggregation does not need the weights to sum to 1 (it is not a density).
    assert!(
        build(
            &LocalizerSpec::Mcl(MclConfig {
                laser_model_type: localizers::LaserModelType::LikelihoodField,
                z_rand: 0.5,
                ..mcl()
            }),
            map.clone(),
            mount,
            1
        )
        .is_ok()
    );
    // A covariance that is not positive semi-definite is refused at initialization.
    let mut loc = build(&LocalizerSpec::Mcl(mcl()), map.clone(), mount, 1).unwrap();
    let e = loc
        .initialize(&Initialization::Tracking {
            mean: Pose2::new(5.0, 4.0, 0.0),
            covariance: [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        })
        .unwrap_err();
    assert!(matches!(e, LocalizerError::InvalidParameter { ref name, .. } if name == "covariance"));
}

fn plain_filter(
    config: localizers::FilterConfig,
) -> localizers::ParticleFilter<localizers::LikelihoodField, localizers::NoRecovery> {
    let map = pf_support::asymmetric_map(0.05);
    let free = Arc::new(localizers::FreeSpace::new(&map).unwrap());
    let lf = localizers::LikelihoodField::new(
        &map,
        pf_support::mount(),
        localizers::LikelihoodFieldParams::default(),
    )
    .unwrap();
    localizers::ParticleFilter::new("mcl", config, lf, localizers::NoRecovery, None, free, 3)
        .unwrap()
}

#[test]
fn selective_resampling_skips_when_the_weights_are_even() {
    let map = pf_support::asymmetric_map(0.05);
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = pf_support::synth_scan(&map, &pf_support::mount(), &truth, 180, 0.0, None);
    let still = localizers::OdometryControl::default();
    let mut pf = plain_filter(localizers::FilterConfig {
        max_particles: 200,
        resample_ess_ratio: Some(0.5),
        ..Default::default()
    });
    // Two clouds 0.005 rad apart: nearly even weights, ESS close to N: no resampling, so the
    // weights stay uneven and are carried to the next update.
    let near: Vec<Pose2> = (0..200)
        .map(|i| Pose2::new(truth.x, truth.y, truth.theta + 0.005 * (i % 2) as f64))
        .collect();
    pf.set_particles(near, vec![1.0; 200]).unwrap();
    let d = pf.step(&still, &scan, false).unwrap();
    assert!(d.ess.unwrap() > 100.0, "{:?}", d.ess);
    assert!(
        pf.weights()[0] != pf.weights()[1],
        "weights were reset: resampled"
    );
    // Three quarters of the set 2 m away: ESS about N/4 < N/2, so it resamples.
    let far: Vec<Pose2> = (0..200)
        .map(|i| {
            Pose2::new(
                truth.x - 2.0 * (i % 4 != 0) as u8 as f64,
                truth.y,
                truth.theta,
            )
        })
        .collect();
    pf.set_particles(far, vec![1.0; 200]).unwrap();
    let d = pf.step(&still, &scan, false).unwrap();
    assert!(d.ess.unwrap() < 100.0, "{:?}", d.ess);
    assert!(
        pf.weights().iter().all(|&w| w == 1.0 / 200.0),
        "not resampled"
    );
    assert!(pf.particles().iter().all(|p| (p.x - truth.x).abs() < 1e-9));
}

#[test]
fn tempering_flattens_the_weights() {
    let map = pf_support::asymmetric_map(0.05);
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = pf_support::synth_scan(&map, &pf_support::mount(), &truth, 180, 0.0, None);
    let still = localizers::OdometryControl::default();
    let mut rng = filter_rng(8);
    let cloud: Vec<Pose2> = (0..500)
        .map(|_| {
            Pose2::new(
                truth.x + 0.3 * (pf_support::uniform(&mut rng) - 0.5),
                truth.y + 0.3 * (pf_support::uniform(&mut rng) - 0.5),
                truth.theta + 0.2 * (pf_support::uniform(&mut rng) - 0.5),
            )
        })
        .collect();
    let ess = |kappa: f64| {
        let mut pf = plain_filter(localizers::FilterConfig {
            max_particles: 500,
            kappa,
            ..Default::default()
        });
        pf.set_particles(cloud.clone(), vec![1.0; 500]).unwrap();
        pf.step(&still, &scan, false).unwrap().ess.unwrap()
    };
    let (e1, e3, e10) = (ess(1.0), ess(3.0), ess(10.0));
    println!("ESS at kappa 1, 3, 10: {e1:.1} {e3:.1} {e10:.1}");
    assert!(e1 < e3 && e3 < e10, "{e1} {e3} {e10}");
}

const KAPPA: f64 = 10.0;

#[test]
fn global_localization_converges_on_the_asymmetric_map() {
    // MCL, 4000 particles uniform over free space, 30 beams, tempered with kappa = KAPPA:
    // converged within 0.3 m and 0.2 rad by the end of 40 steps of the tour, for each of 3
    // seeds. At kappa = 1 and 3, seed 3 commits on the very first update (ESS 1) to the pose
    // rotated by 180 degrees in the nearly point-symmetric left room and never leaves it: the
    // premature convergence the chapter warns about. At kappa = 10 it resolves by step 11.
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let truth = pf_support::tour(0.25);
    let odom = pf_support::odometry(&truth, None);
    for seed in [1u64, 2, 3] {
        let spec = LocalizerSpec::Mcl(MclConfig {
            kappa: KAPPA,
            ..mcl_spec(4000)
        });
        let mut loc = build(&spec, map.clone(), mount, seed).unwrap();
        loc.initialize(&Initialization::Global).unwrap();
        let mut scan_rng = filter_rng(seed);
        let mut last = None;
        for (t, o) in truth.iter().zip(&odom).take(40) {
            let scan = pf_support::synth_scan(&map, &mount, t, 180, 0.02, Some(&mut scan_rng));
            loc.update(o, &scan, false).unwrap();
            last = Some((*t, loc.estimate().unwrap()));
        }
        let (t, e) = last.unwrap();
        println!(
            "seed {seed}: error {:.3} m, mass {:.2}",
            e.pose.distance(&t),
            e.mass
        );
        assert!(e.pose.distance(&t) < 0.3, "seed {seed}: {e:?} vs {t:?}");
        assert!(normalize_angle(e.pose.theta - t.theta).abs() < 0.2);
        assert!(e.mass > 0.5);
    }
}

#[test]
fn corrections_wait_for_update_min_d_or_update_min_a() {
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let spec = LocalizerSpec::Mcl(MclConfig {
        max_particles: 300,
        update_min_d: 0.25,
        update_min_a: 0.2,
        ..MclConfig::default()
    });
    let mut loc = build(&spec, map.clone(), mount, 4).unwrap();
    let truth = Pose2::new(5.5, 4.0, 0.0);
    loc.initialize(&Initialization::Tracking {
        mean: truth,
        covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]],
    })
    .unwrap();
    let scan = pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None);
    let odom = |x: f64, th: f64| Pose2::new(x, 0.0, th);
    // The first update always corrects; then 0.1 m and 0.2 m (accumulated) are not enough,
    // 0.3 m is; then a 0.25 rad turn on the spot is.
    let corrected: Vec<bool> = [
        odom(0.0, 0.0),
        odom(0.1, 0.0),
        odom(0.2, 0.0),
        odom(0.3, 0.0),
        odom(0.3, 0.1),
        odom(0.3, 0.25),
    ]
    .iter()
    .map(|o| loc.update(o, &scan, false).unwrap().corrected)
    .collect();
    assert_eq!(corrected, vec![true, false, false, true, false, true]);
    assert_eq!(loc.memory_bytes().map(|b| b > 100_000), Some(true));
    let pairs = [
        Pose2::new(2.0, 2.0, 0.0),
        Pose2::new(10.0 - 2.0, 2.0, std::f64::consts::PI),
    ];
    loc.initialize_particles(&pairs).unwrap();
    let d = loc.update(&odom(0.0, 0.0), &scan, true).unwrap();
    assert_eq!(d.particle_count, 300, "resampled back to max_particles");
}

#[test]
fn range_test_rejects_beams_blocked_by_a_person_and_reports_them() {
    // Tracking at the truth with chi_rej = 0.6 (beam mixture z_hit 0.7, z_short 0.2, z_max
    // 0.05, z_rand 0.05). A person 0.6 m in front of the robot shortens the beams within
    // +-12 degrees of straight ahead; those beams (and only those) are rejected.
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.0);
    let spec = LocalizerSpec::Mcl(MclConfig {
        max_particles: 500,
        max_beams: 180,
        update_min_d: 0.0,
        update_min_a: 0.0,
        chi_rej: Some(0.6),
        z_hit: 0.7,
        z_short: 0.2,
        z_max: 0.05,
        z_rand: 0.05,
        ..MclConfig::default()
    });
    let mut loc = build(&spec, map.clone(), mount, 12).unwrap();
    let c = 0.05f64 * 0.05;
    loc.initialize(&Initialization::Tracking {
        mean: truth,
        covariance: [[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, 0.001]],
    })
    .unwrap();
    let clear = pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None);
    let d = loc.update(&Pose2::default(), &clear, false).unwrap();
    assert_eq!(
        d.rejected_beams, 0,
        "nothing unexpected in an unchanged world"
    );
    let mut blocked = clear.clone();
    let mut shortened = 0;
    for (i, r) in blocked.ranges.iter_mut().enumerate() {
        if blocked_bearing(clear.bearing(i)) {
            *r = 0.6;
            shortened += 1;
        }
    }
    let d = loc.update(&Pose2::default(), &blocked, false).unwrap();
    println!("shortened {shortened}, rejected {}", d.rejected_beams);
    assert_eq!(d.rejected_beams, shortened);
    let e = loc.estimate().unwrap();
    assert!(e.pose.distance(&truth) < 0.1, "{e:?}");
}

fn blocked_bearing(b: f64) -> bool {
    normalize_angle(b).abs() <= 12f64.to_radians()
}

#[test]
fn nav2_aggregation_tracks_coarser_and_recovers_less_than_the_product() {
    // Nav2's `likelihood_field` score 1 + sum pz^3 against the proper product
    // (`likelihood_field_prob`), same seeds, same everything else.
    // Measured when this test was written: tracking the tour with 500 particles (seed 1), mean
    // error 0.106 m (worst 0.265 m) for Nav2's score against 0.019 m for the product; on the 8
    // kidnaps of `plain_mcl_rarely_recovers...`, AMCL re-localized 0 of 8 times with Nav2's
    // score within the 70 steps and 8 of 8 with the product. The score is far flatter: a
    // particle explaining every beam scores about 1 + 30 * 0.15 = 5.5 against 1.0 for one
    // explaining none, so an injected particle at the truth barely outweighs a wrong cluster.
    let nav2 = localizers::LaserModelType::LikelihoodField;
    let truth = pf_support::tour(0.25);
    let odom = pf_support::odometry(&truth, None);
    let mean_err = |spec: LocalizerSpec| {
        let err = run(&spec, &truth, &odom, 1);
        let worst = err.iter().skip(2).fold(0.0f64, |a, e| a.max(e.0));
        (
            err.iter().map(|e| e.0).sum::<f64>() / err.len() as f64,
            worst,
        )
    };
    let (nav2_mean, nav2_worst) = mean_err(LocalizerSpec::Mcl(MclConfig {
        laser_model_type: nav2,
        ..mcl_spec(500)
    }));
    let (prob_mean, _) = mean_err(LocalizerSpec::Mcl(mcl_spec(500)));
    println!(
        "tracking mean error: nav2 {nav2_mean:.3} m (worst {nav2_worst:.3}), product {prob_mean:.3} m"
    );
    assert!(
        nav2_worst < 0.35,
        "Nav2's score still tracks: worst {nav2_worst}"
    );
    assert!(nav2_mean > 2.0 * prob_mean, "{nav2_mean} vs {prob_mean}");
    let recovered = |model| {
        (1..=8u64)
            .filter(|&s| {
                let spec = LocalizerSpec::Amcl(AmclConfig {
                    laser_model_type: model,
                    ..amcl_spec(2000)
                });
                kidnap_recovered(&spec, s).0
            })
            .count()
    };
    let (n, p) = (
        recovered(nav2),
        recovered(localizers::LaserModelType::LikelihoodFieldProb),
    );
    println!("AMCL kidnap recoveries over 8 seeds: nav2 {n}, product {p}");
    assert!(n + 4 <= p, "nav2 {n} vs product {p}");
}
