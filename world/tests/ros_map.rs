//! ROS map_server export and import: round trip, the real Nav2 fixtures, and bad input.

use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

use world::grid::{FREE, OCCUPIED, UNKNOWN};
use world::ros_map::{self, UnknownCells};
use world::{MapSpec, World, WorldConfig};

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../shared/fixtures/maps");

fn fixtures() -> Option<PathBuf> {
    let p = Path::new(FIXTURES);
    if p.is_dir() {
        Some(p.to_path_buf())
    } else {
        println!("SKIPPED: fixture directory {FIXTURES} is absent");
        None
    }
}

fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-world-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn apartment_export_import_round_trip() {
    let w = World::apartment();
    let grid = w.rasterize(0.05, &[("room_b".into(), false)]).unwrap();
    assert_eq!((grid.width, grid.height), (242, 182)); // 12.1 m x 9.1 m at 5 cm
    let dir = scratch("round_trip");
    let (yaml, pgm) = ros_map::export(&grid, &dir, "apartment").unwrap();
    // The PGM is exactly header + one byte per cell, row 0 at the TOP.
    let bytes = std::fs::read(&pgm).unwrap();
    let header = b"P5\n242 182\n255\n";
    assert_eq!(&bytes[..header.len()], header);
    assert_eq!(bytes.len(), header.len() + 242 * 182);
    let px = |col: usize, img_row: usize| bytes[header.len() + img_row * 242 + col];
    // Image row 0 is the grid's top row (y 9.0..9.05: the outer wall). Image row 3 is grid
    // row 178 (y 8.85..8.90): free floor in room A at x = 0.5 (col 11), bed A at x = 2.0 (col 41).
    assert_eq!(px(11, 0), ros_map::OCCUPIED_PIXEL);
    assert_eq!(px(11, 3), ros_map::FREE_PIXEL);
    assert_eq!(px(41, 3), ros_map::OCCUPIED_PIXEL);
    let text = std::fs::read_to_string(&yaml).unwrap();
    assert!(
        text.contains("occupied_thresh: 0.65")
            && text.contains("free_thresh: 0.196")
            && text.contains("mode: trinary")
    );

    let back = ros_map::load(&yaml).unwrap();
    assert_eq!(back.grid, grid, "grid survives YAML + PGM");

    // The imported map as a world: same occupied cells, and the same hand-computed ray.
    let spec = back.to_map_spec("apartment_import", UnknownCells::Solid);
    assert!(
        spec.boxes.len() < grid.count(OCCUPIED) / 10,
        "{} boxes",
        spec.boxes.len()
    );
    let w2 = World::new(&spec, WorldConfig::default()).unwrap();
    assert_eq!(w2.rasterize(0.05, &[]).unwrap().data, grid.data);
    // Door closed at export: from (6, 4.75) straight up hits the door face at y = 5.45.
    let r = w2.cast_ray(6.0, 4.75, FRAC_PI_2, 12.0, None).unwrap();
    assert!((r - 0.70).abs() < 1e-4, "{r}");
    // Along the corridor to the east wall's face.
    let r = w2.cast_ray(6.0, 4.75, 0.0, 12.0, None).unwrap();
    assert!((r - 5.95).abs() < 1e-4, "{r}");
}

