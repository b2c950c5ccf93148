//! Planning on inflated grids, random tours on any map, and the route follower driving Rusty
//! through the Apartment.

use rand::SeedableRng;
use robots::navigation::{
    Driver, FollowerConfig, FollowerState, Planner, obstacle_ahead, random_tour,
};
use robots::{DriveConfig, Robot, RobotModel, plan_path};
use world::grid::{FREE, OCCUPIED, UNKNOWN};
use world::{OccupancyGrid, Pose2, World, Xoshiro256PlusPlus};

fn path_length(start: (f64, f64), path: &[(f64, f64)]) -> f64 {
    let mut at = start;
    let mut len = 0.0;
    for &p in path {
        len += (p.0 - at.0).hypot(p.1 - at.1);
        at = p;
    }
    len
}

/// A 4 m x 3 m room of 0.1 m cells with a wall across x = 2 from y = 0 to 2.2 (a gap above).
fn room_with_wall() -> OccupancyGrid {
    let mut g = OccupancyGrid::filled(40, 30, 0.1, Pose2::default(), FREE);
    for cy in 0..22 {
        g.set(20, cy, OCCUPIED);
    }
    g
}

#[test]
fn plans_around_a_wall_with_clearance() {
    let g = room_with_wall();
    let path = plan_path(&g, (1.0, 0.5), (3.0, 0.5), 0.25)
        .unwrap()
        .expect("reachable");
    let planner = Planner::new(&g, 0.25).unwrap();
    let mut at = (1.0, 0.5);
    for &p in &path {
        assert!(
            planner.line_of_sight(at, p),
            "segment {at:?} -> {p:?} leaves free space"
        );
        at = p;
    }
    assert_eq!(*path.last().unwrap(), (3.0, 0.5));
    // The detour goes over the wall's end (y = 2.2) with 0.25 m of clearance (cell edge at
    // 2.2 + cell-centre rounding): at least 2 * sqrt(1^2 + 2^2) m long, and not much more.
    let len = path_length((1.0, 0.5), &path);
    assert!(
        len > 2.0 * 5f64.sqrt() && len < 2.0 * 5f64.sqrt() + 0.6,
        "length {len}"
    );
    assert!(path.iter().any(|p| p.1 > 2.2 + 0.25 - 0.05), "{path:?}");
    // Too fat to pass above the wall (0.8 m gap): no path.
    assert_eq!(plan_path(&g, (1.0, 0.5), (3.0, 0.5), 0.45).unwrap(), None);
}

#[test]
fn unknown_cells_block_and_bad_inflation_is_refused() {
    let mut g = OccupancyGrid::filled(20, 5, 0.1, Pose2::default(), FREE);
    for cy in 0..5 {
        g.set(10, cy, UNKNOWN);
    }
    assert_eq!(plan_path(&g, (0.5, 0.25), (1.5, 0.25), 0.0).unwrap(), None);
    assert!(plan_path(&g, (0.5, 0.25), (1.5, 0.25), -1.0).is_err());
}

#[test]
fn apartment_living_room_to_room_a_goes_through_the_doorways() {
    let world = World::apartment();
    let grid = world.rasterize(0.05, &[]).unwrap();
    let planner = Planner::new(&grid, 0.25).unwrap();
    let start = (3.5, 3.0);
    let goal = (2.0, 6.5);
    let path = planner.plan(start, goal).expect("room A is reachable");
    let mut at = start;
    for &p in &path {
        assert!(planner.line_of_sight(at, p));
        at = p;
    }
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
}

#[test]
fn random_tours_differ_by_seed_and_repeat_by_seed() {
    let grid = World::apartment().rasterize(0.05, &[]).unwrap();
    let planner = Planner::new(&grid, 0.25).unwrap();
    let tour = |seed| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        random_tour(&planner, (3.5, 3.0), &mut rng, 5, 2.0).unwrap()
    };
    let (a, b, c) = (tour(1), tour(1), tour(2));
    assert_eq!(a, b);
    assert_ne!(a.goals, c.goals);
    for t in [&a, &c] {
        assert_eq!(t.goals.len(), 5);
        assert!(t.goals.iter().all(|g| planner.is_passable(g.0, g.1)));
        assert_eq!(t.waypoints.last(), t.goals.last());
        let mut from = (3.5, 3.0);
        for g in &t.goals {
            assert!(
                (g.0 - from.0).hypot(g.1 - from.1) >= 2.0,
                "legs of at least 2 m"
            );
            from = *g;
        }
    }
}

#[test]
fn random_tour_on_a_ros_map() {
    let yaml = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/fixtures/maps/tb3_sandbox.yaml"
    );
    if !std::path::Path::new(yaml).exists() {
        eprintln!("SKIP: {yaml} is absent");
        return;
    }
    let map = world::ros_map::load(yaml).unwrap();
    let planner = Planner::new(&map.grid, 0.2).unwrap();
    let start = planner.center(planner.passable_cells()[planner.passable_cells().len() / 2]);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    let tour = random_tour(&planner, start, &mut rng, 4, 1.0).unwrap();
    assert_eq!(tour.goals.len(), 4);
    let mut at = start;
    for &p in &tour.waypoints {
        assert!(planner.line_of_sight(at, p), "{at:?} -> {p:?}");
        at = p;
    }
}

/// Rusty spawned at `start` with a 20 Hz driver for `path` (default follower settings).
fn rusty_following(world: &mut World, start: Pose2, path: Vec<(f64, f64)>) -> (Robot, Driver) {
    let robot = Robot::spawn(world, &RobotModel::rusty(), start, &DriveConfig::default()).unwrap();
    let driver = Driver::new(path, FollowerConfig::default(), 20.0).unwrap();
    (robot, driver)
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
    let grid = world.rasterize(0.05, &[]).unwrap();
    let start = Pose2::new(1.0, 3.2, 0.0);
    let goal = (6.0, 7.0);
    let path = plan_path(&grid, (start.x, start.y), goal, 0.3)
        .unwrap()
        .expect("reachable");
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
    let grid = world.rasterize(0.05, &[]).unwrap();
    let start = Pose2::new(6.0, 4.5, std::f64::consts::FRAC_PI_2);
    let path = plan_path(&grid, (start.x, start.y), (6.0, 7.0), 0.3)
        .unwrap()
        .unwrap();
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
    // Three seeds, four goals each (legs of at least 3 m), no people: the robot must reach the
    // last goal without colliding or deadlocking at a corner (a waypoint 0.3 m from a wall puts
    // the wall within the stop distance ahead until the robot turns).
    let grid = World::apartment().rasterize(0.05, &[]).unwrap();
    let planner = Planner::new(&grid, 0.3).unwrap();
    for seed in 0..3u64 {
        let start = Pose2::new(3.5, 3.0, 0.0);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let tour = random_tour(&planner, (start.x, start.y), &mut rng, 4, 3.0).unwrap();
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
