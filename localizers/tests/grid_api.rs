//! The grid localizer's contract: refusals, the delayed-update gate, the diagnostics, and the
//! marginal export and memory figures.

mod grid_support;

use std::sync::Arc;

use grid_support::{apartment, mount, odom_of, scan_at};
use localizers::{
    CellState, GridConfig, GridLocalizer, Initialization, Localizer, LocalizerError, OccupancyGrid,
    OdometryControl, Pose2,
};

fn grid(cfg: GridConfig) -> GridLocalizer {
    GridLocalizer::new(Arc::new(apartment()), mount(), cfg).expect("grid")
}

#[test]
fn refuses_to_run_uninitialized_and_bad_inputs() {
    let map = apartment();
    let mut loc = grid(GridConfig::with_resolution(0.3, 15.0));
    let p = Pose2::new(5.5, 3.0, 0.0);
    let scan = scan_at(&map, &mount(), &p);
    assert!(matches!(
        loc.update(&odom_of(&p), &scan, false),
        Err(LocalizerError::InvalidParameter { name, .. }) if name == "initialization"
    ));
    // A tracking prior in the middle of the bed (0.1..2.0 x 6.5..8.9) with no spread has no
    // free cell within 3.5 sigma (sigma: half a cell once the cell's extent is added).
    let in_sofa = Initialization::Tracking {
        mean: Pose2::new(1.0, 7.7, 0.0),
        covariance: [[1e-6, 0.0, 0.0], [0.0, 1e-6, 0.0], [0.0, 0.0, 1e-6]],
    };
    assert!(loc.initialize(&in_sofa).is_err());
    let not_pd = Initialization::Tracking {
        mean: p,
        covariance: [[0.1, 0.0, 0.0], [0.0, -0.1, 0.0], [0.0, 0.0, 0.1]],
    };
    assert!(loc.initialize(&not_pd).is_err());
    loc.initialize(&Initialization::Global).unwrap();
    let nan = Pose2::new(f64::NAN, 0.0, 0.0);
    assert!(loc.update(&nan, &scan, false).is_err());
    let mut bad_scan = scan.clone();
    bad_scan.range_max = f64::INFINITY;
    assert!(loc.update(&odom_of(&p), &bad_scan, false).is_err());
    let bad_mount = localizers::SensorMount {
        pose: Pose2::new(f64::NAN, 0.0, 0.0),
        inverted: false,
    };
    assert!(GridLocalizer::new(Arc::new(map), bad_mount, GridConfig::default()).is_err());
}

#[test]
fn delayed_updates_gate_prediction_and_correction() {
    let map = apartment();
    let cfg = GridConfig::with_resolution(0.3, 15.0);
    assert_eq!(cfg.effective_update_min_d(), 0.2);
    let mut loc = grid(cfg);
    let start = Pose2::new(5.5, 3.0, std::f64::consts::PI);
    loc.initialize(&Initialization::Tracking {
        mean: start,
        covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]],
    })
    .unwrap();
    let m = mount();
    let corrected: Vec<bool> = (0..9)
        .map(|k| {
            // 0.06 m per scan westwards: updates at 0 (first), 0.24 m and 0.48 m.
            let p = Pose2::new(start.x - 0.06 * k as f64, start.y, start.theta);
            let d = loc
                .update(&odom_of(&p), &scan_at(&map, &m, &p), false)
                .unwrap();
            // Between updates the estimate is carried by odometry: it moves with the robot.
            let e = loc.estimate().unwrap().pose;
            assert!(e.distance(&p) < 0.2, "scan {k}: estimate {e:?} vs {p:?}");
            d.corrected
        })
        .collect();
    assert_eq!(
        corrected,
        vec![true, false, false, false, true, false, false, false, true]
    );
    // A turn alone triggers too (15 degree bins: one bin).
    let p = Pose2::new(start.x - 0.48, start.y, start.theta + 16f64.to_radians());
    let d = loc
        .update(&odom_of(&p), &scan_at(&map, &m, &p), false)
        .unwrap();
    assert!(d.corrected);
}

