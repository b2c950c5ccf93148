//! The chapter's coarsening failure, reproduced: on a 0.4 m grid driven in 0.1 m steps,
//! centre-to-centre prediction (Table 8.1 without the correction) never leaves the cell and
//! the belief freezes while the robot drives away; with the correction it follows.

mod grid_support;

use std::sync::Arc;

use grid_support::{Step, apartment, drive, mount, odom_of, route};
use localizers::{GridConfig, GridLocalizer, Initialization, Localizer};

/// 8 m east along the corridor in 0.1 m steps, predicting and correcting at every step, from
/// a tight prior at the true start. The kidnap floor is off so that only the motion model can
/// move the belief.
fn corridor_drive(correction: bool) -> Vec<Step> {
    let map = apartment();
    let poses = route(&[(1.0, 4.6), (9.0, 4.6)], 0.1, 10f64.to_radians());
    assert_eq!(poses.len(), 81);
    let odom: Vec<_> = poses.iter().map(odom_of).collect();
    let mut cfg = GridConfig::with_resolution(0.4, 15.0);
    cfg.coarsening_correction = correction;
    cfg.update_min_d = Some(0.05);
    cfg.kidnap_floor = 0.0;
    let mut loc = GridLocalizer::new(Arc::new(map.clone()), mount(), cfg).expect("grid");
    loc.initialize(&Initialization::Tracking {
        mean: poses[0],
        covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]],
    })
    .expect("init");
    let steps = drive(&mut loc, &map, &poses, &odom);
    assert!(
        steps.iter().all(|s| s.corrected),
        "every 0.1 m step predicts and corrects"
    );
    steps
}

#[test]
fn without_the_correction_a_0_4_m_grid_freezes() {
    let steps = corridor_drive(false);
    // Over the last 7 m driven the estimate does not leave its cell...
    let frozen = steps[10].estimate.distance(&steps[80].estimate);
    let final_error = steps[80].error;
    println!(
        "correction off: estimate moved {frozen:.3} m while the robot drove 7 m; final error {final_error:.3} m"
    );
    assert!(frozen < 0.4, "estimate moved {frozen} m");
    // ... so the robot drives away from it.
    assert!(final_error > 6.5, "final error {final_error}");
}

#[test]
fn with_the_correction_the_0_4_m_grid_follows() {
    let steps = corridor_drive(true);
    let max = steps.iter().map(|s| s.error).fold(0.0, f64::max);
    let mean = steps.iter().map(|s| s.error).sum::<f64>() / steps.len() as f64;
    println!("correction on: error mean {mean:.3} m, max {max:.3} m over 81 steps of 0.1 m");
    assert!(max <= 0.3, "max error {max}");
}
