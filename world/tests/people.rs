//! People: they block beams, walk without entering solids or piling up, follow routes, and are
//! deterministic given the seed.

use std::f64::consts::FRAC_PI_2;

use world::people::{CrowdSpec, PersonSpec};
use world::{MapSpec, World, WorldConfig};

const TOL: f64 = 1e-4;

fn world(seed: u64) -> World {
    World::new(
        &MapSpec::apartment(),
        WorldConfig {
            seed,
            ..WorldConfig::default()
        },
    )
    .unwrap()
}

#[test]
fn a_person_occludes_the_beam_through_the_doorway() {
    let mut w = world(1);
    let free = w.cast_ray(6.0, 4.75, FRAC_PI_2, 12.0, None).unwrap();
    assert!((free - 4.2).abs() < TOL);
    let id = w
        .add_person(PersonSpec {
            start: Some([6.0, 6.5]),
            ..PersonSpec::random_tour()
        })
        .unwrap();
    // Seen at once (no step needed): 6.5 - 0.22 - 4.75.
    let r = w.cast_ray(6.0, 4.75, FRAC_PI_2, 12.0, None).unwrap();
    assert!((r - 1.53).abs() < TOL, "range {r}");
    // Remove the person: the wall is back.
    w.remove_person(id).unwrap();
    let r = w.cast_ray(6.0, 4.75, FRAC_PI_2, 12.0, None).unwrap();
    assert!((r - 4.2).abs() < TOL);
}

#[test]
fn a_person_cannot_start_inside_furniture_or_another_person() {
    let mut w = world(1);
    assert!(
        w.add_person(PersonSpec {
            start: Some([2.0, 8.0]),
            ..PersonSpec::random_tour()
        })
        .is_err(),
        "inside bed A"
    );
    w.add_person(PersonSpec {
        start: Some([6.0, 6.5]),
        ..PersonSpec::random_tour()
    })
    .unwrap();
    assert!(
        w.add_person(PersonSpec {
            start: Some([6.2, 6.5]),
            ..PersonSpec::random_tour()
        })
        .is_err()
    );
    assert!(
        w.add_person(PersonSpec {
            radius: 0.0,
            ..PersonSpec::random_tour()
        })
        .is_err()
    );
}

/// 10 random-tour walkers for 30 simulated seconds.
#[test]
fn crowd_walks_without_entering_solids_or_piling_up() {
    let mut w = world(42);
    let ids = w
        .add_crowd(&CrowdSpec {
            count: 10,
            radius: 0.22,
            speed: 1.0,
            pause: [0.0, 1.0],
            keep_clear: vec![],
        })
        .unwrap();
    assert_eq!(ids.len(), 10);
    let start = w.people();
    let obstacles = MapSpec::apartment().obstacles_with_doors(|_| None);
    let mut travelled = vec![0.0; 10];
    let mut prev = start.clone();
    let mut worst_wall = f64::INFINITY;
    let mut worst_pair = f64::INFINITY;
    // Sample every 0.1 s.
    let every = (0.1 / w.dt()).round() as usize;
    for step in 0..(30.0 / w.dt()).round() as usize {
        w.step();
        if step % every == 0 {
            let now = w.people();
            for (i, p) in now.iter().enumerate() {
                travelled[i] += (p.x - prev[i].x).hypot(p.y - prev[i].y);
                let d = obstacles
                    .iter()
                    .map(|o| o.distance(p.x, p.y))
                    .fold(f64::INFINITY, f64::min);
                worst_wall = worst_wall.min(d - p.radius);
                for q in &now[i + 1..] {
                    worst_pair = worst_pair.min((p.x - q.x).hypot(p.y - q.y) - p.radius - q.radius);
                }
            }
            prev = now;
        }
    }
    eprintln!(
        "closest to a solid {worst_wall:.4} m, closest pair {worst_pair:.4} m, walked {travelled:.1?}"
    );
    // Penetration allowed by the contact solver is millimetres; 2 cm is a clear failure.
    assert!(
        worst_wall > -0.02,
        "a person went {worst_wall} m into a solid"
    );
    assert!(
        worst_pair > -0.03,
        "two people overlapped by {worst_pair} m"
    );
    // Everyone walked: at 1 m/s with pauses of at most 1 s, 30 s gives well over 5 m each.
    for (i, t) in travelled.iter().enumerate() {
        assert!(*t > 5.0, "person {i} only walked {t} m");
    }
}

#[test]
fn route_walker_loops_between_room_a_and_the_living_room() {
    let mut w = world(3);
    let id = w
        .add_person(PersonSpec {
            pause: [0.0, 0.0],
            ..PersonSpec::route(vec![[2.0, 6.5], [2.0, 3.0]])
        })
        .unwrap();
    let (mut near_a, mut near_living, mut back_in_a_after_living) = (false, false, false);
    for _ in 0..(40.0 / w.dt()) as usize {
        w.step();
        let p = w.person(id).unwrap();
        if (p.x - 2.0).hypot(p.y - 3.0) < 0.25 {
            near_living = true;
        }
        if (p.x - 2.0).hypot(p.y - 6.5) < 0.25 {
            if near_living {
                back_in_a_after_living = true;
            }
            near_a = true;
        }
    }
    assert!(
        near_a && near_living && back_in_a_after_living,
        "{near_a} {near_living} {back_in_a_after_living}"
    );
}

