//! Particle-filter speed: likelihood-field weighting (ns per particle-beam), the beam model
//! beside it (ns per particle-beam, one grid ray cast per beam), low-variance
//! resampling (ns per particle) and a whole update (propagate, weight, resample; ms per
//! update) at M = 1000, 10 000 and 100 000 with 100 beams, single-threaded and with rayon.
//!
//! Run: `cargo bench -p localizers --bench pf_bench`. Weighting and resampling report
//! throughput in elements (particle-beams, particles), so criterion prints
//! elements/s; ns per element is its inverse.
//!
//! Single-threaded variants (`1thread`) are timed in *thread CPU time*
//! (`CLOCK_THREAD_CPUTIME_ID`), because the machine is shared and wall time there mostly
//! measures the other processes; the `rayon` variants are wall time (CPU time of one thread
//! would not mean anything for them).

#[path = "../tests/pf_support/mod.rs"]
mod pf_support;

use std::sync::Arc;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use localizers::sample_standard_normal;
use localizers::{BeamModel, BeamModelParams, LikelihoodField, LikelihoodFieldParams, SensorModel};
use localizers::{
    ClusterParams, FilterConfig, FreeSpace, NoRecovery, ParticleFilter, dominant_cluster,
    low_variance_resample,
};
use localizers::{OdometryControl, Pose2, filter_rng};
use rayon::prelude::*;

/// Thread CPU time now, nanoseconds.
fn thread_cpu_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid out pointer for clock_gettime.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

/// Runs `f` `iters` times and returns the thread CPU time it took.
fn cpu_time(iters: u64, mut f: impl FnMut()) -> Duration {
    let t0 = thread_cpu_ns();
    for _ in 0..iters {
        f();
    }
    Duration::from_nanos(thread_cpu_ns() - t0)
}

const SIZES: [usize; 3] = [1_000, 10_000, 100_000];
const BEAMS: usize = 100;

/// A tracking-like cloud: N(truth, 0.3 m, 0.2 rad).
fn cloud(truth: &Pose2, n: usize, seed: u64) -> Vec<Pose2> {
    let mut rng = filter_rng(seed);
    (0..n)
        .map(|_| {
            Pose2::new(
                truth.x + 0.3 * sample_standard_normal(&mut rng),
                truth.y + 0.3 * sample_standard_normal(&mut rng),
                truth.theta + 0.2 * sample_standard_normal(&mut rng),
            )
        })
        .collect()
}

fn lf_params() -> LikelihoodFieldParams {
    LikelihoodFieldParams {
        max_beams: BEAMS,
        ..LikelihoodFieldParams::default()
    }
}

fn weighting(c: &mut Criterion) {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let mut lf = LikelihoodField::new(&map, mount, lf_params()).unwrap();
    let scan = lf.prepare(&pf_support::synth_scan(
        &map, &mount, &truth, 360, 0.0, None,
    ));
    assert_eq!(lf.used_beams(&scan), BEAMS);
    let free = FreeSpace::new(&map).unwrap();
    let mut g = c.benchmark_group("lf_weighting");
    g.sample_size(20);
    for &n in &SIZES {
        let tracked = cloud(&truth, n, 1);
        let mut rng = filter_rng(2);
        let global: Vec<Pose2> = (0..n).map(|_| free.sample(&mut rng)).collect();
        let mut out = vec![0.0; n];
        g.throughput(Throughput::Elements((n * BEAMS) as u64));
        for (label, poses) in [("tracked", &tracked), ("global", &global)] {
            for (kind, simd) in [("simd", true), ("scalar", false)] {
                lf.set_simd(simd);
                g.bench_with_input(
                    BenchmarkId::new(format!("{kind}_1thread_{label}"), n),
                    &n,
                    |b, _| {
                        b.iter_custom(|it| {
                            cpu_time(it, || lf.log_likelihood_batch(&scan, poses, &mut out))
                        })
                    },
                );
            }
            lf.set_simd(true);
            g.bench_with_input(
                BenchmarkId::new(format!("simd_rayon_{label}"), n),
                &n,
                |b, _| {
                    b.iter(|| {
                        poses
                            .par_chunks(512)
                            .zip(out.par_chunks_mut(512))
                            .for_each(|(p, o)| lf.log_likelihood_batch(&scan, p, o))
                    })
                },
            );
        }
    }
    g.finish();
}

