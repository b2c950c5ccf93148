//! Speed of the two things every simulated tick pays for: one 360-beam scan and one physics
//! step with 10 people walking.

use criterion::{Criterion, criterion_group, criterion_main};
use rand::SeedableRng;
use std::hint::black_box;
use world::people::CrowdSpec;
use world::{LidarNoise, LidarSpec, Pose2, World, Xoshiro256PlusPlus};

fn crowd(n: usize) -> CrowdSpec {
    CrowdSpec {
        count: n,
        radius: 0.22,
        speed: 1.0,
        pause: [0.5, 3.0],
        keep_clear: vec![[6.0, 4.75, 0.6]],
    }
}

fn scan_360(c: &mut Criterion) {
    let w = World::apartment();
    let spec = LidarSpec {
        noise: LidarNoise::typical(),
        ..LidarSpec::default()
    };
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    c.bench_function("scan_360_beams_apartment", |b| {
        b.iter(|| {
            black_box(
                w.scan(
                    black_box(Pose2::new(6.0, 4.75, 0.3)),
                    false,
                    &spec,
                    None,
                    &mut rng,
                )
                .unwrap(),
            )
        })
    });
    let mut wp = World::apartment();
    wp.add_crowd(&crowd(10)).unwrap();
    c.bench_function("scan_360_beams_apartment_10_people", |b| {
        b.iter(|| {
            black_box(
                wp.scan(
                    black_box(Pose2::new(6.0, 4.75, 0.3)),
                    false,
                    &spec,
                    None,
                    &mut rng,
                )
                .unwrap(),
            )
        })
    });
}

fn step_10_people(c: &mut Criterion) {
    let mut w = World::apartment();
    w.add_crowd(&crowd(10)).unwrap();
    for _ in 0..200 {
        w.step(); // walk for 1 s so everyone is under way
    }
    c.bench_function("physics_step_10_people", |b| b.iter(|| w.step()));
    let mut empty = World::apartment();
    c.bench_function("physics_step_no_people", |b| b.iter(|| empty.step()));
}

criterion_group!(benches, scan_360, step_10_people);
criterion_main!(benches);