#[test]
fn tb3_sandbox_loads_with_the_map_server_thresholds() {
    let Some(dir) = fixtures() else { return };
    let m = ros_map::load(dir.join("tb3_sandbox.yaml")).unwrap();
    assert_eq!((m.grid.width, m.grid.height), (384, 384));
    assert_eq!(m.grid.resolution, 0.05);
    assert_eq!(
        (m.grid.origin.x, m.grid.origin.y, m.grid.origin.yaw),
        (-10.0, -10.0, 0.0)
    );
    // Count from the raw bytes independently: occupied iff 1 - p/255 > 0.65, free iff < 0.196.
    let raw = std::fs::read(dir.join("tb3_sandbox.pgm")).unwrap();
    let pixels = &raw[raw.len() - 384 * 384..];
    let occ = pixels
        .iter()
        .filter(|&&p| 1.0 - p as f64 / 255.0 > 0.65)
        .count();
    let free = pixels
        .iter()
        .filter(|&&p| 1.0 - p as f64 / 255.0 < 0.196)
        .count();
    assert_eq!(m.grid.count(OCCUPIED), occ);
    assert_eq!(m.grid.count(FREE), free);
    assert_eq!(m.grid.count(UNKNOWN), 384 * 384 - occ - free);
    println!("tb3_sandbox: {occ} occupied, {free} free pixels");
    assert!(occ > 500 && free > 5000);
    // Row order: the image's first row is the grid's top row.
    let top_left_pixel = pixels[0];
    let expect = if 1.0 - top_left_pixel as f64 / 255.0 > 0.65 {
        OCCUPIED
    } else if 1.0 - (top_left_pixel as f64) / 255.0 < 0.196 {
        FREE
    } else {
        UNKNOWN
    };
    assert_eq!(m.grid.get(0, 383), Some(expect));
    // As a world: the occupied cells are exactly the colliders' footprint.
    let spec = m.to_map_spec("tb3_sandbox", UnknownCells::Open);
    let w = World::new(&spec, WorldConfig::default()).unwrap();
    let g = w.rasterize(0.05, &[]).unwrap();
    assert_eq!(g.count(OCCUPIED), occ);
    for (a, b) in g.data.iter().zip(&m.grid.data) {
        assert_eq!(*a == OCCUPIED, *b == OCCUPIED);
    }
    println!(
        "tb3_sandbox: {occ} occupied cells merged into {} boxes",
        spec.boxes.len()
    );
    // Unknown cells as unknown space (the default of load_spec): the raster is the file's
    // grid, all three states, cell for cell.
    let solid = ros_map::load_spec(dir.join("tb3_sandbox.yaml")).unwrap();
    let g = World::new(&solid, WorldConfig::default())
        .unwrap()
        .rasterize(0.05, &[])
        .unwrap();
    assert_eq!(g.data, m.grid.data);
    println!(
        "tb3_sandbox with unknown space: {} boxes, {} unknown boxes",
        solid.boxes.len(),
        solid.unknown_boxes.len()
    );
    // And people are only placed on the map's free floor.
    let mut w = World::new(
        &solid,
        WorldConfig {
            seed: 1,
            ..WorldConfig::default()
        },
    )
    .unwrap();
    let crowd = world::people::CrowdSpec {
        count: 5,
        radius: 0.2,
        speed: 1.0,
        pause: [0.0, 1.0],
        keep_clear: vec![],
    };
    w.add_crowd(&crowd).unwrap();
    for p in w.people() {
        let (cx, cy) = m.grid.world_to_cell(p.x, p.y).unwrap();
        assert_eq!(
            m.grid.get(cx, cy),
            Some(FREE),
            "person at ({}, {})",
            p.x,
            p.y
        );
    }
}

#[test]
fn depot_free_thresh_makes_grey_205_free() {
    let Some(dir) = fixtures() else { return };
    let m = ros_map::load(dir.join("depot.yaml")).unwrap();
    assert_eq!((m.grid.width, m.grid.height), (604, 307));
    let raw = std::fs::read(dir.join("depot.pgm")).unwrap();
    let pixels = &raw[raw.len() - 604 * 307..];
    let n205 = pixels.iter().filter(|&&p| p == 205).count();
    assert!(n205 > 0, "the fixture has grey 205 pixels");
    // occ(205) = 0.196 < 0.25: free, so no cell is unknown unless its pixel is in (0.25, 0.65].
    let unknown = pixels
        .iter()
        .filter(|&&p| (0.25..=0.65).contains(&(1.0 - p as f64 / 255.0)))
        .count();
    assert_eq!(m.grid.count(UNKNOWN), unknown);
    assert!(
        World::new(
            &m.to_map_spec("depot", UnknownCells::Solid),
            WorldConfig::default()
        )
        .is_ok()
    );
}

