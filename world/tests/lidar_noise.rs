//! The noise model: each part switchable, seeded, with the stated statistics.

use rand::{RngExt, SeedableRng};
use world::{LidarNoise, LidarSpec, Pose2, World, Xoshiro256PlusPlus};

const POSE: Pose2 = Pose2::new(6.0, 4.75, 0.0);
const TRUE_UP: f64 = 4.2; // beam 270, straight up through room B's doorway

fn scans(noise: LidarNoise, n: usize, seed: u64) -> Vec<Vec<f32>> {
    let w = World::apartment();
    let spec = LidarSpec {
        noise,
        ..LidarSpec::default()
    };
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n)
        .map(|_| w.scan(POSE, false, &spec, None, &mut rng).unwrap().ranges)
        .collect()
}

#[test]
fn gaussian_range_noise_has_the_configured_sigma() {
    // 400 scans x beam 270: mean within 4 sigma / sqrt(400) = 4 mm, std within 10%.
    let s = scans(
        LidarNoise {
            sigma_hit: 0.02,
            ..LidarNoise::off()
        },
        400,
        1,
    );
    let v: Vec<f64> = s.iter().map(|r| r[270] as f64 - TRUE_UP).collect();
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let std = (v.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
    assert!(mean.abs() < 0.004, "mean error {mean}");
    assert!((std - 0.02).abs() < 0.002, "std {std}");
    // Pooled over all 360 beams of 20 scans against the noise-free scan: same sigma.
    let truth = &scans(LidarNoise::off(), 1, 0)[0];
    let errs: Vec<f64> = s[..20]
        .iter()
        .flat_map(|r| r.iter().zip(truth).map(|(a, b)| (*a - *b) as f64))
        .collect();
    let std_all = (errs.iter().map(|e| e * e).sum::<f64>() / errs.len() as f64).sqrt();
    assert!((std_all - 0.02).abs() < 0.001, "pooled std {std_all}");
}

#[test]
fn dropouts_and_random_readings_happen_at_their_rates() {
    // 100 scans x 360 beams = 36000 draws; binomial 4-sigma bands.
    let n = 36_000.0;
    let truth = &scans(LidarNoise::off(), 1, 0)[0];
    let drop = scans(
        LidarNoise {
            p_max: 0.1,
            ..LidarNoise::off()
        },
        100,
        2,
    );
    let inf = drop
        .iter()
        .flatten()
        .zip(truth.iter().cycle())
        .filter(|(r, t)| r.is_infinite() && t.is_finite())
        .count() as f64;
    assert!(
        (inf / n - 0.1).abs() < 4.0 * (0.09f64 / n).sqrt(),
        "dropout rate {}",
        inf / n
    );
    let rand = scans(
        LidarNoise {
            p_rand: 0.2,
            ..LidarNoise::off()
        },
        100,
        3,
    );
    let changed: Vec<f32> = rand
        .iter()
        .flatten()
        .zip(truth.iter().cycle())
        .filter(|(r, t)| r != t)
        .map(|(r, _)| *r)
        .collect();
    let rate = changed.len() as f64 / n;
    assert!(
        (rate - 0.2).abs() < 4.0 * (0.16f64 / n).sqrt(),
        "random-reading rate {rate}"
    );
    // Uniform on [0.12, 12): mean 6.06, all inside.
    assert!(changed.iter().all(|&r| (0.12..12.0).contains(&(r as f64))));
    let mean = changed.iter().map(|&r| r as f64).sum::<f64>() / changed.len() as f64;
    assert!((mean - 6.06).abs() < 0.15, "mean of random readings {mean}");
}

#[test]
fn noise_is_seeded_and_off_means_untouched() {
    let noisy = LidarNoise::typical();
    assert_eq!(scans(noisy.clone(), 3, 9), scans(noisy.clone(), 3, 9));
    assert_ne!(scans(noisy.clone(), 3, 9), scans(noisy, 3, 10));
    // With noise off the RNG is not consumed.
    let w = World::apartment();
    let mut a = Xoshiro256PlusPlus::seed_from_u64(5);
    let b = Xoshiro256PlusPlus::seed_from_u64(5);
    w.scan(POSE, false, &LidarSpec::default(), None, &mut a)
        .unwrap();
    assert_eq!(a.clone().random::<u64>(), b.clone().random::<u64>());
}

#[test]
fn bad_lidar_specs_are_refused() {
    let w = World::apartment();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0);
    let bad = [
        LidarSpec {
            beams: 0,
            ..LidarSpec::default()
        },
        LidarSpec {
            range_max: 0.1,
            ..LidarSpec::default()
        },
        LidarSpec {
            noise: LidarNoise {
                p_max: 1.5,
                ..LidarNoise::off()
            },
            ..LidarSpec::default()
        },
        LidarSpec {
            noise: LidarNoise {
                sigma_hit: f64::NAN,
                ..LidarNoise::off()
            },
            ..LidarSpec::default()
        },
    ];
    for spec in bad {
        assert!(
            w.scan(POSE, false, &spec, None, &mut rng).is_err(),
            "{spec:?}"
        );
    }
    assert!(
        w.scan(
            Pose2::new(f64::NAN, 0.0, 0.0),
            false,
            &LidarSpec::default(),
            None,
            &mut rng
        )
        .is_err()
    );
}
