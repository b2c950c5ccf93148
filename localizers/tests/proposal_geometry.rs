//! The proposal's geometric building blocks: the feature transform, the base-frame scan and
//! its local minima, and the injector's fallback.

mod proposal_support;

use std::sync::Arc;

use localizers::PreparedScan;
use localizers::{BaseScan, FeatureTransform, FromSensorConfig, FromSensorInjector};
use localizers::{
    CellState, DistanceField, LaserScan, OccupancyGrid, Pose2, SensorMount, filter_rng,
};
use localizers::{FreeSpace, Injector};
use proposal_support::*;

/// A deterministic scatter of obstacles (LCG), about one cell in `one_in`.
fn scatter(w: usize, h: usize, one_in: u64, seed: u64) -> OccupancyGrid {
    let mut state = seed;
    let cells = (0..w * h)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            if (state >> 33).is_multiple_of(one_in) {
                CellState::Occupied
            } else {
                CellState::Free
            }
        })
        .collect();
    OccupancyGrid::new(w, h, 0.05, 1.0, -2.0, cells).unwrap()
}

#[test]
fn feature_transform_finds_a_nearest_occupied_cell_exactly() {
    for (w, h, one_in, seed) in [(37, 23, 17, 1), (50, 9, 200, 2), (11, 64, 5, 3)] {
        let map = scatter(w, h, one_in, seed);
        let ft = FeatureTransform::new(&map);
        let occupied: Vec<(i64, i64)> = (0..(w * h) as i64)
            .filter(|i| map.cells()[*i as usize] == CellState::Occupied)
            .map(|i| (i % w as i64, i / w as i64))
            .collect();
        let df = DistanceField::new(&map, 100.0);
        for i in 0..w * h {
            let (ix, iy) = ((i % w) as i64, (i / w) as i64);
            let brute = occupied
                .iter()
                .map(|&(ox, oy)| ((ox - ix).pow(2) + (oy - iy).pow(2)) as f64)
                .fold(f64::INFINITY, f64::min)
                .sqrt()
                * 0.05;
            let n = ft.nearest(i).expect("map has obstacles");
            assert_eq!(
                map.cells()[n],
                CellState::Occupied,
                "cell {i} -> {n} not occupied"
            );
            assert!(
                (ft.distance(i) - brute).abs() < 1e-12,
                "cell {i}: {} vs {brute}",
                ft.distance(i)
            );
            assert!((df.distances()[i] as f64 - brute).abs() < 1e-5);
        }
    }
}

#[test]
fn feature_transform_of_an_empty_map_has_no_nearest() {
    let map = OccupancyGrid::new(4, 3, 0.1, 0.0, 0.0, vec![CellState::Free; 12]).unwrap();
    let ft = FeatureTransform::new(&map);
    assert_eq!(ft.nearest(5), None);
    assert_eq!(ft.distance(5), f64::INFINITY);
}

#[test]
fn base_scan_applies_the_mount_and_finds_local_minima() {
    // Eight beams 45 degrees apart from a sensor 0.2 m ahead of the base, upright.
    let scan = LaserScan {
        angle_min: 0.0,
        angle_increment: std::f64::consts::FRAC_PI_4,
        range_min: 0.1,
        range_max: 10.0,
        ranges: vec![2.0, 1.0, 3.0, 3.0, 0.5, 4.0, f32::INFINITY, 1.5],
    };
    let mount = SensorMount {
        pose: Pose2::new(0.2, 0.0, 0.0),
        inverted: false,
    };
    let b = BaseScan::new(&scan, &mount);
    assert!(b.wraps);
    assert_eq!(b.beams.len(), 7); // the infinite reading is dropped
    let last = b.beams[6];
    assert_eq!(last.index, 7);
    // Beam 7 at 315 degrees, 1.5 m: (0.2 + 1.5 cos 315, 1.5 sin 315).
    assert!((last.x - (0.2 + 1.5 * 0.5f64.sqrt())).abs() < 1e-12);
    assert!((last.y + 1.5 * 0.5f64.sqrt()).abs() < 1e-12);
    // Ranges in valid order: [2, 1, 3, 3, 0.5, 4, 1.5]; with a half-window of 1 and wrap, the
    // minima are 0.5 (position 4) and 1 (position 1); 1.5 at position 6 has neighbour 2 on its
    // right after the wrap and 4 on its left, so it is a minimum too.
    assert_eq!(b.local_minima(1, 100.0, 10), vec![4, 1, 6]);
    assert_eq!(b.local_minima(1, 100.0, 2), vec![4, 1]);
    // With an occlusion jump of 0.3 m a much shorter neighbour is an occluder, not a rival:
    // 2.0 (both neighbours 1.5 and 1.0 are occluders), 3.0 at position 2 (left 1.0 occludes,
    // right 3.0 ties and goes to the first) and 4.0 (0.5 and 1.5 occlude) become minima too.
    assert_eq!(b.local_minima(1, 0.3, 10), vec![4, 1, 6, 0, 2, 5]);
    // An inverted mount mirrors the bearings: beam 2 (90 deg) points at -90 deg in the base.
    let inv = BaseScan::new(
        &scan,
        &SensorMount {
            pose: Pose2::new(0.0, 0.0, 0.0),
            inverted: true,
        },
    );
    assert!((inv.beams[2].bearing + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert!((inv.beams[2].y + 3.0).abs() < 1e-6);
    // The filter's prepared scan gives the same beams for the selected readings.
    let from_prepared = BaseScan::from_prepared(&PreparedScan::new(&scan, &mount, 8));
    assert_eq!(from_prepared.beams.len(), 7);
    assert!(from_prepared.wraps);
    for (a, c) in from_prepared.beams.iter().zip(&b.beams) {
        assert_eq!(a.index, c.index);
        assert!((a.x - c.x).abs() < 1e-12 && (a.y - c.y).abs() < 1e-12);
    }
}

#[test]
fn injector_delivers_the_count_and_falls_back_to_uniform() {
    let map = Arc::new(twin_rooms());
    let mount = front_mount();
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let mut injector =
        FromSensorInjector::new(&map, 12.0, FromSensorConfig::default(), free).unwrap();
    let truth = Pose2::new(2.0, 1.8, 0.7);
    let scan = synth_scan(&map, &truth, &mount, 360);
    let prepared = PreparedScan::new(&scan, &mount, 60);
    let mut out = Vec::new();
    let mut rng = filter_rng(9);
    injector.inject(25, &prepared, &mut rng, &mut out);
    assert_eq!(out.len(), 25);
    assert_eq!(injector.last_counts(), (25, 0));
    // A scan with no return: every pose comes from the uniform fallback.
    let mut blind = scan.clone();
    blind.ranges.iter_mut().for_each(|r| *r = f32::INFINITY);
    let prepared = PreparedScan::new(&blind, &mount, 60);
    out.clear();
    injector.inject(7, &prepared, &mut rng, &mut out);
    assert_eq!(out.len(), 7);
    assert_eq!(injector.last_counts(), (0, 7));
    assert!(
        out.iter()
            .all(|p| map.state_at(p.x, p.y) == CellState::Free)
    );
}
