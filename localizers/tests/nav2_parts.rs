//! Nav2 AMCL's behaviours as parts of the one particle filter: beam skipping, the range
//! limits, `resample_interval`, `pf_z` as a raw z-value, and the spec's refusals.

mod pf_support;

use std::sync::Arc;

use localizers::{
    Aggregation, BeamSkipOutcome, BeamSkipParams, LikelihoodField, LikelihoodFieldParams,
    PreparedScan, RangeLimits, SensorModel, nav2_converged,
};
use localizers::{
    AmclConfig, CellState, DistanceField, LaserModelType, LaserScan, LocalizerError, LocalizerSpec,
    MixtureMclConfig, Nav2AmclConfig, OccupancyGrid, OdometryControl, Pose2, RobotModelType,
    SensorMount, build,
};
use localizers::{FilterConfig, FreeSpace, KldParams, NoRecovery, ParticleFilter, PfZKind};

/// A 4 m x 4 m room at 0.1 m: the outer ring of cells occupied (centres at 0.05 and 3.95).
fn room() -> OccupancyGrid {
    let n = 40;
    let mut cells = vec![CellState::Free; n * n];
    for i in 0..n {
        for j in 0..n {
            if i == 0 || j == 0 || i == n - 1 || j == n - 1 {
                cells[j * n + i] = CellState::Occupied;
            }
        }
    }
    OccupancyGrid::new(n, n, 0.1, 0.0, 0.0, cells).unwrap()
}

/// Four beams (0, pi/2, pi, -pi/2 from a sensor at the base origin) of a robot at (2, 2, 0):
/// beam 0 hits a person 1.0 m ahead (explained by no particle); beams 1 and 2 hit the walls;
/// beam 3 reads 1.15 m, which only a particle at y = 1.2 explains.
fn person_scan() -> LaserScan {
    LaserScan {
        angle_min: 0.0,
        angle_increment: std::f64::consts::FRAC_PI_2,
        range_min: 0.05,
        range_max: 12.0,
        ranges: vec![1.0, 1.95, 1.95, 1.15],
    }
}

/// `at_truth` particles at (2, 2, 0) and the rest at (2, 1.2, 0).
fn particles(at_truth: usize, total: usize) -> Vec<Pose2> {
    (0..total)
        .map(|i| {
            if i < at_truth {
                Pose2::new(2.0, 2.0, 0.0)
            } else {
                Pose2::new(2.0, 1.2, 0.0)
            }
        })
        .collect()
}

#[test]
fn beam_skip_drops_exactly_the_beams_most_particles_cannot_explain() {
    let map = room();
    let field = DistanceField::new(&map, 2.0);
    let scan = PreparedScan::new(&person_scan(), &SensorMount::default(), 10);
    let bs = BeamSkipParams::default();
    // 7 of 10 at the truth: beam 0 is explained by none, beam 3 by exactly 3 of 10 (a share
    // of 0.3, not above the threshold 0.3): both skipped; beams 1 (7 of 10) and 2 (all) kept.
    assert_eq!(
        bs.decide(&scan, &particles(7, 10), &field, true),
        BeamSkipOutcome::Skip {
            mask: vec![true, false, false, true]
        }
    );
    // 6 of 10 at the truth: beam 3 is explained by 4 of 10 (0.4 > 0.3) and kept.
    assert_eq!(
        bs.decide(&scan, &particles(6, 10), &field, true),
        BeamSkipOutcome::Skip {
            mask: vec![true, false, false, false]
        }
    );
    // Not converged: nothing is tested.
    assert_eq!(
        bs.decide(&scan, &particles(7, 10), &field, false),
        BeamSkipOutcome::NotConverged
    );
}

