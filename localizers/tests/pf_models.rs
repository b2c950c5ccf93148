//! Sensor and motion models: hand-computed likelihood-field values on a tiny map, the beam
//! model's components, the SIMD kernel against the scalar path, and the odometry motion
//! model's sampling moments against its density.

mod pf_support;

use std::sync::Arc;

use localizers::sample_standard_normal;
use localizers::{
    Aggregation, BeamModel, BeamModelParams, LikelihoodField, LikelihoodFieldParams,
    OdometryMotionParams, SensorModel, log_motion_model_odometry, motion_model_odometry,
    sample_motion_model_odometry,
};
use localizers::{
    CellState, LaserScan, LocalizerError, OccupancyGrid, OdometryControl, Pose2, SensorMount,
    filter_rng, normalize_angle,
};
use localizers::{RangeVerdict, test_range_measurement};

/// 5 x 3 cells at 0.5 m with one obstacle in cell (4, 1), centre (2.25, 0.75).
fn tiny_map() -> OccupancyGrid {
    let mut cells = vec![CellState::Free; 15];
    cells[5 + 4] = CellState::Occupied;
    OccupancyGrid::new(5, 3, 0.5, 0.0, 0.0, cells).unwrap()
}

fn tiny_params(aggregation: Aggregation) -> LikelihoodFieldParams {
    LikelihoodFieldParams {
        z_hit: 0.8,
        z_rand: 0.2,
        sigma_hit: 0.5,
        laser_likelihood_max_dist: 2.0,
        laser_max_range: 10.0,
        max_beams: 10,
        aggregation,
        ..LikelihoodFieldParams::default()
    }
}

/// Four beams at 0, pi/2, pi, -pi/2 with ranges 1.0, 0.5, 3.0 and no return.
fn four_beam_scan() -> LaserScan {
    LaserScan {
        angle_min: 0.0,
        angle_increment: std::f64::consts::FRAC_PI_2,
        range_min: 0.05,
        range_max: 10.0,
        ranges: vec![1.0, 0.5, 3.0, f32::INFINITY],
    }
}

#[test]
fn likelihood_field_matches_hand_computed_product() {
    let lf = LikelihoodField::new(
        &tiny_map(),
        SensorMount::default(),
        tiny_params(Aggregation::Product),
    )
    .unwrap();
    let scan = lf.prepare(&four_beam_scan());
    assert_eq!(lf.used_beams(&scan), 3, "the max-range beam is skipped");
    // From (0.25, 0.75, 0): beam 0 ends at (1.25, 0.75), cell (2, 1), d = 1.0 m; beam 1 at
    // (0.25, 1.25), cell (0, 2), d = sqrt(4.25) clamped to 2.0; beam 2 at (-2.75, 0.75), off the
    // map, d = 2.0. ln(0.8 N(d; 0, 0.25) + 0.02) = -2.2406855532 and -3.9013734952.
    let ll = lf.log_likelihood(&scan, &Pose2::new(0.25, 0.75, 0.0));
    assert!((ll - (-10.043_432_543_678_621)).abs() < 1e-5, "{ll}");
    // Level: the per-beam geometric mean exp(ll / 3).
    let level = lf.level(ll, &scan);
    assert!((level - (-10.043_432_543_678_621f64 / 3.0).exp()).abs() < 1e-6);
    // Rotated base: at (1.25, 0.25, pi/2) beam 0 ends at (1.25, 1.25), cell (2, 2), whose
    // centre is sqrt(1 + 0.25) = 1.118 m from the obstacle... use a 0.5 m beam instead.
    let one = LaserScan {
        ranges: vec![0.5],
        ..four_beam_scan()
    };
    let s1 = lf.prepare(&one);
    let ll1 = lf.log_likelihood(&s1, &Pose2::new(1.25, 0.25, std::f64::consts::FRAC_PI_2));
    // End point (1.25, 0.75): cell (2, 1), d = 1.0.
    assert!((ll1 - (-2.240_685_553_208_886_7)).abs() < 1e-6, "{ll1}");
}

