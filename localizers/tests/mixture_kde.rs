//! The predicted-belief kernel density estimate: against a brute-force kernel sum, its
//! normalisation, the heading wrap and the bandwidth rule.

use localizers::filter_rng;
use localizers::{Bandwidth, KdeConfig, PoseKde, truncated_mass_3d};
use localizers::{Pose2, normalize_angle};
use rand::RngExt;
use std::f64::consts::PI;

/// The estimator written out: every particle, wrapped heading difference, truncated kernel.
fn brute_force(poses: &[Pose2], weights: &[f64], h: Bandwidth, cutoff: f64, q: &Pose2) -> f64 {
    let total: f64 = weights.iter().sum();
    let norm = 1.0 / ((2.0 * PI).powf(1.5) * h.x * h.y * h.theta * truncated_mass_3d(cutoff));
    poses
        .iter()
        .zip(weights)
        .map(|(p, w)| {
            let u = (q.x - p.x) / h.x;
            let v = (q.y - p.y) / h.y;
            let t = normalize_angle(q.theta - p.theta) / h.theta;
            let d2 = u * u + v * v + t * t;
            if d2 <= cutoff * cutoff {
                w / total * (-0.5 * d2).exp()
            } else {
                0.0
            }
        })
        .sum::<f64>()
        * norm
}

#[test]
fn kde_matches_a_brute_force_kernel_sum() {
    let mut rng = filter_rng(42);
    // 2000 weighted particles in two clusters, one straddling the heading seam at +-pi.
    let poses: Vec<Pose2> = (0..2000)
        .map(|i| {
            let (cx, ct) = if i % 2 == 0 {
                (1.0, PI - 0.05)
            } else {
                (4.0, 0.3)
            };
            Pose2::new(
                cx + rng.random_range(-0.4..0.4),
                2.0 + rng.random_range(-0.4..0.4),
                normalize_angle(ct + rng.random_range(-0.3..0.3)),
            )
        })
        .collect();
    let weights: Vec<f64> = (0..2000).map(|_| rng.random_range(0.1..1.0)).collect();
    for (h, cutoff) in [
        (
            Bandwidth {
                x: 0.1,
                y: 0.15,
                theta: 0.1,
            },
            3.0,
        ),
        (
            Bandwidth {
                x: 0.3,
                y: 0.05,
                theta: 0.25,
            },
            2.0,
        ),
        (
            Bandwidth {
                x: 0.05,
                y: 0.05,
                theta: 0.6,
            },
            5.0,
        ),
    ] {
        let kde = PoseKde::new(&poses, &weights, h, cutoff).unwrap();
        let mut nonzero = 0;
        for k in 0..300 {
            // Half the queries anywhere, half within a bandwidth or two of a particle.
            let q = if k % 2 == 0 {
                Pose2::new(
                    rng.random_range(0.0..5.0),
                    rng.random_range(1.3..2.7),
                    rng.random_range(-PI..PI),
                )
            } else {
                let p = poses[rng.random_range(0..poses.len())];
                Pose2::new(
                    p.x + 2.0 * h.x * rng.random_range(-1.0..1.0),
                    p.y + 2.0 * h.y * rng.random_range(-1.0..1.0),
                    normalize_angle(p.theta + 2.0 * h.theta * rng.random_range(-1.0..1.0)),
                )
            };
            let (a, b) = (
                kde.density(&q),
                brute_force(&poses, &weights, h, cutoff, &q),
            );
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1e-300),
                "{q:?}: {a} vs {b}"
            );
            nonzero += (b > 0.0) as usize;
        }
        // Queries on both sides of the seam and in both clusters actually hit particles.
        assert!(nonzero > 150, "only {nonzero} queries met a particle");
        for q in [
            Pose2::new(1.0, 2.0, -PI + 0.02),
            Pose2::new(1.0, 2.0, PI - 0.02),
        ] {
            let (a, b) = (
                kde.density(&q),
                brute_force(&poses, &weights, h, cutoff, &q),
            );
            assert!(b > 0.0 && (a - b).abs() <= 1e-9 * b, "{q:?}: {a} vs {b}");
        }
    }
}

