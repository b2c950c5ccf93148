//! Cost of the sensor proposal: the per-map precomputation, one proposal call for n poses
//! (reported per injected pose through criterion's throughput), and the Mixture-MCL weight
//! (the predicted-belief KDE: build over M particles plus phi*M queries).
//!
//! `cargo bench -p localizers --bench proposal`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand::RngExt;

use localizers::PreparedScan;
use localizers::{BaseScan, FromSensor, FromSensorConfig};
use localizers::{KdeConfig, PoseKde};
use localizers::{Pose2, filter_rng};

#[path = "../tests/proposal_support/mod.rs"]
mod proposal_support;
use proposal_support::{apartment_like, front_mount, synth_scan};

fn precompute(c: &mut Criterion) {
    let map = apartment_like();
    c.bench_function("from_sensor_precompute_apartment_248x188", |b| {
        b.iter(|| FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap())
    });
}

fn propose(c: &mut Criterion) {
    let map = apartment_like();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    let scan = synth_scan(&map, &Pose2::new(6.0, 7.0, 2.5), &mount, 360);
    let base = BaseScan::from_prepared(&PreparedScan::new(&scan, &mount, 60));
    let mut group = c.benchmark_group("from_sensor_propose");
    for n in [1usize, 10, 100, 1000] {
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            let mut rng = filter_rng(1);
            b.iter(|| proposal.propose(&base, n, &mut rng))
        });
    }
    group.finish();
}

fn kde(c: &mut Criterion) {
    let mut group = c.benchmark_group("mixture_kde_build_and_weigh_phi_m");
    for m in [1000usize, 10_000] {
        let mut rng = filter_rng(2);
        // A predicted set with a few modes, as after a kidnap with injection.
        let poses: Vec<Pose2> = (0..m)
            .map(|i| {
                let cx = (i % 4) as f64 * 2.5;
                Pose2::new(
                    cx + rng.random_range(-0.3..0.3),
                    3.0 + rng.random_range(-0.3..0.3),
                    rng.random_range(-0.2..0.2),
                )
            })
            .collect();
        let weights = vec![1.0; m];
        let queries: Vec<Pose2> = poses.iter().step_by(20).copied().collect();
        group.throughput(Throughput::Elements(m as u64));
        group.bench_with_input(BenchmarkId::from_parameter(m), &m, |b, _| {
            b.iter(|| {
                let kde = PoseKde::from_particles(&poses, &weights, &KdeConfig::default()).unwrap();
                kde.densities(&queries)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, precompute, propose, kde);
criterion_main!(benches);