#[test]
fn diagnostics_marginal_and_memory() {
    let map = apartment();
    let mut loc = grid(GridConfig::with_resolution(0.3, 15.0));
    // 12 x 9 m at 0.3 m: 40 x 30 planar cells, 24 headings, only free centres stored.
    assert_eq!(loc.yaw_bins(), 24);
    assert!(loc.xy_cell_count() < 1200 && loc.xy_cell_count() > 800);
    assert_eq!(loc.pose_cell_count(), loc.xy_cell_count() * 24);
    loc.initialize(&Initialization::Global).unwrap();
    let (w, h, m) = loc.marginal_xy();
    assert_eq!((w, h), (40, 30));
    let uniform = 24.0 / loc.pose_cell_count() as f32;
    assert!(
        m.iter()
            .all(|&v| v == 0.0 || (v - uniform).abs() < 1e-6 * uniform.max(1.0))
    );
    // Memory: at least the f32 belief and the f64 correction scratch per pose cell (no
    // prediction has run, so the prediction's rows are not allocated yet).
    let floor_bytes = loc.pose_cell_count() * 12;
    assert!(
        loc.memory_bytes().unwrap() > floor_bytes,
        "{}",
        loc.memory_bytes().unwrap()
    );
    let p = Pose2::new(5.5, 3.0, std::f64::consts::PI);
    let d = loc
        .update(&odom_of(&p), &scan_at(&map, &mount(), &p), true)
        .unwrap();
    assert!(d.corrected);
    assert!(d.ess.is_none() && d.p_inject.is_none());
    let w_avg = d.w_avg.unwrap();
    // The lost signal's evidence averages are seeded with the first correction's evidence.
    assert_eq!((d.w_fast, d.w_slow), (Some(w_avg), Some(w_avg)));
    assert!(d.lost_signal, "one scan from uniform: no clear mode yet");
    assert!(
        w_avg > 0.0 && w_avg <= 0.5 + 0.5 / 12.0,
        "per-beam evidence {w_avg}"
    );
    // One correction from uniform already prunes part of the grid.
    println!(
        "after one correction from uniform: {} of {} pose cells live",
        d.particle_count,
        loc.pose_cell_count()
    );
    assert!(d.particle_count < loc.pose_cell_count());
    let particles = d.particles.unwrap();
    let total: f64 = particles.iter().map(|q| q.weight).sum();
    assert!((total - 1.0).abs() < 1e-4);
    // Stepping directly bypasses the gate.
    let u = OdometryControl {
        rot1: 0.0,
        trans: 0.01,
        rot2: 0.0,
    };
    assert!(
        loc.step(&u, &scan_at(&map, &mount(), &p))
            .unwrap()
            .corrected
    );
    assert!(loc.mass_at(&p) > 0.0);
}

#[test]
fn memory_at_the_operating_points() {
    let map = apartment();
    let p = Pose2::new(5.5, 3.0, std::f64::consts::PI);
    let scan = scan_at(&map, &mount(), &p);
    let u = OdometryControl {
        rot1: 0.0,
        trans: 0.3,
        rot2: 0.0,
    };
    for (xy, yaw) in [(0.8, 45.0), (0.3, 15.0), (0.15, 5.0)] {
        let mut loc = grid(GridConfig::with_resolution(xy, yaw));
        loc.initialize(&Initialization::Global).unwrap();
        // A prediction from the uniform belief touches every free cell and its rim.
        loc.step(&u, &scan).unwrap();
        let dense = loc.marginal_xy();
        let pose = loc.pose_cell_count();
        let bytes = loc.memory_bytes().unwrap();
        println!(
            "{xy} m x {yaw} deg: {pose} pose cells of {} dense, {bytes} bytes ({:.1} bytes per pose cell)",
            dense.0 * dense.1 * loc.yaw_bins(),
            bytes as f64 / pose as f64
        );
        // Belief (4) + correction scratch (8) per stored pose cell, at most two f32 prediction
        // rows per touched planar cell (the free ones and a rim of walls: under 1.5 x free
        // here), 8 bytes of slots per dense planar cell, and the per-map lookup (about 0.5 MB
        // for a 12 m sensor).
        let floor = pose * 12;
        let ceiling = pose * 12 + (pose as f64 * 1.5) as usize * 8 + dense.0 * dense.1 * 8;
        assert!(
            bytes >= floor && bytes < ceiling + 700_000,
            "{bytes} vs [{floor}, {ceiling} + 0.7 MB]"
        );
    }
}