#[test]
fn truncated_mass_is_the_chi_square_cdf() {
    // P(chi^2_3 <= c^2) by Simpson's rule on the radial density 4 pi r^2 phi(r).
    for c in [1.0, 2.0, 3.0, 5.0] {
        let n = 20_000;
        let h = c / n as f64;
        let f = |r: f64| 4.0 * PI * r * r * (-0.5 * r * r).exp() / (2.0 * PI).powf(1.5);
        let mut s = f(0.0) + f(c);
        for i in 1..n {
            s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        let simpson = s * h / 3.0;
        assert!((truncated_mass_3d(c) - simpson).abs() < 1e-10, "c = {c}");
    }
    // The textbook value for c = 3.
    assert!((truncated_mass_3d(3.0) - 0.970_709_113_465_111_8).abs() < 1e-10);
}

#[test]
fn one_kernel_integrates_to_one_over_the_pose_space() {
    let h = Bandwidth {
        x: 0.1,
        y: 0.2,
        theta: 0.3,
    };
    let kde = PoseKde::new(&[Pose2::new(0.0, 0.0, PI - 0.1)], &[1.0], h, 3.0).unwrap();
    // Midpoint rule on a 60 x 60 x 120 grid over x, y in +-3.5 h and the whole circle.
    let (nx, nt) = (60, 120);
    let (dx, dy, dt) = (
        7.0 * h.x / nx as f64,
        7.0 * h.y / nx as f64,
        2.0 * PI / nt as f64,
    );
    let mut total = 0.0;
    for i in 0..nx {
        for j in 0..nx {
            for k in 0..nt {
                let q = Pose2::new(
                    -3.5 * h.x + (i as f64 + 0.5) * dx,
                    -3.5 * h.y + (j as f64 + 0.5) * dy,
                    -PI + (k as f64 + 0.5) * dt,
                );
                total += kde.density(&q) * dx * dy * dt;
            }
        }
    }
    assert!((total - 1.0).abs() < 0.01, "integral {total}");
}

#[test]
fn silverman_bandwidth_with_floors_and_ceilings() {
    // Four equally weighted poses: sigma_x = 0.1, sigma_y = 0.2, headings +-0.1 around 0.
    let poses = [
        Pose2::new(0.9, 1.0, 0.1),
        Pose2::new(1.1, 1.4, -0.1),
        Pose2::new(0.9, 1.4, 0.1),
        Pose2::new(1.1, 1.0, -0.1),
    ];
    let w = [1.0; 4];
    let wide = KdeConfig {
        min_bandwidth_xy: 1e-6,
        max_bandwidth_xy: 10.0,
        min_bandwidth_theta: 1e-6,
        max_bandwidth_theta: 1.0,
        cutoff: 3.0,
    };
    let h = Bandwidth::silverman(&poses, &w, &wide);
    let factor = (4.0f64 / (5.0 * 4.0)).powf(1.0 / 7.0);
    let sigma_theta = (-2.0 * 0.1f64.cos().ln()).sqrt();
    assert!((h.x - 0.1 * factor).abs() < 1e-12, "{h:?}");
    assert!((h.y - 0.2 * factor).abs() < 1e-12, "{h:?}");
    assert!((h.theta - sigma_theta * factor).abs() < 1e-12, "{h:?}");
    // Defaults clamp: x and y to at least 5 cm, theta to at least 2 degrees.
    let h = Bandwidth::silverman(&poses, &w, &KdeConfig::default());
    assert!((h.x - 0.1 * factor).abs() < 1e-12);
    let spread: Vec<Pose2> = (0..100).map(|i| Pose2::new(i as f64, 0.0, 0.0)).collect();
    let h = Bandwidth::silverman(&spread, &[1.0; 100], &KdeConfig::default());
    assert_eq!((h.x, h.y, h.theta), (0.3, 0.05, 2f64.to_radians()));
}

#[test]
fn bad_inputs_are_refused_by_name() {
    let h = Bandwidth {
        x: 0.1,
        y: 0.1,
        theta: 0.1,
    };
    let p = [Pose2::new(0.0, 0.0, 0.0)];
    let msg = |r: Result<PoseKde, localizers::LocalizerError>| r.unwrap_err().to_string();
    assert!(msg(PoseKde::new(&[], &[], h, 3.0)).contains("poses/weights"));
    assert!(msg(PoseKde::new(&p, &[-1.0], h, 3.0)).contains("weights"));
    assert!(msg(PoseKde::new(&p, &[0.0], h, 3.0)).contains("weights"));
    assert!(
        msg(PoseKde::new(
            &[Pose2::new(f64::NAN, 0.0, 0.0)],
            &[1.0],
            h,
            3.0
        ))
        .contains("poses")
    );
    assert!(msg(PoseKde::new(&p, &[1.0], Bandwidth { x: 0.0, ..h }, 3.0)).contains("bandwidth.x"));
    assert!(msg(PoseKde::new(&p, &[1.0], h, 0.5)).contains("cutoff"));
    assert!(
        msg(PoseKde::new(&p, &[1.0], Bandwidth { theta: 1.1, ..h }, 3.0))
            .contains("bandwidth.theta")
    );
    let bad = KdeConfig {
        max_bandwidth_xy: 0.01,
        ..KdeConfig::default()
    };
    assert!(msg(PoseKde::from_particles(&p, &[1.0], &bad)).contains("max_bandwidth_xy"));
}
