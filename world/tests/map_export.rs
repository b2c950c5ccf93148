//! `map export` of imported maps: import -> export -> import is exact for free, occupied and
//! unknown (a map the test writes, and the Nav2 fixtures tb3_sandbox and warehouse when
//! present); another cell size resamples by the documented rule and names the files after it.

use std::path::{Path, PathBuf};

use world::commands::{ExportRequest, map_export};
use world::grid::{FREE, OCCUPIED, UNKNOWN};
use world::ros_map;

fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-export-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn fixture(name: &str) -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../shared/fixtures/maps")
        .join(name);
    if p.is_file() {
        Some(p)
    } else {
        println!("SKIPPED: fixture {} is absent", p.display());
        None
    }
}

/// The map written top row first: `#` 0 (occupied), `?` 205 (unknown), `.` 254 (free).
const SMALL: [&str; 4] = ["######", "#..??#", "#.#?.#", "######"];

/// `rows` as `dir/stem.yaml` + `.pgm` at 0.05 m (rows top first, as [`SMALL`]); returns the
/// YAML.
fn write_map(dir: &Path, stem: &str, rows: &[&str]) -> PathBuf {
    let mut pgm = format!("P5\n{} {}\n255\n", rows[0].len(), rows.len()).into_bytes();
    for row in rows {
        pgm.extend(row.bytes().map(|b| match b {
            b'#' => 0u8,
            b'?' => 205,
            _ => 254,
        }));
    }
    std::fs::write(dir.join(format!("{stem}.pgm")), pgm).unwrap();
    let yaml = dir.join(format!("{stem}.yaml"));
    std::fs::write(
        &yaml,
        format!("image: {stem}.pgm\nresolution: 0.05\norigin: [-0.5, 0.25, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"),
    )
    .unwrap();
    yaml
}

fn request(map: &Path, out: &Path, resolution: Option<f64>) -> ExportRequest {
    ExportRequest {
        map: Some(map.to_path_buf()),
        image_dir: None,
        out_dir: out.to_path_buf(),
        resolution,
        doors: Vec::new(),
    }
}

/// Import, export at the map's own cell size, import again: the same grid, cell for cell.
fn assert_round_trip(yaml: &Path, test: &str) -> world::OccupancyGrid {
    let first = ros_map::load(yaml).unwrap();
    let out = scratch(test);
    let e = map_export(&request(yaml, &out, None)).unwrap();
    assert_eq!(e.resampled_from, None);
    let stem = yaml.file_stem().unwrap().to_string_lossy().into_owned();
    assert_eq!(e.yaml, out.join(format!("{stem}.yaml")));
    let back = ros_map::load(&e.yaml).unwrap();
    assert_eq!(back.grid, first.grid, "{test}: the grid survives export");
    first.grid
}

#[test]
fn a_small_three_state_map_round_trips_exactly() {
    let dir = scratch("small_src");
    let g = assert_round_trip(&write_map(&dir, "small", &SMALL), "small");
    assert_eq!(
        (g.count(OCCUPIED), g.count(UNKNOWN), g.count(FREE)),
        (17, 3, 4)
    );
    // The exported pixels are map_saver's: 205 for unknown.
    let out = scratch("small_px");
    let e = map_export(&request(&write_map(&dir, "small", &SMALL), &out, None)).unwrap();
    let bytes = std::fs::read(&e.pgm).unwrap();
    let px = &bytes[bytes.len() - 24..];
    assert_eq!(&px[6..12], &[0, 254, 254, 205, 205, 0]);
}

#[test]
fn tb3_sandbox_and_warehouse_round_trip_exactly() {
    if let Some(yaml) = fixture("tb3_sandbox.yaml") {
        let g = assert_round_trip(&yaml, "tb3");
        assert!(g.count(UNKNOWN) > 0 && g.count(FREE) > 0 && g.count(OCCUPIED) > 0);
    }
    if let Some(yaml) = fixture("warehouse.yaml") {
        let g = assert_round_trip(&yaml, "warehouse");
        assert_eq!(g.count(OCCUPIED), 30951);
        assert_eq!(g.count(UNKNOWN), 230801);
        assert_eq!(g.count(FREE), 1318485 + 103807);
    }
}

#[test]
fn another_cell_size_resamples_and_names_the_files_after_it() {
    let dir = scratch("resample_src");
    // 2 x 2 blocks at 0.10 m: 3 free + 1 unknown; one wall cell; a free-unknown tie; 1 free.
    let yaml = write_map(&dir, "small", &[".?#.?.??", "....?.?."]);
    let out = scratch("resample");
    let e = map_export(&request(&yaml, &out, Some(0.1))).unwrap();
    assert_eq!(e.resampled_from, Some(0.05));
    assert_eq!(e.resolution, 0.1);
    assert_eq!(e.yaml, out.join("small_0.10m.yaml"));
    assert_eq!(e.pgm, out.join("small_0.10m.pgm"));
    let text = std::fs::read_to_string(&e.yaml).unwrap();
    assert!(text.starts_with("image: small_0.10m.pgm\n"), "{text}");
    let g = ros_map::load(&e.yaml).unwrap().grid;
    assert_eq!((g.width, g.height, g.resolution), (4, 1, 0.1));
    assert_eq!(g.data, vec![FREE, OCCUPIED, UNKNOWN, UNKNOWN]);
    // An odd size keeps its digits.
    let e = map_export(&request(&yaml, &out, Some(0.025))).unwrap();
    assert_eq!(e.yaml, out.join("small_0.025m.yaml"));
    // The Apartment has no cell size of its own: named as before at any resolution.
    let e = map_export(&ExportRequest {
        map: None,
        resolution: Some(0.1),
        ..request(&yaml, &out, None)
    })
    .unwrap();
    assert_eq!(
        (e.yaml, e.resampled_from),
        (out.join("apartment.yaml"), None)
    );
}