/// The beam model (Table 6.1 mixture with DDA ray casting on the grid) on the same scan and
/// clouds as `lf_weighting`, for the ns-per-particle-beam comparison. No 100 000 size: at a ray
/// cast per beam one iteration would take about a second.
fn beam_weighting(c: &mut Criterion) {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let params = BeamModelParams {
        max_beams: BEAMS,
        ..BeamModelParams::default()
    };
    let beam = BeamModel::new(Arc::new(map.clone()), mount, params).unwrap();
    let scan = beam.prepare(&pf_support::synth_scan(
        &map, &mount, &truth, 360, 0.0, None,
    ));
    assert_eq!(beam.used_beams(&scan), BEAMS);
    let free = FreeSpace::new(&map).unwrap();
    let mut g = c.benchmark_group("beam_weighting");
    g.sample_size(10);
    for &n in &SIZES[..2] {
        let tracked = cloud(&truth, n, 1);
        let mut rng = filter_rng(2);
        let global: Vec<Pose2> = (0..n).map(|_| free.sample(&mut rng)).collect();
        let mut out = vec![0.0; n];
        g.throughput(Throughput::Elements((n * BEAMS) as u64));
        for (label, poses) in [("tracked", &tracked), ("global", &global)] {
            g.bench_with_input(
                BenchmarkId::new(format!("1thread_{label}"), n),
                &n,
                |b, _| {
                    b.iter_custom(|it| {
                        cpu_time(it, || beam.log_likelihood_batch(&scan, poses, &mut out))
                    })
                },
            );
        }
    }
    g.finish();
}

fn resampling(c: &mut Criterion) {
    let mut g = c.benchmark_group("low_variance_resample");
    g.sample_size(20);
    for &n in &SIZES {
        let poses = cloud(&Pose2::new(0.0, 0.0, 0.0), n, 3);
        let mut rng = filter_rng(4);
        let mut w: Vec<f64> = (0..n).map(|_| pf_support::uniform(&mut rng)).collect();
        let s: f64 = w.iter().sum();
        w.iter_mut().for_each(|v| *v /= s);
        let mut out = Vec::with_capacity(n);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter_custom(|it| {
                cpu_time(it, || {
                    out.clear();
                    low_variance_resample(&poses, &w, n, &mut rng, &mut out);
                })
            })
        });
    }
    g.finish();
}

fn whole_update(c: &mut Criterion) {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let scan = pf_support::synth_scan(&map, &mount, &truth, 360, 0.0, None);
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let u = OdometryControl {
        rot1: 0.02,
        trans: 0.1,
        rot2: -0.01,
    };
    let mut g = c.benchmark_group("whole_update");
    g.sample_size(10);
    for &n in &SIZES {
        for parallel in [false, true] {
            let lf = LikelihoodField::new(&map, mount, lf_params()).unwrap();
            let config = FilterConfig {
                max_particles: n,
                parallel,
                ..FilterConfig::default()
            };
            let mut pf =
                ParticleFilter::new("mcl", config, lf, NoRecovery, None, free.clone(), 5).unwrap();
            let c = 0.3f64 * 0.3;
            pf.initialize_tracking(&truth, &[[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, 0.04]])
                .unwrap();
            let label = if parallel { "rayon" } else { "1thread" };
            g.bench_with_input(BenchmarkId::new(label, n), &n, |b, _| {
                if parallel {
                    b.iter(|| pf.step(&u, &scan, false).unwrap())
                } else {
                    b.iter_custom(|it| {
                        cpu_time(it, || {
                            pf.step(&u, &scan, false).unwrap();
                        })
                    })
                }
            });
        }
    }
    g.finish();
}

fn estimate(c: &mut Criterion) {
    let mut g = c.benchmark_group("dominant_cluster");
    g.sample_size(20);
    for &n in &SIZES {
        let poses = cloud(&Pose2::new(5.0, 4.0, 0.3), n, 6);
        let w = vec![1.0 / n as f64; n];
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter_custom(|it| {
                cpu_time(it, || {
                    std::hint::black_box(dominant_cluster(&poses, &w, &ClusterParams::default()));
                })
            })
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    weighting,
    beam_weighting,
    resampling,
    whole_update,
    estimate
);
criterion_main!(benches);
