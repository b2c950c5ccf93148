//! Mixture-MCL's stream weights: normalised per stream, shares (1 - phi, phi), and the
//! importance ratio target / proposal for the sensor stream.

use localizers::filter_rng;
use localizers::{Bandwidth, PoseKde, log_sum_exp, mix_streams, sensor_log_weight};
use localizers::{Pose2, normalize_angle};
use rand::RngExt;

fn total(v: &[f64]) -> f64 {
    v.iter().map(|x| x.exp()).sum()
}

#[test]
fn a_proposal_equal_to_the_prior_gets_equal_weights() {
    // The prior bel(x) is a KDE of 300 particles; 40 sensor-stream poses are "proposed from the
    // prior" (so ln g = ln bel) under an uninformative scan (flat likelihood): target / proposal
    // is constant, so every sensor-stream particle must get exactly phi / 40.
    let mut rng = filter_rng(1);
    let prior: Vec<Pose2> = (0..300)
        .map(|_| {
            Pose2::new(
                rng.random_range(0.0..2.0),
                rng.random_range(0.0..1.0),
                rng.random_range(-1.0..1.0),
            )
        })
        .collect();
    let kde = PoseKde::new(
        &prior,
        &[1.0; 300],
        Bandwidth {
            x: 0.2,
            y: 0.2,
            theta: 0.2,
        },
        3.0,
    )
    .unwrap();
    let proposed: Vec<Pose2> = prior.iter().step_by(7).take(40).copied().collect();
    let log_prior: Vec<f64> = proposed.iter().map(|p| kde.density(p).ln()).collect();
    assert!(log_prior.iter().all(|v| v.is_finite()));
    let flat_log_likelihood = -3.7;
    let mut sensor: Vec<f64> = log_prior
        .iter()
        .map(|&lp| sensor_log_weight(lp, flat_log_likelihood, lp))
        .collect();
    let mut motion = vec![-5.0, -6.0, -7.5];
    let phi = 0.05;
    mix_streams(&mut motion, &mut sensor, phi).unwrap();
    for w in &sensor {
        assert!((w.exp() - phi / 40.0).abs() < 1e-15, "{}", w.exp());
    }
}

#[test]
fn with_the_prior_as_proposal_each_pose_weighs_the_same_in_either_stream() {
    // The same eight poses in both streams, proposal = prior: the sensor stream's ratio
    // prior * likelihood / proposal is the likelihood, the motion stream's weight is the
    // likelihood, so with phi = n_sensor / N every particle ends with plain MCL's weight.
    let log_lik = [-2.0, -0.5, -9.0, -1.25, -3.0, -0.1, -4.0, -2.5];
    let log_prior = [0.3, -1.0, 2.0, 0.0, -0.7, 1.1, -2.2, 0.4];
    let mut motion = log_lik.to_vec();
    let mut sensor: Vec<f64> = log_lik
        .iter()
        .zip(&log_prior)
        .map(|(&l, &p)| sensor_log_weight(p, l, p))
        .collect();
    mix_streams(&mut motion, &mut sensor, 0.5).unwrap();
    let z = log_sum_exp(&log_lik);
    for i in 0..8 {
        let plain = 0.5 * (log_lik[i] - z).exp();
        assert!((motion[i].exp() - plain).abs() < 1e-15);
        assert!((sensor[i].exp() - plain).abs() < 1e-15);
    }
}

#[test]
fn the_ideal_sensor_proposal_is_weighted_by_the_prior_alone() {
    // g = eta p(z | x): the likelihood cancels and the weight ratio of two sensor poses is the
    // ratio of the predicted belief at them.
    let h = Bandwidth {
        x: 0.1,
        y: 0.1,
        theta: 0.1,
    };
    let kde = PoseKde::new(&[Pose2::new(1.0, 1.0, 0.0)], &[1.0], h, 3.0).unwrap();
    let at = [Pose2::new(1.0, 1.0, 0.0), Pose2::new(1.1, 1.0, 0.0)];
    let lik = [-10.0, -2.0];
    let eta = 4.2f64.ln();
    let mut sensor: Vec<f64> = at
        .iter()
        .zip(lik)
        .map(|(p, l)| sensor_log_weight(kde.density(p).ln(), l, l - eta))
        .collect();
    let mut motion = vec![0.0];
    mix_streams(&mut motion, &mut sensor, 0.2).unwrap();
    // Kernel ratio at one bandwidth along x: exp(-1/2).
    let ratio = (sensor[1] - sensor[0]).exp();
    assert!((ratio - (-0.5f64).exp()).abs() < 1e-12, "{ratio}");
    assert!((total(&sensor) - 0.2).abs() < 1e-15);
}

#[test]
fn stream_shares_are_exact_even_when_raw_weights_underflow() {
    let mut rng = filter_rng(3);
    for phi in [0.0, 0.01, 0.05, 0.5, 0.9] {
        let mut motion: Vec<f64> = (0..1000)
            .map(|_| rng.random_range(-20000.0..-19000.0))
            .collect();
        let mut sensor: Vec<f64> = (0..50).map(|_| rng.random_range(-900.0..-800.0)).collect();
        mix_streams(&mut motion, &mut sensor, phi).unwrap();
        // Log-weights near -2e4 carry an ulp of 4e-12, hence the tolerance.
        assert!((total(&motion) - (1.0 - phi)).abs() < 1e-10, "phi {phi}");
        assert!((total(&sensor) - phi).abs() < 1e-10, "phi {phi}");
    }
    // An empty sensor stream leaves the whole mass to the motion stream.
    let mut motion = vec![-1.0, -2.0];
    mix_streams(&mut motion, &mut [], 0.3).unwrap();
    assert!((total(&motion) - 1.0).abs() < 1e-15);
}

#[test]
fn impossible_mixtures_are_refused() {
    let e = |m: &mut [f64], s: &mut [f64], phi| mix_streams(m, s, phi).unwrap_err().to_string();
    assert!(e(&mut [0.0], &mut [0.0], 1.0).contains("phi"));
    assert!(e(&mut [0.0], &mut [0.0], -0.1).contains("phi"));
    assert!(e(&mut [f64::NAN], &mut [0.0], 0.1).contains("NaN"));
    assert!(e(&mut [f64::NEG_INFINITY], &mut [0.0], 0.1).contains("motion stream"));
    assert!(e(&mut [0.0], &mut [f64::NEG_INFINITY], 0.1).contains("sensor-stream"));
    assert!(normalize_angle(0.0) == 0.0);
}
