//! The people's planner on the Apartment: 1000 seeded start/goal pairs (0.25 m walkers, 0.1 m
//! grid), planned with the octile heuristic alone and with landmark (ALT) bounds, plus what
//! building the landmark tables costs (once per door state and walker radius).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use world::MapSpec;
use world::{Landmarks, NavGrid, plan_path_with};

fn pairs(g: &NavGrid, n: usize) -> Vec<((f64, f64), (f64, f64))> {
    let cells = g.passable_cells(0.4);
    let mut state = 5u64;
    let len = cells.len() as u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % len) as usize
    };
    (0..n)
        .map(|_| {
            let (a, b) = (cells[next()], cells[next()]);
            (g.center(a.0, a.1), g.center(b.0, b.1))
        })
        .collect()
}

fn people_planning(c: &mut Criterion) {
    let spec = MapSpec::apartment();
    let g = NavGrid::build(&spec.static_obstacles(), &spec.extent(), 0.1);
    let r = 0.25;
    let lm = Landmarks::build(&g, r);
    let pairs = pairs(&g, 1000);
    let mut group = c.benchmark_group("people_plan_1000_pairs");
    group.sample_size(10);
    for (name, guide) in [("octile", None), ("landmarks", Some(&lm))] {
        group.bench_function(name, |b| {
            b.iter(|| {
                pairs
                    .iter()
                    .filter_map(|&(a, t)| plan_path_with(&g, guide, a, t, r))
                    .map(|p| p.len())
                    .sum::<usize>()
            })
        });
    }
    group.finish();
    c.bench_function("landmarks_build_apartment", |b| {
        b.iter(|| black_box(Landmarks::build(&g, r)))
    });
}

criterion_group!(benches, people_planning);
criterion_main!(benches);
