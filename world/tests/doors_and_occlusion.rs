//! Closing room B's door shortens exactly the beams through the doorway; a person shortens
//! exactly the beams that meet their disc; the robot's own body can be excluded.

use std::f64::consts::FRAC_PI_2;

use rand::SeedableRng;
use world::people::PersonSpec;
use world::rapier2d::prelude::*;
use world::{LidarSpec, Pose2, World, Xoshiro256PlusPlus};

const TOL: f64 = 1e-4;

fn rng() -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(11)
}

#[test]
fn closing_the_door_shortens_exactly_the_rays_through_the_doorway() {
    let spec = LidarSpec::default();
    for pose in [
        Pose2::new(6.0, 4.75, 0.0),
        Pose2::new(6.3, 5.0, 0.4),
        Pose2::new(5.2, 4.3, -2.0),
    ] {
        let mut w = World::apartment();
        let open = w.scan(pose, false, &spec, None, &mut rng()).unwrap();
        w.set_door("room_b", false).unwrap();
        let closed = w.scan(pose, false, &spec, None, &mut rng()).unwrap();
        let mut through = 0;
        for i in 0..360 {
            let heading = pose.yaw + open.bearing(i);
            let (s, c) = heading.sin_cos();
            // Where the beam crosses the door's lower face y = 5.45 (beams going up only).
            let t = if s > 1e-9 {
                (5.45 - pose.y) / s
            } else {
                f64::INFINITY
            };
            let x_cross = pose.x + t * c;
            let (ro, rc) = (open.ranges[i] as f64, closed.ranges[i] as f64);
            if t.is_finite() && x_cross > 5.55 && x_cross < 6.45 && t < ro {
                through += 1;
                assert!(
                    (rc - t).abs() < TOL,
                    "beam {i}: closed {rc}, door face at {t}"
                );
                assert!(
                    ro > rc + 1e-3,
                    "beam {i}: open {ro} must be longer than closed {rc}"
                );
            } else {
                assert_eq!(
                    open.ranges[i], closed.ranges[i],
                    "beam {i} does not pass the doorway"
                );
            }
        }
        assert!(
            through >= 5,
            "pose {pose:?}: {through} beams through the doorway"
        );
        // Re-opening restores the scan bit for bit.
        w.set_door("room_b", true).unwrap();
        assert_eq!(w.scan(pose, false, &spec, None, &mut rng()).unwrap(), open);
    }
}

#[test]
fn a_person_shortens_exactly_the_beams_that_meet_their_disc() {
    let spec = LidarSpec::default();
    let mut w = World::apartment();
    let pose = Pose2::new(6.0, 4.75, 0.0);
    let before = w.scan(pose, false, &spec, None, &mut rng()).unwrap();
    let (px, py, r) = (6.0, 6.5, 0.22);
    w.add_person(PersonSpec {
        start: Some([px, py]),
        radius: r,
        ..PersonSpec::random_tour()
    })
    .unwrap();
    let after = w.scan(pose, false, &spec, None, &mut rng()).unwrap();
    let mut occluded = 0;
    for i in 0..360 {
        let heading = before.bearing(i);
        let (dx, dy) = (heading.cos(), heading.sin());
        // Ray-circle intersection: |o + t d - p|^2 = r^2.
        let (ox, oy) = (pose.x - px, pose.y - py);
        let b = ox * dx + oy * dy;
        let disc = b * b - (ox * ox + oy * oy - r * r);
        let hit = (disc >= 0.0)
            .then(|| -b - disc.sqrt())
            .filter(|&t| t > 0.0 && t < before.ranges[i] as f64);
        match hit {
            Some(t) => {
                occluded += 1;
                assert!(
                    (after.ranges[i] as f64 - t).abs() < TOL,
                    "beam {i}: {} vs circle at {t}",
                    after.ranges[i]
                );
            }
            None => assert_eq!(after.ranges[i], before.ranges[i], "beam {i}"),
        }
    }
    // The disc subtends 2 asin(0.22 / 1.75) = 14.4 degrees: 14 or 15 one-degree beams.
    assert!((14..=15).contains(&occluded), "{occluded}");
    assert!((after.ranges[270] as f64 - 1.53).abs() < TOL);
}

#[test]
fn the_robots_own_body_is_excluded() {
    let spec = LidarSpec::default();
    let mut w = World::apartment();
    let pose = Pose2::new(6.0, 4.75, 0.0);
    let empty = w.scan(pose, false, &spec, None, &mut rng()).unwrap();
    let (body, _) = w.physics_mut().insert(
        RigidBodyBuilder::dynamic().translation(Vector::new(6.0, 4.75)),
        ColliderBuilder::cuboid(0.2, 0.15),
    );
    let own = w.scan(pose, false, &spec, Some(body), &mut rng()).unwrap();
    assert_eq!(own, empty);
    // Not excluded, the sensor sits inside the body: every beam reads 0.
    let blind = w.scan(pose, false, &spec, None, &mut rng()).unwrap();
    assert!(blind.ranges.iter().all(|&r| r == 0.0));
    // A second robot 1 m ahead is seen: 1.0 - 0.2 (its half length).
    let (_, _) = w.physics_mut().insert(
        RigidBodyBuilder::dynamic().translation(Vector::new(7.0, 4.75)),
        ColliderBuilder::cuboid(0.2, 0.15),
    );
    let other = w.scan(pose, false, &spec, Some(body), &mut rng()).unwrap();
    assert!((other.ranges[180] as f64 - 0.8).abs() < TOL);
    assert!((w.cast_ray(6.0, 4.75, FRAC_PI_2, 12.0, Some(body)).unwrap() - 4.2).abs() < TOL);
}
