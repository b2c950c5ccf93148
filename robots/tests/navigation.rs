//! Planning on the world's navigation grid, random tours on any map, and the route follower
//! driving Rusty through the Apartment.

mod common;

use common::rusty_following;
use rand::SeedableRng;
use robots::navigation::{
    Driver, FollowerConfig, FollowerState, TourError, obstacle_ahead, random_tour,
    tour_region_cells,
};
use robots::{DriveConfig, Robot, RobotModel};
use world::{NavGrid, Pose2, World, WorldConfig, Xoshiro256PlusPlus, plan_path};

/// The Apartment's navigation grid (0.1 m cells, every door open), as the suite plans on it.
fn apartment_nav() -> NavGrid {
    World::apartment().nav_grid()
}

/// Every leg of `path` from `start` keeps a disc of radius `r` clear of the walls.
fn assert_clear(nav: &NavGrid, start: (f64, f64), path: &[(f64, f64)], r: f64) {
    let mut at = start;
    for &p in path {
        assert!(
            nav.segment_passable(at, p, r),
            "{at:?} -> {p:?} leaves free space"
        );
        at = p;
    }
}

#[test]
fn apartment_living_room_to_room_a_goes_through_the_doorways() {
    let nav = apartment_nav();
    let start = (3.5, 3.0);
    let goal = (2.0, 6.5);
    let path = plan_path(&nav, start, goal, 0.25).expect("room A is reachable");
    assert_clear(&nav, start, &path, 0.25);
    assert_eq!(path.last(), Some(&goal));
    // Through the corridor opening (x 3.0..4.5 at y = 4) and room A's doorway (x 1.5..2.4 at
    // y = 5.5): some waypoint-to-waypoint segment crosses each line inside its gap.
    let crosses = |y_line: f64, x0: f64, x1: f64| {
        let mut a = start;
        path.iter().any(|&b| {
            let hit = (a.1 - y_line) * (b.1 - y_line) <= 0.0 && {
                let t = (y_line - a.1) / (b.1 - a.1);
                let x = a.0 + t * (b.0 - a.0);
                x > x0 && x < x1
            };
            a = b;
            hit
        })
    };
    assert!(crosses(4.0, 3.0, 4.5), "{path:?}");
    assert!(crosses(5.5, 1.5, 2.4), "{path:?}");
    // Too fat for room A's 0.9 m doorway: no path.
    assert_eq!(plan_path(&nav, start, goal, 0.5), None);
}

#[test]
fn random_tours_differ_by_seed_and_repeat_by_seed() {
    let nav = apartment_nav();
    let start = Pose2::new(3.5, 3.0, 0.0);
    let tour = |seed, fixed| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        random_tour(&nav, 0.25, 5, fixed, &mut rng).unwrap()
    };
    let (a, b, c) = (
        tour(1, Some(start)),
        tour(1, Some(start)),
        tour(2, Some(start)),
    );
    assert_eq!(a, b);
    assert_ne!(a.goals, c.goals);
    let region = tour_region_cells(&nav, (start.x, start.y), 0.25);
    for t in [&a, &c] {
        assert_eq!(t.start, start);
        assert_eq!(t.goals.len(), 5);
        // Every goal is the centre of a cell of the start's region, and ends its leg.
        for g in &t.goals {
            let cell = nav.cell(g.0, g.1).unwrap();
            assert!(
                region.contains(&cell),
                "goal {g:?} outside the start's region"
            );
            assert!(t.waypoints.contains(g));
        }
        assert_eq!(t.waypoints.last(), t.goals.last());
        assert_clear(&nav, (start.x, start.y), &t.waypoints, 0.25);
    }
    // A drawn start: somewhere free, the same for the same seed.
    let (d, e) = (tour(3, None), tour(3, None));
    assert_eq!(d, e);
    let cell = nav.cell(d.start.x, d.start.y).unwrap();
    assert!(nav.passable(cell.0, cell.1, 0.25));
}