#[test]
fn likelihood_field_nav2_aggregation_is_one_plus_sum_of_cubes() {
    let lf = LikelihoodField::new(
        &tiny_map(),
        SensorMount::default(),
        tiny_params(Aggregation::Nav2Cubed),
    )
    .unwrap();
    let scan = lf.prepare(&four_beam_scan());
    let ll = lf.log_likelihood(&scan, &Pose2::new(0.25, 0.75, 0.0));
    // pz = 0.8 exp(-d^2 / 0.5) + 0.02 (Nav2's unnormalized Gaussian): 1 + sum pz^3 = 1.00212702.
    assert!(
        (ll.exp() - 1.002_127_016_289_292_1).abs() < 1e-7,
        "{}",
        ll.exp()
    );
    // Its level is the score itself.
    assert!((lf.level(ll, &scan) - ll.exp()).abs() < 1e-12);
}

#[test]
fn mount_offset_and_inversion_are_applied() {
    // Sensor 0.5 m ahead of the base, inverted: sensor bearing +pi/2 points at -pi/2 in the base.
    let mount = SensorMount {
        pose: Pose2::new(0.5, 0.0, 0.0),
        inverted: true,
    };
    let lf = LikelihoodField::new(&tiny_map(), mount, tiny_params(Aggregation::Product)).unwrap();
    let scan = LaserScan {
        angle_min: std::f64::consts::FRAC_PI_2,
        angle_increment: 0.1,
        range_min: 0.05,
        range_max: 10.0,
        ranges: vec![0.5],
    };
    let s = lf.prepare(&scan);
    // Base at (0.75, 1.25, 0): sensor at (1.25, 1.25), beam points to -y, ends at (1.25, 0.75).
    let ll = lf.log_likelihood(&s, &Pose2::new(0.75, 1.25, 0.0));
    assert!((ll - (-2.240_685_553_208_886_7)).abs() < 1e-6, "{ll}");
}

#[test]
fn simd_batch_is_bit_identical_to_scalar() {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let mut lf = LikelihoodField::new(&map, mount, LikelihoodFieldParams::default()).unwrap();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = lf.prepare(&pf_support::synth_scan(
        &map, &mount, &truth, 360, 0.0, None,
    ));
    let mut rng = filter_rng(3);
    // 1003 poses (not a multiple of 8), some far off the map to exercise the clamps.
    let poses: Vec<Pose2> = (0..1003)
        .map(|_| {
            Pose2::new(
                pf_support::uniform(&mut rng) * 30.0 - 10.0,
                pf_support::uniform(&mut rng) * 25.0 - 9.0,
                normalize_angle(pf_support::uniform(&mut rng) * 7.0),
            )
        })
        .collect();
    let mut fast = vec![0.0; poses.len()];
    lf.log_likelihood_batch(&scan, &poses, &mut fast);
    lf.set_simd(false);
    let mut slow = vec![0.0; poses.len()];
    lf.log_likelihood_batch(&scan, &poses, &mut slow);
    for (i, p) in poses.iter().enumerate() {
        let one = lf.log_likelihood(&scan, p);
        assert_eq!(fast[i].to_bits(), slow[i].to_bits(), "pose {i}");
        assert_eq!(fast[i].to_bits(), one.to_bits(), "pose {i}");
    }
    // And the truth scores best among a few perturbations.
    let best = lf.log_likelihood(&scan, &truth);
    for d in [0.1, -0.1] {
        assert!(best > lf.log_likelihood(&scan, &Pose2::new(truth.x + d, truth.y, truth.theta)));
        assert!(best > lf.log_likelihood(&scan, &Pose2::new(truth.x, truth.y, truth.theta + d)));
    }
}

