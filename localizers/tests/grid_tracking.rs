//! Steady-state accuracy of the grid localizer at the chapter's three operating points, on
//! the synthetic apartment with noise-free odometry: the error should be set by the cell
//! size (about half a cell or better), not by the sensor.

mod grid_support;

use std::sync::Arc;

use grid_support::{TOUR, apartment, drive, mount, odom_of, route};
use localizers::{GridConfig, GridLocalizer, Initialization, Localizer, Pose2};

/// Tracks the tour from a loose prior at the true start; returns (mean, max) position error
/// over the second half of the route and the number of corrections.
fn steady_state(xy: f64, yaw_deg: f64) -> (f64, f64, usize) {
    let map = apartment();
    let poses = route(TOUR, 0.05, 10f64.to_radians());
    let odom: Vec<_> = poses.iter().map(odom_of).collect();
    let cfg = GridConfig::with_resolution(xy, yaw_deg);
    let mut loc = GridLocalizer::new(Arc::new(map.clone()), mount(), cfg).expect("grid");
    let start = poses[0];
    loc.initialize(&Initialization::Tracking {
        mean: Pose2::new(start.x + 0.1, start.y - 0.1, start.theta + 0.05),
        covariance: [[0.09, 0.0, 0.0], [0.0, 0.09, 0.0], [0.0, 0.0, 0.04]],
    })
    .expect("init");
    let errors: Vec<f64> = drive(&mut loc, &map, &poses, &odom)
        .iter()
        .map(|s| s.error)
        .collect();
    let tail = &errors[errors.len() / 2..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let max = tail.iter().cloned().fold(0.0, f64::max);
    (mean, max, poses.len())
}

#[test]
fn coarse_grid_0_8_m_45_deg_error_is_about_half_a_cell() {
    let (mean, max, n) = steady_state(0.8, 45.0);
    println!("0.8 m x 45 deg: steady-state error mean {mean:.3} m, max {max:.3} m over {n} scans");
    assert!(mean <= 0.4, "mean {mean}");
}

#[test]
fn medium_grid_0_3_m_15_deg_error_is_about_half_a_cell() {
    let (mean, max, n) = steady_state(0.3, 15.0);
    println!("0.3 m x 15 deg: steady-state error mean {mean:.3} m, max {max:.3} m over {n} scans");
    assert!(mean <= 0.15, "mean {mean}");
}

#[test]
fn fine_grid_0_15_m_5_deg_error_is_about_half_a_cell() {
    let (mean, max, n) = steady_state(0.15, 5.0);
    println!("0.15 m x 5 deg: steady-state error mean {mean:.3} m, max {max:.3} m over {n} scans");
    assert!(mean <= 0.075, "mean {mean}");
}

#[test]
fn an_inverted_yawed_lidar_tracks_as_well() {
    // Mounted upside down (clockwise scan), yawed 0.3 rad and off-centre: the lookup must use
    // the same frames as the ray caster.
    let m = localizers::SensorMount {
        pose: Pose2::new(0.05, 0.04, 0.3),
        inverted: true,
    };
    let map = apartment();
    let poses = route(TOUR, 0.05, 10f64.to_radians());
    let mut loc = GridLocalizer::new(
        Arc::new(map.clone()),
        m,
        GridConfig::with_resolution(0.3, 15.0),
    )
    .expect("grid");
    loc.initialize(&Initialization::Tracking {
        mean: poses[0],
        covariance: [[0.09, 0.0, 0.0], [0.0, 0.09, 0.0], [0.0, 0.0, 0.04]],
    })
    .expect("init");
    let errors: Vec<f64> = poses
        .iter()
        .map(|p| {
            loc.update(&odom_of(p), &grid_support::scan_at(&map, &m, p), false)
                .expect("update");
            loc.estimate().expect("estimate").pose.distance(p)
        })
        .collect();
    let tail = &errors[errors.len() / 2..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    println!("inverted mount, 0.3 m x 15 deg: steady-state error mean {mean:.3} m");
    assert!(mean <= 0.15, "mean {mean}");
}
