//! Hand-computed ray ranges in the Apartment, noise-free.

use std::f64::consts::{FRAC_PI_2, PI};

use rand::SeedableRng;
use world::{LidarSpec, Pose2, World, Xoshiro256PlusPlus};

const TOL: f64 = 1e-4; // f32 physics on coordinates of ~10 m

fn rng() -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(7)
}

#[test]
fn straight_up_through_room_b_doorway_hits_the_north_wall() {
    let w = World::apartment();
    // From the corridor at (6, 4.75) up through B's open doorway (5.55-6.45) to the inner face
    // of the north wall: 9 - 0.05 - 4.75.
    let r = w.cast_ray(6.0, 4.75, FRAC_PI_2, 12.0, None).unwrap();
    assert!((r - 4.2).abs() < TOL, "range {r}");
}

#[test]
fn default_scan_layout_and_beam_90_degrees() {
    let w = World::apartment();
    let spec = LidarSpec::default();
    let s = w
        .scan(Pose2::new(6.0, 4.75, 0.0), false, &spec, None, &mut rng())
        .unwrap();
    assert_eq!(s.ranges.len(), 360);
    assert!((s.angle_min + PI).abs() < 1e-12);
    assert!((s.angle_increment - PI / 180.0).abs() < 1e-12);
    // Beam 270 bears -180 + 270 = +90 degrees: straight up.
    assert!((s.ranges[270] as f64 - 4.2).abs() < TOL);
    // Beam 90 bears -90 degrees: down through the corridor junction? x = 6 is outside the
    // opening (3.0-4.5), so it hits the corridor's south wall face at y = 4.05.
    assert!((s.ranges[90] as f64 - 0.70).abs() < TOL, "{}", s.ranges[90]);
    // Beam 180 bears 0: east along the corridor to the outer wall's face at x = 11.95.
    assert!((s.ranges[180] as f64 - 5.95).abs() < TOL);
    // Beam 0 bears 180 degrees: west to x = 0.05.
    assert!((s.ranges[0] as f64 - 5.95).abs() < TOL);
}

#[test]
fn upside_down_sensor_scans_clockwise() {
    let w = World::apartment();
    let spec = LidarSpec::default();
    let up = w
        .scan(Pose2::new(6.0, 4.75, 0.0), false, &spec, None, &mut rng())
        .unwrap();
    let inv = w
        .scan(Pose2::new(6.0, 4.75, 0.0), true, &spec, None, &mut rng())
        .unwrap();
    // Inverted: bearing +90 points at world -90 (down, 0.70 m); upright it points up (4.2 m).
    assert!((inv.ranges[270] as f64 - 0.70).abs() < TOL);
    assert!((up.ranges[270] as f64 - 4.2).abs() < TOL);
}

#[test]
fn beyond_range_is_infinite() {
    let w = World::apartment();
    let spec = LidarSpec {
        range_max: 3.0,
        ..LidarSpec::default()
    };
    let s = w
        .scan(Pose2::new(6.0, 4.75, 0.0), false, &spec, None, &mut rng())
        .unwrap();
    assert_eq!(s.ranges[270], f32::INFINITY, "4.2 m is beyond a 3 m range");
    assert!((s.ranges[90] as f64 - 0.70).abs() < TOL);
}