#[test]
fn people_are_deterministic_given_the_seed() {
    let run = |seed| {
        let mut w = world(seed);
        w.add_crowd(&CrowdSpec {
            count: 4,
            radius: 0.22,
            speed: 1.0,
            pause: [0.0, 1.0],
            keep_clear: vec![],
        })
        .unwrap();
        for _ in 0..(5.0 / w.dt()).round() as usize {
            w.step();
        }
        w.people()
            .iter()
            .map(|p| (p.x.to_bits(), p.y.to_bits()))
            .collect::<Vec<_>>()
    };
    assert_eq!(run(5), run(5));
    assert_ne!(run(5), run(6));
}

#[test]
fn the_broad_phase_optimization_pass_does_not_change_the_walk() {
    // `WorldConfig::broad_phase_optimization` only reshapes rapier's BVH for query speed: 12
    // walkers for 60 s (three seeds, pushing each other in doorways) end bit for bit where they
    // end without it, while they did move.
    let run = |seed, optimize| {
        let mut w = World::new(
            &MapSpec::apartment(),
            WorldConfig {
                seed,
                broad_phase_optimization: optimize,
                ..WorldConfig::default()
            },
        )
        .unwrap();
        w.add_crowd(&CrowdSpec {
            count: 12,
            radius: 0.22,
            speed: 1.2,
            pause: [0.0, 0.5],
            keep_clear: vec![],
        })
        .unwrap();
        let start = w.people();
        for _ in 0..(60.0 / w.dt()).round() as usize {
            w.step();
        }
        let end = w.people();
        let moved = start
            .iter()
            .zip(&end)
            .filter(|(a, b)| (a.x - b.x).hypot(a.y - b.y) > 1.0)
            .count();
        let bits: Vec<_> = end.iter().map(|p| (p.x.to_bits(), p.y.to_bits())).collect();
        (bits, moved)
    };
    for seed in [1, 2, 3] {
        let (plain, moved) = run(seed, false);
        assert!(moved >= 6, "seed {seed}: only {moved} walkers moved");
        assert_eq!(plain, run(seed, true).0, "seed {seed}");
    }
}

#[test]
fn people_avoid_a_closed_door() {
    let mut w = world(9);
    w.set_door("room_b", false).unwrap();
    let id = w
        .add_person(PersonSpec {
            pause: [0.0, 0.0],
            ..PersonSpec::route(vec![[6.0, 4.75], [6.0, 7.0]])
        })
        .unwrap();
    for _ in 0..(10.0 / w.dt()) as usize {
        w.step();
        let p = w.person(id).unwrap();
        assert!(p.y < 5.45 - 0.2, "walked through the closed door: {p:?}");
    }
}

/// A robot (0.4 x 0.3 m box) standing at `robot_at` on a person's straight route from `a` to `b`;
/// returns (whether the person reached `b` within 15 s, closest gap to the robot in metres).
fn walk_past_robot(robot_at: (f32, f32), a: [f64; 2], b: [f64; 2]) -> (bool, f64) {
    use world::rapier2d::prelude::*;
    let mut w = world(12);
    let (robot, _) = w.physics_mut().insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(robot_at.0, robot_at.1))
            .linear_damping(50.0),
        ColliderBuilder::cuboid(0.2, 0.15).density(200.0),
    );
    w.step(); // the robot's collider reaches the broad phase
    let id = w
        .add_person(PersonSpec {
            pause: [0.0, 0.0],
            ..PersonSpec::route(vec![a, b])
        })
        .unwrap();
    let mut closest = f64::INFINITY;
    let mut reached = false;
    for _ in 0..(15.0 / w.dt()) as usize {
        w.step();
        let p = w.person(id).unwrap();
        let r = w.body_pose(robot).unwrap();
        // Gap between the person's disc and the robot's (possibly turned) box.
        let (s, c) = r.yaw.sin_cos();
        let (lx, ly) = (
            c * (p.x - r.x) + s * (p.y - r.y),
            -s * (p.x - r.x) + c * (p.y - r.y),
        );
        let (dx, dy) = ((lx.abs() - 0.2).max(0.0), (ly.abs() - 0.15).max(0.0));
        closest = closest.min(dx.hypot(dy) - p.radius);
        reached |= (p.x - b[0]).hypot(p.y - b[1]) < 0.3;
    }
    (reached, closest)
}

/// Head-on with a standing robot: the pass-on-the-right part of the social force takes the
/// person around it (a purely radial push would stop them nose to nose).
#[test]
fn people_walk_around_a_standing_robot() {
    // Open floor in the living room: around without touching.
    let (reached, closest) = walk_past_robot((4.0, 3.0), [2.0, 3.0], [6.0, 3.0]);
    eprintln!("living room: reached {reached}, closest gap {closest:.3} m");
    assert!(
        reached && closest > 0.1,
        "reached {reached}, closest gap {closest}"
    );
    // The corridor leaves 0.55 m on either side for a 0.44 m person: they squeeze past.
    let (reached, closest) = walk_past_robot((6.0, 4.75), [3.5, 4.75], [9.0, 4.75]);
    eprintln!("corridor: reached {reached}, closest gap {closest:.3} m");
    assert!(
        reached && closest > -0.01,
        "reached {reached}, closest gap {closest}"
    );
}