#[test]
fn beam_model_components_match_table_6_1() {
    let map = Arc::new(tiny_map());
    let bm = BeamModel::new(map, SensorMount::default(), BeamModelParams::default()).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * b.abs().max(1e-12);
    // Values computed with the exact erfc (the model's erfc is accurate to 1.2e-7).
    let t = bm.terms(2.0, 3.0, 10.0);
    assert!(close(t.hit, 3.716_798_786_835_751e-6) && close(t.short, 0.015_794_527_594_329_05));
    assert!(t.max == 0.0 && close(t.rand, 0.04));
    let t = bm.terms(2.9, 3.0, 10.0);
    assert!(close(t.hit, 0.880_163_316_910_748_6) && close(t.short, 0.014_435_111_325_084_274));
    let t = bm.terms(10.0, 3.0, 10.0);
    assert!(t.max == 0.05 && t.short == 0.0 && t.rand == 0.0);
    // Truncation normalizer near the sensor: only 69% of the Gaussian lies in [0, z_max].
    let t = bm.terms(0.15, 0.1, 10.0);
    assert!(close(t.hit, 1.398_008_346_289_749_7) && t.short == 0.0);
}

#[test]
fn range_test_rejects_a_person_and_never_a_long_reading() {
    // A corridor 10 m long: from (1, 0.75) facing +x the wall's face is 3.5 m ahead.
    let mut cells = vec![CellState::Free; 20 * 3];
    for iy in 0..3 {
        cells[iy * 20 + 9] = CellState::Occupied;
    }
    let map = Arc::new(OccupancyGrid::new(20, 3, 0.5, 0.0, 0.0, cells).unwrap());
    let params = BeamModelParams {
        z_hit: 0.7,
        z_short: 0.2,
        z_max: 0.05,
        z_rand: 0.05,
        ..BeamModelParams::default()
    };
    let bm = BeamModel::new(map, SensorMount::default(), params).unwrap();
    let sample = vec![Pose2::new(1.0, 0.75, 0.0); 48];
    let scan = |r: f32| {
        bm.prepare(&LaserScan {
            angle_min: 0.0,
            angle_increment: 0.1,
            range_min: 0.05,
            range_max: 10.0,
            ranges: vec![r],
        })
    };
    // A person at 1.0 m in front of a wall at 3.5 m: p(short | z) = 0.061280 / 0.066280.
    match test_range_measurement(&scan(1.0), 0, &sample, &bm, 0.6) {
        RangeVerdict::Reject { p_short } => {
            assert!(
                (p_short - 0.924_562_595_242_692_4).abs() < 1e-6,
                "{p_short}"
            )
        }
        v => panic!("expected a rejection, got {v:?}"),
    }
    // The same reading at a stricter threshold is kept.
    assert_eq!(
        test_range_measurement(&scan(1.0), 0, &sample, &bm, 0.95),
        RangeVerdict::Accept
    );
    // The expected reading is accepted (p(short | z) = 0.0477 / 1.45 = 0.033 < 0.1) ...
    assert_eq!(
        test_range_measurement(&scan(3.5), 0, &sample, &bm, 0.1),
        RangeVerdict::Accept
    );
    // ... and a longer-than-expected reading and no return are accepted at any threshold.
    for r in [3.6, 6.0, f32::INFINITY] {
        assert_eq!(
            test_range_measurement(&scan(r), 0, &sample, &bm, 1e-12),
            RangeVerdict::Accept,
            "range {r}"
        );
    }
}