#[test]
fn a_start_in_a_pocket_is_refused_with_where_it_was() {
    // Off the map there is no free region at all: the one given start is refused, naming the
    // clearance and the start.
    let nav = apartment_nav();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let inside = Pose2::new(-4.0, 7.0, 0.0);
    let err = random_tour(&nav, 0.25, 3, Some(inside), &mut rng).unwrap_err();
    assert_eq!(
        err,
        TourError::Pocket {
            draws: 1,
            clearance_m: 0.25,
            last: Some(inside)
        }
    );
    assert!(
        err.to_string()
            .ends_with("at clearance 0.25 m, the last at (-4.00, 7.00)"),
        "{err}"
    );
    // No cell fits a 5 m disc: no start to draw.
    assert_eq!(
        random_tour(&nav, 5.0, 3, None, &mut rng),
        Err(TourError::NoFreeStart)
    );
}

#[test]
fn random_tour_on_a_ros_map() {
    // A map_server map as the suite loads it (unknown cells solid): the tour stays in free
    // space, so every leg is clear on the grid built from the map.
    let yaml = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/fixtures/maps/tb3_sandbox.yaml"
    );
    if !std::path::Path::new(yaml).exists() {
        eprintln!("SKIP: {yaml} is absent");
        return;
    }
    let spec = world::ros_map::load_spec(yaml).unwrap();
    let mut world = World::new(&spec, WorldConfig::default()).unwrap();
    let nav = world.nav_grid();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    let tour = random_tour(&nav, 0.2, 4, None, &mut rng).unwrap();
    assert_eq!(tour.goals.len(), 4);
    assert_clear(&nav, (tour.start.x, tour.start.y), &tour.waypoints, 0.2);
}

fn drive(world: &mut World, robot: &mut Robot, driver: &mut Driver, seconds: f64) -> FollowerState {
    let mut state = FollowerState::Following;
    for _ in 0..(seconds / world.dt()) as usize {
        state = driver.update(world, robot).unwrap();
        robot.step(world).unwrap();
        let p = robot.true_pose(world).unwrap();
        assert!(world.is_free(p.x, p.y, 0.18 - 0.005), "collided at {p:?}");
        if state == FollowerState::Finished {
            break;
        }
    }
    state
}

#[test]
fn follows_a_planned_route_from_the_living_room_into_room_b() {
    let mut world = World::apartment();
    let start = Pose2::new(1.0, 3.2, 0.0);
    let goal = (6.0, 7.0);
    let path = plan_path(&world.nav_grid(), (start.x, start.y), goal, 0.3).expect("reachable");
    let (mut robot, mut driver) = rusty_following(&mut world, start, path);
    let state = drive(&mut world, &mut robot, &mut driver, 60.0);
    let p = robot.true_pose(&world).unwrap();
    println!("finished at {p:?} after {:.1} s", world.time());
    assert_eq!(state, FollowerState::Finished, "at {p:?}");
    assert!((p.x - goal.0).hypot(p.y - goal.1) < 0.15, "{p:?}");
}

#[test]
fn out_and_back_routes_turn_at_their_hairpins() {
    // Into room B and back out, then along the corridor and back: two 180-degree turns (the
    // suite's tracking route has the first). Before the hairpin hand-over the robot stopped
    // 0.2 m short of (6, 7), turning to and fro for the rest of the run. The second route has
    // each apex twice, as a looped route has its first waypoint again at every lap: before
    // repeated points were merged, the zero-length segment hid the hairpin and the robot
    // stood at the first apex for good.
    let once = vec![
        (6.0, 4.75),
        (6.0, 7.0),
        (6.0, 4.75),
        (9.0, 4.75),
        (5.0, 4.75),
    ];
    let twice = vec![
        (6.0, 4.75),
        (6.0, 7.0),
        (6.0, 7.0),
        (6.0, 4.75),
        (9.0, 4.75),
        (9.0, 4.75),
        (5.0, 4.75),
    ];
    for path in [once, twice] {
        let mut world = World::apartment();
        let start = Pose2::new(4.0, 4.75, 0.0);
        let n = path.len();
        let (mut robot, mut driver) = rusty_following(&mut world, start, path);
        let state = drive(&mut world, &mut robot, &mut driver, 60.0);
        let p = robot.true_pose(&world).unwrap();
        println!("{n} points: finished at {p:?} after {:.1} s", world.time());
        assert_eq!(
            state,
            FollowerState::Finished,
            "{n} points: at {p:?} after {:.1} s",
            world.time()
        );
        assert!((p.x - 5.0).hypot(p.y - 4.75) < 0.15, "{p:?}");
        // 2 + 2.25 + 2.25 + 3 + 4 = 13.5 m at 0.5 m/s is 27 s, plus two turns on the spot.
        assert!(world.time() < 40.0, "took {:.1} s", world.time());
    }
}