#[test]
fn beam_skip_falls_back_to_every_beam_at_the_error_threshold() {
    let map = room();
    let field = DistanceField::new(&map, 2.0);
    let scan = PreparedScan::new(&person_scan(), &SensorMount::default(), 10);
    // 2 of 4 beams would be skipped: at an error threshold of 0.5 that is "too many".
    let bs = BeamSkipParams {
        beam_skip_error_threshold: 0.5,
        ..BeamSkipParams::default()
    };
    assert_eq!(
        bs.decide(&scan, &particles(7, 10), &field, true),
        BeamSkipOutcome::Fallback { would_skip: 2 }
    );
    // Just above 0.5: 2 < 4 * 0.51, so the beams are skipped again.
    let bs = BeamSkipParams {
        beam_skip_error_threshold: 0.51,
        ..BeamSkipParams::default()
    };
    assert!(matches!(
        bs.decide(&scan, &particles(7, 10), &field, true),
        BeamSkipOutcome::Skip { .. }
    ));
}

#[test]
fn the_likelihood_field_weighs_only_the_beams_left_after_skipping() {
    let map = room();
    let params = LikelihoodFieldParams {
        beam_skip: Some(BeamSkipParams::default()),
        ..LikelihoodFieldParams::default()
    };
    let lf = LikelihoodField::new(&map, SensorMount::default(), params).unwrap();
    let mut scan = lf.prepare(&person_scan());
    assert_eq!(scan.endpoint_count(), 4);
    let poses = particles(7, 10);
    assert_eq!(lf.skip_beams(&mut scan, &poses, false), 0);
    assert_eq!(lf.skip_beams(&mut scan, &poses, true), 2);
    assert_eq!(scan.endpoint_count(), 2);
    // The skipped scan scores exactly like a scan of the two kept beams.
    let two = LaserScan {
        ranges: vec![f32::NAN, 1.95, 1.95, f32::NAN],
        ..person_scan()
    };
    let p = Pose2::new(2.0, 2.0, 0.0);
    assert_eq!(
        lf.log_likelihood(&scan, &p),
        lf.log_likelihood(&lf.prepare(&two), &p)
    );
}

#[test]
fn nav2_convergence_is_half_a_metre_around_the_mean_in_x_and_y() {
    let at = |y: f64| Pose2::new(2.0, y, 1.0);
    // Mean y 1.88: every particle within 0.28 m of it.
    let mut set: Vec<Pose2> = (0..10).map(|i| at(if i < 7 { 2.0 } else { 1.6 })).collect();
    assert!(nav2_converged(&set));
    // One moved to y = 1.0: mean 1.82, and it is 0.82 m away.
    set[9] = at(1.0);
    assert!(!nav2_converged(&set));
    // The heading is not read.
    let turned: Vec<Pose2> = (0..10)
        .map(|i| Pose2::new(2.0, 2.0, i as f64 * 0.6))
        .collect();
    assert!(nav2_converged(&turned));
    assert!(!nav2_converged(&[]));
}

#[test]
fn laser_max_range_is_the_scans_own_when_not_positive_and_never_above_it() {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None);
    let lf = |laser_max_range: f64| {
        LikelihoodField::new(
            &map,
            mount,
            LikelihoodFieldParams {
                laser_max_range,
                aggregation: Aggregation::Nav2Cubed,
                ..LikelihoodFieldParams::default()
            },
        )
        .unwrap()
    };
    let score = |m: &LikelihoodField, p: &Pose2| m.log_likelihood(&m.prepare(&scan), p);
    let p = Pose2::new(5.4, 4.1, 0.25);
    // The scan's range_max is 12 m: -1 and 100 both mean 12 (Nav2's rule), bit for bit.
    let twelve = score(&lf(12.0), &p);
    assert_eq!(score(&lf(-1.0), &p), twelve);
    assert_eq!(score(&lf(100.0), &p), twelve);
    // 3 m: longer readings become max-range readings and are not scored.
    let short = lf(3.0);
    let prepared = short.prepare(&scan);
    let under = prepared
        .beams
        .iter()
        .filter(|b| (scan.ranges[b.index] as f64) < 3.0)
        .count();
    assert!(under > 0 && under < prepared.beams.len(), "{under}");
    assert_eq!(prepared.endpoint_count(), under);
    assert_eq!(prepared.range_max, 3.0);
}

