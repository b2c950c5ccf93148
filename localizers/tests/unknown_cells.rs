//! The three cell states of a map file, with Nav2's meaning: the likelihood field measures
//! distances to OCCUPIED cells only, particles are drawn and live in FREE cells only (global
//! initialization, injection), and the grid ray cast of the beam model goes through UNKNOWN
//! cells to the occupied one behind them. One hand-made grid proves each, with exact numbers.

use std::sync::Arc;

use localizers::{
    CellState, DistanceField, FreeSpace, Initialization, LocalizerSpec, OccupancyGrid, Pose2,
    SensorMount, UniformFree, build, cast, filter_rng,
};
use localizers::{Injector, LaserScan, PreparedScan};

/// 30 x 20 cells at 0.1 m, origin (0, 0): a one-cell occupied border; columns 1..=14 free;
/// columns 15..=28 unknown except an occupied column 25 standing inside the unknown part.
fn three_state_map() -> OccupancyGrid {
    let (w, h) = (30usize, 20usize);
    let cells = (0..w * h)
        .map(|i| {
            let (ix, iy) = (i % w, i / w);
            if ix == 0 || iy == 0 || ix == w - 1 || iy == h - 1 || ix == 25 {
                CellState::Occupied
            } else if ix >= 15 {
                CellState::Unknown
            } else {
                CellState::Free
            }
        })
        .collect();
    OccupancyGrid::new(w, h, 0.1, 0.0, 0.0, cells).unwrap()
}

const FREE_CELLS: usize = 14 * 18;

#[test]
fn the_map_has_the_states_it_was_given() {
    let m = three_state_map();
    let count = |s| m.cells().iter().filter(|c| **c == s).count();
    assert_eq!(count(CellState::Free), FREE_CELLS);
    assert_eq!(count(CellState::Unknown), 13 * 18);
    assert_eq!(count(CellState::Occupied), 30 * 20 - FREE_CELLS - 13 * 18);
    assert_eq!(m.free_cells().len(), FREE_CELLS);
}

#[test]
fn likelihood_field_distances_are_to_occupied_cells_only() {
    let m = three_state_map();
    let df = DistanceField::new(&m, 2.0);
    // Free cell (14, 9), right beside the unknown columns: the nearest OCCUPIED cell is the
    // bottom border, 9 cells down (an unknown neighbour would make it 0.1 m).
    assert!((df.distance_at(1.45, 0.95) - 0.9).abs() < 1e-6);
    // Unknown cell (20, 10): the occupied column 25 is 5 cells away.
    assert!((df.distance_at(2.05, 1.05) - 0.5).abs() < 1e-6);
    // Unknown cell (15, 10): the border below and above is 10 / 9 cells away, column 25 ten.
    assert!((df.distance_at(1.55, 1.05) - 0.9).abs() < 1e-6);
}

#[test]
fn grid_ray_cast_passes_unknown_cells_and_stops_at_occupied_ones() {
    let m = three_state_map();
    // From (1.05, 1.05) east: free to x = 1.5, unknown to x = 2.5, then column 25's face.
    let r = cast(&m, 1.05, 1.05, 0.0, 10.0).unwrap();
    assert!((r - 1.45).abs() < 1e-9, "{r}");
    // Starting inside unknown space is no hit either.
    let r = cast(&m, 1.75, 1.05, 0.0, 10.0).unwrap();
    assert!((r - 0.75).abs() < 1e-9, "{r}");
}

fn in_free(m: &OccupancyGrid, p: &Pose2) -> bool {
    m.state_at(p.x, p.y) == CellState::Free
}

#[test]
fn uniform_samples_and_injections_land_in_free_cells_only() {
    let m = three_state_map();
    let free = Arc::new(FreeSpace::new(&m).unwrap());
    assert_eq!(free.len(), FREE_CELLS);
    let mut rng = filter_rng(7);
    for _ in 0..20_000 {
        let p = free.sample(&mut rng);
        assert!(in_free(&m, &p), "{p:?}");
    }
    let mut inj = UniformFree::new(free);
    let scan = LaserScan {
        angle_min: 0.0,
        angle_increment: 0.1,
        range_min: 0.1,
        range_max: 5.0,
        ranges: vec![1.0; 4],
    };
    let prepared = PreparedScan::new(&scan, &SensorMount::default(), 4);
    let mut out = Vec::new();
    inj.inject(5_000, &prepared, &mut rng, &mut out);
    assert_eq!(out.len(), 5_000);
    assert!(out.iter().all(|p| in_free(&m, p)));
}

#[test]
fn every_localizer_starts_global_localization_in_free_cells_only() {
    let map = Arc::new(three_state_map());
    for text in [
        r#"{"type": "mcl", "max_particles": 3000}"#,
        r#"{"type": "amcl", "max_particles": 3000, "min_particles": 300}"#,
        r#"{"type": "amcl", "max_particles": 3000, "injector": "from_sensor"}"#,
        r#"{"type": "mixture_mcl", "max_particles": 3000}"#,
        r#"{"type": "grid"}"#,
    ] {
        let spec: LocalizerSpec = serde_json::from_str(text).unwrap();
        let mut loc = build(&spec, map.clone(), SensorMount::default(), 3).unwrap();
        loc.initialize(&Initialization::Global).unwrap();
        let particles = loc.particles().expect("a particle or cell belief");
        let live: Vec<_> = particles.iter().filter(|p| p.weight > 0.0).collect();
        assert!(!live.is_empty(), "{text}");
        for p in live {
            assert!(in_free(&map, &p.pose), "{text}: {:?}", p.pose);
        }
    }
}