#[test]
fn motion_model_samples_have_the_density_moments() {
    // 100 000 samples of one control; recover (rot1, trans, rot2) of each sample and compare
    // their mean and variance with the density's (zero mean, variances from alpha1..4).
    let p = OdometryMotionParams {
        alpha1: 0.1,
        alpha2: 0.05,
        alpha3: 0.02,
        alpha4: 0.02,
    };
    // trans_hat stays positive (6 sigma), so the recovered rot1 never flips by pi.
    let u = OdometryControl {
        rot1: 0.4,
        trans: 1.0,
        rot2: -0.3,
    };
    let x0 = Pose2::new(1.0, -2.0, 2.5);
    let var = p.variances(&u);
    // Hand check of the variances: rot1 0.1*0.16 + 0.05*1 = 0.066; trans 0.02*1 +
    // 0.02*(0.16 + 0.09) = 0.025; rot2 0.1*0.09 + 0.05*1 = 0.059.
    assert!((var[0] - 0.066).abs() < 1e-15 && (var[1] - 0.025).abs() < 1e-15);
    assert!((var[2] - 0.059).abs() < 1e-15);
    let n = 100_000;
    let mut rng = filter_rng(11);
    let mut sums = [[0.0f64; 2]; 3];
    let mut inside = 0usize;
    for _ in 0..n {
        let x = sample_motion_model_odometry(&u, &x0, &p, &mut rng);
        let hat = OdometryControl::between(&x0, &x);
        let d = [
            normalize_angle(u.rot1 - hat.rot1),
            u.trans - hat.trans,
            normalize_angle(u.rot2 - hat.rot2),
        ];
        for k in 0..3 {
            sums[k][0] += d[k];
            sums[k][1] += d[k] * d[k];
        }
        if (0..3).all(|k| d[k].abs() < var[k].sqrt()) {
            inside += 1;
        }
    }
    for k in 0..3 {
        let mean = sums[k][0] / n as f64;
        let v = sums[k][1] / n as f64 - mean * mean;
        // Standard errors: mean sqrt(v/n) < 0.0009; variance v*sqrt(2/n) < 0.0003.
        assert!(mean.abs() < 0.004, "component {k}: mean {mean}");
        assert!(
            (v - var[k]).abs() < 0.03 * var[k],
            "component {k}: var {v} vs {}",
            var[k]
        );
    }
    // Mass of the +-1 sigma box: 0.682689^3 = 0.31817; binomial s.e. 0.0015.
    let frac = inside as f64 / n as f64;
    assert!((frac - 0.318_17).abs() < 0.007, "{frac}");
    // The density at the noise-free prediction is the product of the three normal peaks.
    let mean_pose = u.apply(&x0);
    let peak = motion_model_odometry(&mean_pose, &u, &x0, &p);
    let expect = (0..3)
        .map(|k| 1.0 / (2.0 * std::f64::consts::PI * var[k]).sqrt())
        .product::<f64>();
    assert!((peak - expect).abs() < 1e-9 * expect, "{peak} vs {expect}");
    // One sigma off in translation costs exactly exp(-1/2).
    let off = Pose2::new(
        x0.x + (u.trans + var[1].sqrt()) * (x0.theta + u.rot1).cos(),
        x0.y + (u.trans + var[1].sqrt()) * (x0.theta + u.rot1).sin(),
        mean_pose.theta,
    );
    let l = log_motion_model_odometry(&off, &u, &x0, &p) - peak.ln();
    assert!((l + 0.5).abs() < 1e-9, "{l}");
    let _ = sample_standard_normal; // the sampler the model uses, tested in `normal`
}

#[test]
fn bad_model_parameters_are_refused_by_name() {
    let name = |e: LocalizerError| match e {
        LocalizerError::InvalidParameter { name, .. } => name,
        other => panic!("unexpected {other:?}"),
    };
    let map = Arc::new(tiny_map());
    let bad_sum = BeamModelParams {
        z_rand: 0.5,
        ..BeamModelParams::default()
    };
    let e = BeamModel::new(map.clone(), SensorMount::default(), bad_sum).unwrap_err();
    assert_eq!(name(e), "z_hit + z_short + z_max + z_rand");
    let neg = OdometryMotionParams {
        alpha3: -0.1,
        ..OdometryMotionParams::default()
    };
    assert_eq!(name(neg.validate().unwrap_err()), "alpha3");
    let sigma = LikelihoodFieldParams {
        sigma_hit: 0.0,
        ..LikelihoodFieldParams::default()
    };
    let e = LikelihoodField::new(&map, SensorMount::default(), sigma).unwrap_err();
    assert_eq!(name(e), "sigma_hit");
}