#[test]
fn stops_for_a_closed_door_waits_a_bounded_time_backs_off_and_retries() {
    // The route into room B was planned with the door open; the door shuts: the robot must stop
    // short of it (stop distance 0.25 m from its footprint), wait max_blocked_wait (5 s), back
    // off 0.3 m, stand 2 s, come back and wait again: never touching the door, never waiting
    // for good. When the door opens it drives on to the goal.
    let mut world = World::apartment();
    let start = Pose2::new(6.0, 4.5, std::f64::consts::FRAC_PI_2);
    let path = plan_path(&world.nav_grid(), (start.x, start.y), (6.0, 7.0), 0.3).unwrap();
    world.set_door("room_b", false).unwrap();
    let mut robot = Robot::spawn(
        &mut world,
        &RobotModel::rusty(),
        start,
        &DriveConfig::default(),
    )
    .unwrap();
    let config = FollowerConfig::default();
    assert_eq!(
        (
            config.max_blocked_wait,
            config.back_off_distance,
            config.back_off_pause
        ),
        (5.0, 0.3, 2.0)
    );
    let mut driver = Driver::new(path, config, 20.0).unwrap();
    let (mut closest_front, mut first_blocked, mut first_back_off) =
        (f64::NEG_INFINITY, None, None);
    // (y when a back-off began, least y during it, its duration in s) for every back-off.
    let mut back_offs: Vec<(f64, f64, f64)> = Vec::new();
    let mut previous = FollowerState::Following;
    for _ in 0..(25.0 / world.dt()).round() as usize {
        let state = driver.update(&world, &mut robot).unwrap();
        robot.step(&mut world).unwrap();
        let p = robot.true_pose(&world).unwrap();
        assert!(world.is_free(p.x, p.y, 0.18 - 0.005), "collided at {p:?}");
        closest_front = closest_front.max(p.y + 0.18);
        if state == FollowerState::Blocked && first_blocked.is_none() {
            first_blocked = Some(world.time());
        }
        if state == FollowerState::BackingOff {
            if previous != FollowerState::BackingOff {
                first_back_off.get_or_insert(world.time());
                back_offs.push((p.y, p.y, 0.0));
            }
            let last = back_offs.last_mut().unwrap();
            last.1 = last.1.min(p.y);
            last.2 += world.dt();
        }
        previous = state;
    }
    let free = obstacle_ahead(&world, &robot, 2.0, 5).unwrap();
    println!(
        "front reached y {closest_front:.3}, blocked from {first_blocked:?} s, first back-off at \
         {first_back_off:?} s, back-offs {back_offs:.3?}, blocked {:.1} s in all, {free:.3} m free",
        driver.follower().blocked_time()
    );
    // The door's face is at y = 5.45; the footprint front stays short of it by the stop band.
    assert!(closest_front < 5.45 - 0.15, "front at {closest_front}");
    // The first wait lasts max_blocked_wait (to the control period, 0.05 s).
    let waited = first_back_off.unwrap() - first_blocked.unwrap();
    assert!((waited - 5.0).abs() < 0.1, "waited {waited} s");
    // At least two rounds in 25 s (wait 5 s, reverse ~2.3 s, stand 2 s, return ~1.5 s), each
    // finished one reversing the full 0.3 m (nothing behind).
    assert!(back_offs.len() >= 2, "{back_offs:?}");
    assert_eq!(driver.follower().back_offs() as usize, back_offs.len());
    let finished = back_offs.len() - usize::from(previous == FollowerState::BackingOff);
    for (from, least, duration) in &back_offs[..finished] {
        assert!(from - least > 0.3 - 0.02, "backed off {} m", from - least);
        // Reversing 0.3 m at 0.15 m/s (2 s plus the ramps), then standing 2 s.
        assert!(
            *duration > 4.0 && *duration < 5.0,
            "back-off took {duration} s"
        );
    }
    // The door opens: on to the goal.
    world.set_door("room_b", true).unwrap();
    let state = drive(&mut world, &mut robot, &mut driver, 30.0);
    let p = robot.true_pose(&world).unwrap();
    assert_eq!(state, FollowerState::Finished, "at {p:?}");
    assert!((p.x - 6.0).hypot(p.y - 7.0) < 0.15, "{p:?}");
}

