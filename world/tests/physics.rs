//! Rapier behaves as the map says: walls and closed doors stop bodies, open doors let them
//! through, and stepping is deterministic.

use world::rapier2d::prelude::*;
use world::{World, WorldConfig};

/// A 0.2 m ball launched at `v` from `(x, y)`; returns its position after `secs`.
fn launch(w: &mut World, x: f32, y: f32, v: Vector, secs: f64) -> (f64, f64) {
    let (h, _) = w.physics_mut().insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(x, y))
            .linvel(v)
            .can_sleep(false),
        ColliderBuilder::ball(0.2).restitution(0.0).friction(0.0),
    );
    for _ in 0..(secs / w.dt()).round() as usize {
        w.step();
    }
    let p = w.body_pose(h).unwrap();
    (p.x, p.y)
}

#[test]
fn the_outer_wall_stops_a_body() {
    let mut w = World::apartment();
    // 2 m/s east along the corridor for 5 s: 10 m of travel, but the wall face is at 11.95.
    let (x, _) = launch(&mut w, 6.0, 4.75, Vector::new(2.0, 0.0), 5.0);
    assert!(x <= 11.95 - 0.2 + 0.01 && x > 11.5, "x = {x}");
}

#[test]
fn a_closed_door_stops_a_body_and_an_open_one_does_not() {
    let mut open = World::apartment();
    let (_, y_open) = launch(&mut open, 6.0, 4.75, Vector::new(0.0, 1.5), 1.5);
    assert!(y_open > 6.5, "through the open doorway: y = {y_open}");
    let mut closed = World::apartment();
    closed.set_door("room_b", false).unwrap();
    let (_, y_closed) = launch(&mut closed, 6.0, 4.75, Vector::new(0.0, 1.5), 1.5);
    assert!(
        y_closed <= 5.45 - 0.2 + 0.01,
        "stopped by the door: y = {y_closed}"
    );
    // Closing the door at run time, after the world has been stepping, works the same.
    let mut later = World::apartment();
    for _ in 0..(0.5 / later.dt()).round() as usize {
        later.step();
    }
    later.set_door("room_b", false).unwrap();
    let (_, y_later) = launch(&mut later, 6.0, 4.75, Vector::new(0.0, 1.5), 1.5);
    assert!(y_later <= 5.45 - 0.2 + 0.01, "y = {y_later}");
}

#[test]
fn stepping_is_deterministic() {
    let run = || {
        let mut w = World::new(&world::MapSpec::apartment(), WorldConfig::default()).unwrap();
        let p = launch(&mut w, 2.0, 2.9, Vector::new(1.3, -0.7), 4.0);
        (p.0.to_bits(), p.1.to_bits())
    };
    assert_eq!(run(), run());
}