#[test]
fn yawed_png_origin_is_rotated_into_the_world() {
    let Some(dir) = fixtures() else { return };
    let m = ros_map::load(dir.join("edge/testmap.yaml")).unwrap();
    assert_eq!((m.grid.width, m.grid.height), (10, 10));
    assert_eq!(m.grid.origin.yaw, 1.0);
    // The PNG (white 255) and the PGM next to it (white 254) draw the same black cells.
    let pgm = ros_map::read_image(&dir.join("edge/testmap.pgm")).unwrap();
    let png = ros_map::read_image(&dir.join("edge/testmap.png")).unwrap();
    let black = |g: &ros_map::Gray| g.pixels.iter().map(|&p| p == 0).collect::<Vec<_>>();
    assert_eq!(black(&pgm), black(&png));
    assert!(png.pixels.iter().all(|&p| p == 0 || p == 255));
    let spec = m.to_map_spec("testmap", UnknownCells::Solid);
    let w = World::new(&spec, WorldConfig::default()).unwrap();
    let mut occupied = 0;
    for cy in 0..10 {
        for cx in 0..10 {
            // Every cell centre, rotated by yaw about the origin, is inside a collider iff the
            // cell is occupied.
            let (x, y) = m.grid.cell_center(cx, cy);
            let solid = !w.is_free(x, y, 0.0);
            assert_eq!(
                solid,
                m.grid.is_occupied(cx, cy),
                "cell ({cx}, {cy}) at ({x:.3}, {y:.3})"
            );
            occupied += usize::from(solid);
        }
    }
    assert!(occupied > 0);
}

#[test]
fn missing_image_names_the_file() {
    let Some(dir) = fixtures() else { return };
    let err = ros_map::load(dir.join("bad/empty_room.yaml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("empty_room.yaml")
            && err.contains("empty.pgm")
            && err.contains("does not exist"),
        "{err}"
    );
}

#[test]
fn pgm_whose_size_disagrees_with_its_header_is_refused() {
    let dir = scratch("short_pgm");
    let mut bytes = b"P5\n4 3\n255\n".to_vec();
    bytes.extend_from_slice(&[254; 11]); // 12 needed
    std::fs::write(dir.join("short.pgm"), &bytes).unwrap();
    std::fs::write(dir.join("short.yaml"), "image: short.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n").unwrap();
    let err = ros_map::load(dir.join("short.yaml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("short.pgm") && err.contains("4 x 3") && err.contains("11"),
        "{err}"
    );
    // One byte too many is just as wrong.
    bytes.extend_from_slice(&[254; 2]);
    std::fs::write(dir.join("short.pgm"), &bytes).unwrap();
    assert!(ros_map::load(dir.join("short.yaml")).is_err());
}

#[test]
fn bad_ros_yaml_is_refused() {
    let dir = scratch("bad_yaml");
    std::fs::write(dir.join("m.pgm"), b"P5\n1 1\n255\n\xfe").unwrap();
    let cases = [
        ("resolution: 0\n", "resolution"),
        ("resolution: -0.05\n", "resolution"),
        ("resolution: 0.05\ncolour: red\n", "colour"),
    ];
    for (extra, needle) in cases {
        let text = format!(
            "image: m.pgm\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n{extra}"
        );
        std::fs::write(dir.join("m.yaml"), text).unwrap();
        let err = ros_map::load(dir.join("m.yaml")).unwrap_err().to_string();
        assert!(err.contains("m.yaml") && err.contains(needle), "{err}");
    }
}

#[test]
fn any_map_file_reader_tells_formats_apart() {
    let Some(dir) = fixtures() else { return };
    let spec = MapSpec::from_any_file(dir.join("tb3_sandbox.yaml")).unwrap();
    assert_eq!(spec.name, "tb3_sandbox");
    let own = scratch("any");
    std::fs::write(own.join("apt.yaml"), MapSpec::apartment_yaml()).unwrap();
    assert_eq!(
        MapSpec::from_any_file(own.join("apt.yaml")).unwrap(),
        MapSpec::apartment()
    );
}