#[test]
fn random_tours_in_the_apartment_are_driven_to_the_end() {
    // Three seeds, four goals each drawn in the start's region, no people: the robot must reach the
    // last goal without colliding or deadlocking at a corner (a waypoint 0.3 m from a wall puts
    // the wall within the stop distance ahead until the robot turns).
    let nav = apartment_nav();
    for seed in 0..3u64 {
        let start = Pose2::new(3.5, 3.0, 0.0);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let tour = random_tour(&nav, 0.3, 4, Some(start), &mut rng).unwrap();
        let mut world = World::apartment();
        let mut robot = Robot::spawn(
            &mut world,
            &RobotModel::rusty(),
            start,
            &DriveConfig::default(),
        )
        .unwrap();
        let mut driver =
            Driver::new(tour.waypoints.clone(), FollowerConfig::default(), 20.0).unwrap();
        let state = drive(&mut world, &mut robot, &mut driver, 240.0);
        let p = robot.true_pose(&world).unwrap();
        let goal = *tour.goals.last().unwrap();
        println!(
            "seed {seed}: {state:?} at {p:?} after {:.1} s (goal {goal:?})",
            world.time()
        );
        assert_eq!(state, FollowerState::Finished, "seed {seed} at {p:?}");
        assert!((p.x - goal.0).hypot(p.y - goal.1) < 0.15);
    }
}

#[test]
fn follower_waits_then_backs_off_and_a_wall_behind_ends_the_back_off() {
    // Pure follower, no physics: a robot at the origin heading +x along a 5 m route with
    // something 0.1 m ahead (inside the 0.25 m stop distance) all the time.
    use robots::navigation::RouteFollower;
    let dt = 0.05;
    let mut f = RouteFollower::new(vec![(5.0, 0.0)], FollowerConfig::default()).unwrap();
    let pose = Pose2::new(0.0, 0.0, 0.0);
    let mut t = 0.0;
    let mut twist = f.command(pose, 0.1, dt);
    while f.state() == FollowerState::Blocked && t < 10.0 {
        assert_eq!(twist.v, 0.0);
        t += dt;
        twist = f.command(pose, 0.1, dt);
    }
    // The 101st command (t = 5.0 s of waiting) starts the back-off.
    assert_eq!(f.state(), FollowerState::BackingOff, "after {t} s");
    assert!((t - 5.0).abs() < dt + 1e-9, "waited {t} s");
    assert_eq!(f.back_offs(), 1);
    // Reversing: the speed ramps down at max_decel (1 m/s^2) to -0.15 m/s.
    let mut v = Vec::new();
    for _ in 0..5 {
        v.push(f.command_with_rear(pose, 0.1, 2.0, dt).v);
    }
    assert_eq!(f.state(), FollowerState::BackingOff);
    assert!(
        (v[0] + 0.05).abs() < 1e-12 && (v[4] + 0.15).abs() < 1e-12,
        "{v:?}"
    );
    // Something 0.2 m behind (inside the stop distance): the reversing ends at once; the
    // robot stands for back_off_pause (2 s: 40 commands), then, still blocked ahead, waits
    // again from zero.
    let mut held = Vec::new();
    for _ in 0..40 {
        held.push(f.command_with_rear(pose, 0.1, 0.2, dt).v);
        assert_eq!(f.state(), FollowerState::BackingOff);
    }
    // From -0.15 m/s back to a standstill at the speed-up limit (0.5 m/s^2: 0.025 m/s per
    // command).
    assert!(
        (held[0] + 0.125).abs() < 1e-12 && held[39] == 0.0,
        "{held:?}"
    );
    f.command_with_rear(pose, 0.1, 0.2, dt);
    assert_eq!(f.state(), FollowerState::Blocked);
    assert_eq!(f.back_offs(), 1);
}