#[test]
fn laser_min_range_drops_readings_at_or_below_it() {
    let scan = LaserScan {
        angle_min: 0.0,
        angle_increment: 0.5,
        range_min: 0.05,
        range_max: 12.0,
        ranges: vec![0.3, 0.5, 0.7, 5.0],
    };
    let limits = RangeLimits {
        laser_min_range: 0.5,
        laser_max_range: -1.0,
    };
    let p = PreparedScan::with_limits(&scan, &SensorMount::default(), 10, limits);
    assert_eq!(p.endpoint_count(), 2);
    assert_eq!(p.range_min, 0.5);
    assert_eq!(
        PreparedScan::new(&scan, &SensorMount::default(), 10).endpoint_count(),
        4
    );
}

fn uniform(w: &[f64]) -> bool {
    w.iter().all(|&x| x == w[0])
}

#[test]
fn resample_interval_resamples_every_nth_correction_only() {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = pf_support::synth_scan(&map, &mount, &truth, 90, 0.0, None);
    for (interval, expected) in [
        (1, [true, true, true, true, true, true]),
        (3, [false, false, true, false, false, true]),
    ] {
        let lf = LikelihoodField::new(&map, mount, LikelihoodFieldParams::default()).unwrap();
        let config = FilterConfig {
            max_particles: 200,
            resample_interval: interval,
            parallel: false,
            ..FilterConfig::default()
        };
        let mut pf =
            ParticleFilter::new("mcl", config, lf, NoRecovery, None, free.clone(), 5).unwrap();
        let c = 0.2 * 0.2;
        pf.initialize_tracking(&truth, &[[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, 0.01]])
            .unwrap();
        let got: Vec<bool> = (0..6)
            .map(|_| {
                pf.step(&OdometryControl::default(), &scan, false).unwrap();
                uniform(pf.weights())
            })
            .collect();
        assert_eq!(got, expected, "resample_interval {interval}");
    }
}

#[test]
fn pf_z_as_a_z_value_is_used_as_is() {
    let prob = KldParams::default();
    let raw = KldParams {
        pf_z_kind: PfZKind::ZValue,
        ..KldParams::default()
    };
    assert!((prob.z_quantile() - 2.326_347_874).abs() < 1e-8);
    assert_eq!(raw.z_quantile(), 0.99);
    // A z-value need not be a probability; a probability must be one.
    let big = KldParams { pf_z: 3.0, ..raw };
    assert!(big.validate().is_ok());
    assert!(KldParams { pf_z: 3.0, ..prob }.validate().is_err());
}

fn name(e: LocalizerError) -> String {
    match e {
        LocalizerError::InvalidParameter { name, .. } => name,
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_spec_builds_nav2_amcl_and_refuses_what_nav2_does_not_do() {
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let b = |s: LocalizerSpec| build(&s, map.clone(), mount, 1);
    let nav2 = b(LocalizerSpec::Nav2Amcl(Nav2AmclConfig::default())).unwrap();
    assert_eq!(nav2.name(), "nav2_amcl");
    // Beam skipping exists only in likelihood_field_prob, as in Nav2.
    let e = b(LocalizerSpec::Amcl(AmclConfig {
        do_beamskip: true,
        laser_model_type: LaserModelType::LikelihoodField,
        ..AmclConfig::default()
    }))
    .err()
    .unwrap();
    assert_eq!(name(e), "do_beamskip");
    assert!(
        b(LocalizerSpec::Amcl(AmclConfig {
            do_beamskip: true,
            ..AmclConfig::default()
        }))
        .is_ok()
    );
    let e = b(LocalizerSpec::MixtureMcl(MixtureMclConfig {
        robot_model_type: RobotModelType::Omni,
        ..MixtureMclConfig::default()
    }))
    .err()
    .unwrap();
    assert_eq!(name(e), "robot_model_type");
    let e = b(LocalizerSpec::Nav2Amcl(Nav2AmclConfig {
        resample_interval: 0,
        ..Nav2AmclConfig::default()
    }))
    .err()
    .unwrap();
    assert_eq!(name(e), "resample_interval");
}
