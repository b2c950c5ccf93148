//! The map format: the embedded Apartment is exactly the specified geometry, and bad files are
//! refused with errors naming the file, the item and what was expected.

use std::path::PathBuf;

use world::{MapSpec, Rect, World};

#[test]
fn the_apartment_file_has_the_issue_geometry() {
    let m = MapSpec::apartment();
    assert_eq!(m.wall_thickness, 0.10);
    assert_eq!(m.default_friction, 0.8);
    let b = |id: &str| {
        m.boxes
            .iter()
            .find(|b| b.id == id)
            .unwrap_or_else(|| panic!("{id}"))
            .rect
    };
    assert_eq!(b("bed_a"), Rect::new(1.2, 7.0, 2.8, 8.95));
    assert_eq!(b("bed_c"), Rect::new(9.2, 7.0, 10.8, 8.95));
    assert_eq!(b("fridge"), Rect::new(11.3, 3.0, 11.95, 3.95));
    assert_eq!(m.boxes.len(), 15);
    assert_eq!(m.doors.len(), 1);
    assert_eq!(m.doors[0].rect, Rect::new(5.55, 5.45, 6.45, 5.55));
    assert_eq!(m.friction_zones[0].rect, Rect::new(8.0, 1.0, 11.0, 1.7));
    assert_eq!(m.friction_zones[0].friction, 0.2);
    assert_eq!(m.extent(), Rect::new(-0.05, -0.05, 12.05, 9.05));
    // The doorways are gaps in the y = 5.5 wall: probe just inside each gap and just outside.
    let w = World::apartment();
    for (x, free) in [
        (1.45, false),
        (1.55, true),
        (2.35, true),
        (2.45, false),
        (5.5, false),
        (6.0, true),
        (9.55, false),
        (9.65, true),
        (10.45, true),
        (10.55, false),
        (2.9, false),
        (3.1, true),
        (4.4, true),
        (4.6, false),
    ] {
        let y = if (2.8..4.7).contains(&x) { 4.0 } else { 5.5 };
        assert_eq!(w.is_free(x, y, 0.0), free, "({x}, {y})");
    }
    // Partial wall x = 7.5 ends at y = 2.6.
    assert!(!w.is_free(7.5, 2.55, 0.0) && w.is_free(7.5, 2.65, 0.0));
    // Serialising and re-reading gives the same map.
    assert_eq!(
        MapSpec::from_yaml_str(&m.to_yaml_string().unwrap(), "<round trip>").unwrap(),
        m
    );
}

fn write(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("locbench-world-{}-mapfile", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn refused(name: &str, body: &str, needles: &[&str]) {
    let path = write(name, &format!("name: t\n{body}"));
    let err = MapSpec::from_yaml_file(&path).unwrap_err().to_string();
    println!("{err}");
    assert!(err.contains(name), "error must name the file: {err}");
    for n in needles {
        assert!(
            err.contains(n),
            "error for {name} must mention {n:?}: {err}"
        );
    }
}

#[test]
fn bad_map_files_are_refused_with_file_item_and_expectation() {
    refused(
        "zero_wall.yaml",
        "walls:\n  - {id: w1, from: [1, 1], to: [1, 1]}\n",
        &["walls[0]", "w1", "non-zero length"],
    );
    refused(
        "x1_lt_x0.yaml",
        "boxes:\n  - {id: bed, box: [3, 0, 1, 1]}\n",
        &["boxes[0]", "bed", "x1 > x0"],
    );
    refused(
        "y1_lt_y0.yaml",
        "boxes:\n  - {id: bed, box: [0, 3, 1, 1]}\n",
        &["boxes[0]", "y1 > y0"],
    );
    refused(
        "dup_doors.yaml",
        "doors:\n  - {id: d, box: [0, 0, 1, 1], open: true}\n  - {id: d, box: [2, 0, 3, 1], open: false}\n",
        &["doors[1]", "\"d\"", "unique"],
    );
    refused(
        "nan.yaml",
        "boxes:\n  - {id: b, box: [0, .nan, 1, 1]}\n",
        &["boxes[0]", "finite"],
    );
    refused(
        "nan_wall.yaml",
        "walls:\n  - {from: [0, 0], to: [.nan, 1]}\n",
        &["walls[0]", "finite"],
    );
    refused(
        "thick.yaml",
        "wall_thickness: 0\n",
        &["wall_thickness", "> 0"],
    );
    refused(
        "friction.yaml",
        "friction_zones:\n  - {id: z, box: [0, 0, 1, 1], friction: -0.1}\n",
        &["friction_zones[0]", ">= 0"],
    );
    refused("unknown_key.yaml", "colour: red\n", &["colour"]);
    refused(
        "unknown_box_key.yaml",
        "boxes:\n  - {id: b, box: [0, 0, 1, 1], height: 2}\n",
        &["height"],
    );
    refused(
        "wrong_type.yaml",
        "boxes:\n  - {id: b, box: [0, 0, 1]}\n",
        &["box"],
    );
    let missing = std::env::temp_dir().join("locbench-no-such-map.yaml");
    let err = MapSpec::from_yaml_file(&missing).unwrap_err().to_string();
    assert!(err.contains("locbench-no-such-map.yaml"), "{err}");
}

#[test]
fn rasterize_refuses_bad_resolution_and_unknown_doors() {
    let w = World::apartment();
    for r in [0.0, -0.05, f64::NAN] {
        let err = w.rasterize(r, &[]).unwrap_err().to_string();
        assert!(err.contains("resolution"), "{err}");
    }
    let err = w
        .rasterize(0.05, &[("room_z".into(), false)])
        .unwrap_err()
        .to_string();
    assert!(err.contains("room_z") && err.contains("room_b"), "{err}");
}