/// Guards the grid's memory on a large scanned map. Its prediction scratch was two dense f32
/// rows per planar cell of the map's bounding box (2 x 267 x 267 x 72 x 4 = 41 MB here, 133 MiB
/// on a 50 m building), though the belief lives on free cells only; now the rows exist for the
/// cells a prediction touches.
#[test]
fn memory_scales_with_free_area_not_bounding_box() {
    // 40 m x 40 m at 0.05 m, all unknown but a walled 6 m x 6 m room in one corner.
    let (w, h) = (800usize, 800usize);
    let cells = (0..w * h)
        .map(|i| {
            let (ix, iy) = (i % w, i / w);
            match (ix, iy) {
                (20..=140, 20..=140) if ix == 20 || ix == 140 || iy == 20 || iy == 140 => {
                    CellState::Occupied
                }
                (21..=139, 21..=139) => CellState::Free,
                _ => CellState::Unknown,
            }
        })
        .collect();
    let map = OccupancyGrid::new(w, h, 0.05, 0.0, 0.0, cells).unwrap();
    let mut loc = GridLocalizer::new(
        Arc::new(map.clone()),
        mount(),
        GridConfig::with_resolution(0.15, 5.0),
    )
    .unwrap();
    loc.initialize(&Initialization::Global).unwrap();
    let p = Pose2::new(3.0, 3.0, 0.5);
    let scan = scan_at(&map, &mount(), &p);
    let u = OdometryControl {
        rot1: 0.0,
        trans: 0.3,
        rot2: 0.1,
    };
    for _ in 0..3 {
        loc.step(&u, &scan).unwrap();
    }
    let pose = loc.pose_cell_count();
    let bytes = loc.memory_bytes().unwrap();
    // 40 x 40 free planar cells x 72 bins; the dense grid is 267 x 267.
    assert_eq!(pose, 1600 * 72);
    // Belief and scratch on free cells (under 3.5 MB with the rim), 0.6 MB of slots, and the
    // lookup of 1 byte per map cell padded by the 12 m reach (1280^2 = 1.6 MB).
    assert!(bytes < 6_000_000, "{bytes} bytes for {pose} pose cells");
}

#[test]
fn particle_initialization_puts_equal_mass_on_the_named_cells() {
    let map = apartment();
    let mut loc = grid(GridConfig::with_resolution(0.3, 15.0));
    let poses = grid_support::route(grid_support::TOUR, 0.05, 10f64.to_radians());
    // The true start and a wrong twin in the study, same heading.
    let truth = poses[0];
    let twin = Pose2::new(9.0, 7.0, truth.theta);
    loc.initialize_particles(&[twin, truth]).unwrap();
    assert!((loc.mass_at(&truth) - 0.5).abs() < 1e-6);
    assert!((loc.mass_at(&twin) - 0.5).abs() < 1e-6);
    let e = loc.estimate().unwrap();
    assert!((e.mass - 0.5).abs() < 1e-6);
    let odom: Vec<_> = poses[..60].iter().map(odom_of).collect();
    let steps = grid_support::drive(&mut loc, &map, &poses[..60], &odom);
    let last = steps.last().unwrap();
    assert!(last.error < 0.3 && last.mass > 0.9, "{last:?}");
    // A pose on the bed (0.1..2.0 x 6.5..8.9) is in a cell without state.
    let wall = Pose2::new(1.0, 7.7, 0.0);
    assert!(loc.initialize_particles(&[truth, wall]).is_err());
    assert!(loc.initialize_particles(&[]).is_err());
}
