//! Global localization of the grid localizer on the synthetic apartment with noise-free
//! odometry, its diagnostics and its determinism.

mod grid_support;

use std::sync::Arc;

use grid_support::{Step, TOUR, apartment, drive, mount, odom_of, route};
use localizers::{GridConfig, GridLocalizer, Initialization, Localizer};

/// Drives the tour from a uniform belief; returns the localizer and the steps.
fn global(cfg: GridConfig) -> (GridLocalizer, Vec<Step>) {
    let map = apartment();
    let poses = route(TOUR, 0.05, 10f64.to_radians());
    let odom: Vec<_> = poses.iter().map(odom_of).collect();
    let mut loc = GridLocalizer::new(Arc::new(map.clone()), mount(), cfg).expect("grid");
    loc.initialize(&Initialization::Global).expect("init");
    let steps = drive(&mut loc, &map, &poses, &odom);
    (loc, steps)
}

/// Asserts convergence: from scan `by` on the error stays below `tol` and the localizer does
/// not flag itself lost; with `lost_at_start`, after the first scan it does.
fn assert_converges(steps: &[Step], by: usize, tol: f64, lost_at_start: bool, label: &str) {
    let first = steps.iter().position(|s| s.error < tol).unwrap();
    let tail_max = steps[by..].iter().map(|s| s.error).fold(0.0, f64::max);
    println!(
        "{label}: first within {tol} m at scan {first}; from scan {by} max error {tail_max:.3} m, \
         final mode mass {:.3}",
        steps.last().unwrap().mass
    );
    assert!(
        !lost_at_start || steps[0].lost,
        "one scan from uniform is lost"
    );
    assert!(tail_max < tol, "max error {tail_max} after scan {by}");
    for (i, s) in steps.iter().enumerate().skip(by) {
        assert!(
            !s.lost && s.mass > 0.5,
            "scan {i}: lost {} mass {}",
            s.lost,
            s.mass
        );
    }
}

#[test]
fn global_localization_converges_at_0_3_m_15_deg() {
    let (_, steps) = global(GridConfig::with_resolution(0.3, 15.0));
    assert_converges(&steps, 40, 0.3, true, "0.3 m x 15 deg");
}

#[test]
fn global_localization_converges_at_0_15_m_5_deg() {
    let (loc, steps) = global(GridConfig::default());
    assert_converges(&steps, 40, 0.2, true, "0.15 m x 5 deg");
    // Converged, the live set is a sliver of the 345 600-cell grid's free part.
    assert!(loc.live_xy_cell_count() < loc.xy_cell_count() / 20);
}

#[test]
fn global_localization_converges_at_0_8_m_45_deg_with_30_beams() {
    // The coarse grid's inflated sigma (0.6 m) makes 8 beams too weak to pick the room; with
    // 30 it picks a wrong one at first, confidently (so no lost flag), and finds the right
    // one after about 5 m.
    let cfg = GridConfig {
        max_beams: 30,
        ..GridConfig::with_resolution(0.8, 45.0)
    };
    let (_, steps) = global(cfg);
    assert_converges(&steps, 160, 0.8, false, "0.8 m x 45 deg, 30 beams");
}

#[test]
fn runs_are_bit_identical_and_the_marginal_is_a_distribution() {
    let (a, sa) = global(GridConfig::with_resolution(0.3, 15.0));
    let (b, sb) = global(GridConfig::with_resolution(0.3, 15.0));
    let (wa, ha, ma) = a.marginal_xy();
    let (wb, hb, mb) = b.marginal_xy();
    assert_eq!((wa, ha), (40, 30));
    assert_eq!((wa, ha, &ma), (wb, hb, &mb));
    assert!(sa.iter().zip(&sb).all(|(x, y)| x.estimate == y.estimate));
    let total: f64 = ma.iter().map(|&v| v as f64).sum();
    assert!((total - 1.0).abs() < 1e-4, "{total}");
    // The marginal's peak is the cell under the estimate.
    let (r, o) = a.marginal_geometry();
    let e = a.estimate().unwrap().pose;
    let peak = (0..ma.len())
        .max_by(|&i, &j| ma[i].total_cmp(&ma[j]))
        .unwrap();
    let (px, py) = (
        o.0 + ((peak % wa) as f64 + 0.5) * r,
        o.1 + ((peak / wa) as f64 + 0.5) * r,
    );
    assert!((px - e.x).abs() <= r && (py - e.y).abs() <= r);
}
