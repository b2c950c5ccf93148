//! Rooms A and C: exact mirror images about x = 6 (on the grid and in noise-free scans), and
//! translates of each other except for the doorway, which is 10 cm further east in C.

use rand::{RngExt, SeedableRng};
use world::grid::OccupancyGrid;
use world::{LidarSpec, Pose2, World, Xoshiro256PlusPlus};

const RES: f64 = 0.05;

fn grid() -> OccupancyGrid {
    let g = World::apartment().rasterize(RES, &[]).unwrap();
    // Extent -0.05..12.05 x -0.05..9.05: symmetric about x = 6.
    assert_eq!((g.width, g.height), (242, 182));
    assert_eq!((g.origin.x, g.origin.y), (-0.05, -0.05));
    g
}

fn col(x: f64) -> usize {
    ((x + 0.05) / RES).round() as usize
}

/// Rows covering y in [5.45, 9.05]: the bedrooms band including their walls.
fn bedroom_rows() -> std::ops::Range<usize> {
    col(5.45)..182
}

#[test]
fn rooms_a_and_c_are_mirror_images_on_the_grid() {
    let g = grid();
    // Room A with its walls: x in [-0.05, 4.05] -> columns 0..82; mirrored column 241 - c.
    let mut occupied = 0;
    for row in bedroom_rows() {
        for c in 0..col(4.05) {
            let a = g.get(c, row).unwrap();
            let m = g.get(241 - c, row).unwrap();
            assert_eq!(a, m, "cell ({c}, {row}) vs mirrored ({}, {row})", 241 - c);
            occupied += usize::from(g.is_occupied(c, row));
        }
    }
    assert!(
        occupied > 1000,
        "the band holds walls, beds and desks: {occupied}"
    );
    // And the flat as a whole is NOT symmetric (room B, living room, kitchen differ).
    let asym = (0..182)
        .flat_map(|r| (0..121).map(move |c| (c, r)))
        .filter(|&(c, r)| g.get(c, r) != g.get(241 - c, r))
        .count();
    assert!(asym > 500, "{asym}");
}

#[test]
fn rooms_a_and_c_differ_by_translation_only_at_the_doorway() {
    let g = grid();
    let shift = col(8.0) - col(0.0); // 160 columns = 8 m
    let mut diffs = Vec::new();
    for row in bedroom_rows() {
        for c in 0..col(4.05) {
            if g.get(c, row) != g.get(c + shift, row) {
                diffs.push((c + shift, row));
            }
        }
    }
    // C's doorway is (9.6, 10.5), A's shifted by 8 m is (9.5, 10.4): the cells in x [9.5, 9.6)
    // and [10.4, 10.5) of the wall rows y [5.45, 5.55) differ, nothing else.
    let mut expected = Vec::new();
    for row in col(5.45)..col(5.55) {
        for c in (col(9.5)..col(9.6)).chain(col(10.4)..col(10.5)) {
            expected.push((c, row));
        }
    }
    diffs.sort_unstable();
    expected.sort_unstable();
    assert_eq!(expected.len(), 8);
    assert_eq!(diffs, expected);
}

/// The closed region of room A (walls included) and its mirror.
fn in_room_a(x: f64, y: f64) -> bool {
    x <= 4.05 + 1e-3 && y >= 5.45 - 1e-3
}

#[test]
fn noise_free_scans_from_mirrored_poses_agree_beam_for_beam() {
    let w = World::apartment();
    let spec = LidarSpec::default();
    let mut pick = Xoshiro256PlusPlus::seed_from_u64(2024);
    let mut scan_rng = Xoshiro256PlusPlus::seed_from_u64(0);
    let mut compared = 0;
    let mut poses = 0;
    while poses < 20 {
        let (x, y) = (pick.random_range(0.2..3.8), pick.random_range(5.7..8.8));
        if !w.is_free(x, y, 0.1) {
            continue;
        }
        poses += 1;
        let yaw = pick.random_range(-3.1..3.1);
        let a = w
            .scan(Pose2::new(x, y, yaw), false, &spec, None, &mut scan_rng)
            .unwrap();
        let c = w
            .scan(
                Pose2::new(12.0 - x, y, std::f64::consts::PI - yaw),
                false,
                &spec,
                None,
                &mut scan_rng,
            )
            .unwrap();
        for i in 0..360 {
            let r = a.ranges[i] as f64;
            let heading = yaw + a.bearing(i);
            let (ex, ey) = (x + r * heading.cos(), y + r * heading.sin());
            if !(r.is_finite() && in_room_a(ex, ey)) {
                continue;
            }
            // Bearing b mirrors to -b: beam i pairs with beam (360 - i) mod 360.
            let j = (360 - i) % 360;
            let rm = c.ranges[j] as f64;
            assert!(
                (r - rm).abs() < 2e-4,
                "pose ({x:.3}, {y:.3}, {yaw:.3}) beam {i}: {r} vs mirrored beam {j}: {rm}"
            );
            compared += 1;
        }
    }
    assert!(
        compared > 20 * 250,
        "most beams stay in the room: {compared}"
    );
}

#[test]
fn translated_scans_differ_only_through_the_doorway() {
    let w = World::apartment();
    let spec = LidarSpec::default();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0);
    // Facing the doorway from the middle of each room.
    let (x, y) = (1.95, 6.3);
    let a = w
        .scan(Pose2::new(x, y, 0.0), false, &spec, None, &mut rng)
        .unwrap();
    let c = w
        .scan(Pose2::new(x + 8.0, y, 0.0), false, &spec, None, &mut rng)
        .unwrap();
    let mut differing = 0;
    for i in 0..360 {
        let (ra, rc) = (a.ranges[i] as f64, c.ranges[i] as f64);
        let heading = a.bearing(i);
        let ey = |r: f64| y + r * heading.sin();
        if ey(ra) > 5.6 && ey(rc) > 5.6 {
            assert!((ra - rc).abs() < 2e-4, "beam {i}: {ra} vs {rc}");
        } else if (ra - rc).abs() > 0.05 {
            differing += 1;
        }
    }
    assert!(
        differing >= 3,
        "the 10 cm doorway shift must show in the scan: {differing} beams"
    );
}
