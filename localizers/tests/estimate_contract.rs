//! The estimate contract: after every update, a localizer's estimate is the robot's pose at
//! that update's odometry pose, even on the scans where the update gate (`update_min_d` /
//! `update_min_a`) skips the correction: the last correction carried by the odometry since.
//!
//! Guards a lag the scores once measured instead of the filters: the particle filters returned
//! the pose of their last correction until the next one, so on a drive at 0.05 m per scan
//! their error grew by up to `update_min_d` (0.25 m) between corrections, and every particle
//! filter showed the same tracking RMSE (that of the lag). With exact odometry the carried
//! estimate keeps the correction's error: it can only change through the correction's own
//! heading error, by at most (distance since the correction) x sin(heading error).

mod pf_support;

use std::sync::Arc;

use localizers::{GridConfig, Initialization, LocalizerSpec, MclConfig, Pose2, build};
use pf_support::{asymmetric_map, mount, synth_scan};

/// A straight drive east through the left room, 0.05 m per scan, with odometry reported in an
/// odom frame rotated and shifted from the map (the contract must not depend on it).
fn drive() -> (Vec<Pose2>, Vec<Pose2>) {
    let truth: Vec<Pose2> = (0..45)
        .map(|i| Pose2::new(1.0 + 0.05 * i as f64, 2.5, 0.0))
        .collect();
    let odom_in_map = Pose2::new(-3.0, 7.0, 1.1);
    let odom = truth
        .iter()
        .map(|t| odom_in_map.inverse().compose(t))
        .collect();
    (truth, odom)
}

/// Runs `spec` on the drive; returns per scan (corrected, position error, heading error).
fn run(spec: &LocalizerSpec) -> Vec<(bool, f64, f64)> {
    let map = Arc::new(asymmetric_map(0.05));
    let (truth, odom) = drive();
    let mut l = build(spec, map.clone(), mount(), 11).unwrap();
    l.initialize(&Initialization::Tracking {
        mean: truth[0],
        covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.003]],
    })
    .unwrap();
    truth
        .iter()
        .zip(&odom)
        .map(|(t, o)| {
            let scan = synth_scan(&map, &mount(), t, 180, 0.0, None);
            let d = l.update(o, &scan, false).unwrap();
            let e = l.estimate().expect("an estimate at every scan");
            (d.corrected, e.pose.distance(t), e.pose.heading_error(t))
        })
        .collect()
}

fn check(name: &str, steps: &[(bool, f64, f64)]) {
    let gated = steps.iter().filter(|s| !s.0).count();
    // 0.05 m per scan and update_min_d 0.25 m: four of every five scans skip the correction.
    assert!(gated >= 30, "{name}: only {gated} gated scans");
    let mut last = None;
    let mut worst_growth: f64 = 0.0;
    for (i, &(corrected, err, _)) in steps.iter().enumerate() {
        if corrected {
            last = Some((i, err, steps[i].2));
            continue;
        }
        let (c, err_c, head_c) = last.expect("the first update corrects");
        let travelled = 0.05 * (i - c) as f64;
        let allowed = err_c + travelled * head_c.sin() + 1e-9;
        assert!(
            err <= allowed,
            "{name}: scan {i}: error {err:.4} m, {err_c:.4} m at the correction {} scans before",
            i - c
        );
        worst_growth = worst_growth.max(err - err_c);
    }
    let worst = steps.iter().map(|s| s.1).fold(0.0, f64::max);
    assert!(worst < 0.1, "{name}: worst error {worst:.3} m");
    assert!(
        worst_growth < 0.02,
        "{name}: grew {worst_growth:.4} m between corrections"
    );
}

#[test]
fn a_particle_filter_carries_its_estimate_between_corrections() {
    let spec = LocalizerSpec::Mcl(MclConfig {
        max_particles: 500,
        max_beams: 30,
        parallel: false,
        ..MclConfig::default()
    });
    check("mcl", &run(&spec));
}

#[test]
fn the_grid_carries_its_estimate_between_corrections() {
    let spec = LocalizerSpec::Grid(GridConfig {
        xy_resolution: 0.1,
        ..GridConfig::default()
    });
    check("grid", &run(&spec));
}
