//! A map's unknown space: solid for the physics (bodies stop at it, free-space tests and the
//! planners' grid avoid it), transparent for the LiDAR (rays go on to the next real solid),
//! and UNKNOWN (-1) when rasterized. On a map_server file the test writes itself, with all
//! three states, and on the Nav2 warehouse (exact cell counts from the fixtures' README).

use std::path::{Path, PathBuf};

use world::grid::{FREE, OCCUPIED, UNKNOWN};
use world::rapier2d::prelude::*;
use world::ros_map;
use world::{World, WorldConfig};

fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-unknown-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Grid state of the hand-made map at `(col, row)`, rows bottom first: 20 x 10 cells at 0.1 m
/// from (1, 2); an occupied border; columns 1..=8 free; 9..=14 unknown; column 15 occupied;
/// 16..=18 unknown.
fn state(col: usize, row: usize) -> i8 {
    if col == 0 || row == 0 || col == 19 || row == 9 || col == 15 {
        OCCUPIED
    } else if col >= 9 {
        UNKNOWN
    } else {
        FREE
    }
}

/// Writes the hand-made map as map_server files (0 occupied, 205 unknown, 254 free, image row
/// 0 at the top) and returns the YAML's path.
fn write_three_state_map(dir: &Path) -> PathBuf {
    let mut pgm = b"P5\n20 10\n255\n".to_vec();
    for img_row in 0..10 {
        for col in 0..20 {
            pgm.push(match state(col, 9 - img_row) {
                OCCUPIED => 0,
                UNKNOWN => 205,
                _ => 254,
            });
        }
    }
    std::fs::write(dir.join("three.pgm"), pgm).unwrap();
    let yaml = dir.join("three.yaml");
    std::fs::write(
        &yaml,
        "image: three.pgm\nmode: trinary\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    )
    .unwrap();
    yaml
}

fn three_state_world(test: &str) -> (World, PathBuf) {
    let dir = scratch(test);
    let yaml = write_three_state_map(&dir);
    let spec = ros_map::load_spec(&yaml).unwrap();
    (World::new(&spec, WorldConfig::default()).unwrap(), dir)
}

#[test]
fn rasterize_keeps_all_three_states_cell_for_cell() {
    let (w, _) = three_state_world("raster");
    let g = w.rasterize(0.1, &[]).unwrap();
    assert_eq!((g.width, g.height), (20, 10));
    for row in 0..10 {
        for col in 0..20 {
            assert_eq!(
                g.get(col, row),
                Some(state(col, row)),
                "cell ({col}, {row})"
            );
        }
    }
    assert_eq!(
        (g.count(FREE), g.count(UNKNOWN), g.count(OCCUPIED)),
        (64, 72, 64)
    );
}

#[test]
fn lidar_sees_through_unknown_space_to_the_wall_behind_it() {
    let (w, _) = three_state_world("lidar");
    // From the centre of cell (4, 5) east: free to x = 1.9, unknown to x = 2.5, then the
    // occupied column's face (an unknown wall would answer 0.45).
    let r = w.cast_ray(1.45, 2.55, 0.0, 12.0, None).unwrap();
    assert!((r - 1.05).abs() < 1e-5, "{r}");
    // West: the border's face at x = 1.1.
    let r = w
        .cast_ray(1.45, 2.55, std::f64::consts::PI, 12.0, None)
        .unwrap();
    assert!((r - 0.35).abs() < 1e-5, "{r}");
    // A whole scan agrees with the single ray (the edge sweep skips unknown space too).
    let lidar = world::LidarSpec {
        noise: world::LidarNoise::off(),
        ..world::LidarSpec::default()
    };
    let mut rng = <world::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(1);
    let s = w
        .scan(
            world::Pose2::new(1.45, 2.55, 0.0),
            false,
            &lidar,
            None,
            &mut rng,
        )
        .unwrap();
    let ahead = (0..s.ranges.len())
        .find(|&i| s.bearing(i).abs() < 1e-9)
        .expect("a beam straight ahead");
    assert!(
        (s.ranges[ahead] as f64 - 1.05).abs() < 1e-5,
        "{}",
        s.ranges[ahead]
    );
    assert_eq!(w.unknown_colliders().len(), w.spec().unknown_boxes.len());
    assert!(!w.unknown_colliders().is_empty());
}

#[test]
fn bodies_and_planners_treat_unknown_space_as_solid() {
    let (mut w, _) = three_state_world("solid");
    // Free-space tests and the planners' grid: the centre of unknown cell (11, 5) is solid.
    assert!(w.is_free(1.45, 2.55, 0.0));
    assert!(!w.is_free(2.15, 2.55, 0.0));
    let nav = w.nav_grid();
    let (cx, cy) = nav.cell(2.15, 2.55).unwrap();
    assert_eq!(nav.clearance_at(cx, cy), 0.0);
    let (fx, fy) = nav.cell(1.45, 2.55).unwrap();
    assert!(nav.clearance_at(fx, fy) > 0.0);
    // A ball rolling east at 1 m/s for 2 s stops at unknown space's face (x = 1.9).
    let (h, _) = w.physics_mut().insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(1.45, 2.55))
            .linvel(Vector::new(1.0, 0.0)),
        ColliderBuilder::ball(0.1),
    );
    for _ in 0..100 {
        w.step();
    }
    let p = w.body_pose(h).unwrap();
    assert!(
        p.x < 1.9 - 0.1 + 0.02,
        "the ball entered unknown space: {p:?}"
    );
}

#[test]
fn warehouse_rasterizes_to_its_exact_cell_counts() {
    let yaml =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/fixtures/maps/warehouse.yaml");
    if !yaml.is_file() {
        println!("SKIPPED: fixture {} is absent", yaml.display());
        return;
    }
    let spec = ros_map::load_spec(&yaml).unwrap();
    assert_eq!(spec.cell_size, Some(0.03));
    let g = World::new(&spec, WorldConfig::default())
        .unwrap()
        .rasterize(0.03, &[])
        .unwrap();
    assert_eq!((g.width, g.height), (1006, 1674));
    assert_eq!(g.count(OCCUPIED), 30951);
    assert_eq!(g.count(UNKNOWN), 230801);
    assert_eq!(g.count(FREE), 1318485 + 103807);
    assert_eq!(g.data, ros_map::load(&yaml).unwrap().grid.data);
}
