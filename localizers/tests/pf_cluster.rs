//! The estimate: the dominant cluster's mean, covariance and mass, never the mean of a
//! multimodal set.

use localizers::Pose2;
use localizers::{ClusterParams, dominant_cluster};

#[test]
fn picks_the_heavier_mode_and_reports_its_mass() {
    // 60% of the weight around (1, 1, 0.2), 40% around (6, 4, -1.0): the global mean (3, 2.2)
    // is in neither mode; the estimate is the first mode with mass 0.6.
    let mut poses = Vec::new();
    let mut weights = Vec::new();
    for i in 0..30 {
        let d = (i as f64 - 14.5) * 0.01;
        poses.push(Pose2::new(1.0 + d, 1.0 - d, 0.2 + d));
        weights.push(0.02);
        poses.push(Pose2::new(6.0 + d, 4.0, -1.0));
        weights.push(0.4 / 30.0);
    }
    let e = dominant_cluster(&poses, &weights, &ClusterParams::default()).unwrap();
    assert!((e.mass - 0.6).abs() < 1e-12, "{}", e.mass);
    assert!((e.pose.x - 1.0).abs() < 1e-12 && (e.pose.y - 1.0).abs() < 1e-12);
    assert!((e.pose.theta - 0.2).abs() < 1e-12);
    // Covariance of d ~ uniform on 30 points 0.01 apart: var = (30^2 - 1) / 12 * 1e-4.
    let var = (900.0 - 1.0) / 12.0 * 1e-4;
    assert!((e.covariance[0][0] - var).abs() < 1e-12);
    assert!(
        (e.covariance[0][1] + var).abs() < 1e-12,
        "x and y are anti-correlated"
    );
    assert!((e.covariance[2][2] - var).abs() < 1e-12);
}

#[test]
fn a_mode_across_plus_minus_pi_is_one_cluster_with_a_circular_mean() {
    let poses: Vec<Pose2> = (0..20)
        .map(|i| {
            let t = std::f64::consts::PI - 0.05 + 0.1 * (i % 2) as f64;
            Pose2::new(2.0, 2.0, localizers::normalize_angle(t))
        })
        .collect();
    let weights = vec![0.05; 20];
    let e = dominant_cluster(&poses, &weights, &ClusterParams::default()).unwrap();
    assert!((e.mass - 1.0).abs() < 1e-12);
    assert!(
        localizers::normalize_angle(e.pose.theta - std::f64::consts::PI).abs() < 1e-9,
        "{}",
        e.pose.theta
    );
    assert!((e.covariance[2][2] - 0.0025).abs() < 1e-9);
}

#[test]
fn touching_bins_join_and_separate_ones_do_not() {
    // A chain of particles 0.4 m apart along x (bins of 0.5 m touch) is one cluster, even
    // though its two halves are 2 m apart; a particle 1.5 m beyond the chain is separate.
    let mut poses: Vec<Pose2> = (0..6)
        .map(|i| Pose2::new(0.1 + 0.4 * i as f64, 0.2, 0.0))
        .collect();
    poses.push(Pose2::new(4.0, 0.2, 0.0));
    let weights = vec![1.0; 7];
    let e = dominant_cluster(&poses, &weights, &ClusterParams::default()).unwrap();
    assert!((e.mass - 6.0 / 7.0).abs() < 1e-12);
    assert!((e.pose.x - 1.1).abs() < 1e-12);
    assert!(dominant_cluster(&[], &[], &ClusterParams::default()).is_none());
}
