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
    let mut robot = Robot::spawn(
        &mut world,
        &RobotModel::rusty(),
        start,
        &DriveConfig::default(),
    )
    .unwrap();
    let mut driver = Driver::new(path, FollowerConfig::default(), 20.0).unwrap();
    let state = drive(&mut world, &mut robot, &mut driver, 60.0);
    let p = robot.true_pose(&world).unwrap();
    println!("finished at {p:?} after {:.1} s", world.time());
    assert_eq!(state, FollowerState::Finished, "at {p:?}");
    assert!((p.x - goal.0).hypot(p.y - goal.1) < 0.15, "{p:?}");
}

#[test]
fn stops_for_a_closed_door_in_its_way() {
    // The route into room B was planned with the door open; the door shuts: the robot must stop
    // short of it (stop distance 0.25 m from its footprint) and stay blocked.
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
    let mut driver = Driver::new(path, FollowerConfig::default(), 20.0).unwrap();
    let state = drive(&mut world, &mut robot, &mut driver, 8.0);
    let p = robot.true_pose(&world).unwrap();
    let free = obstacle_ahead(&world, &robot, 2.0, 5).unwrap();
    println!(
        "stopped at {p:?}, {free:.3} m free ahead, blocked {:.1} s",
        driver.follower().blocked_time()
    );
    assert_eq!(state, FollowerState::Blocked);
    // The door's face is at y = 5.45; the footprint front at p.y + 0.18.
    assert!(p.y + 0.18 < 5.45 - 0.15, "{p:?}");
    assert!(free > 0.15 && free < 0.3, "free ahead {free}");
    assert!(driver.follower().blocked_time() > 2.0);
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
