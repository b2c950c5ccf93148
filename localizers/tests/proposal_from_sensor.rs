//! The FromSensor proposal on synthetic maps with noise-free scans cast on the grid.

mod proposal_support;

use localizers::PreparedScan;
use localizers::filter_rng;
use localizers::{BaseScan, FromSensor, FromSensorConfig};
use localizers::{Pose2, SensorMount};
use proposal_support::*;

const TEN_DEG: f64 = 10.0 * std::f64::consts::PI / 180.0;

#[test]
fn proposes_the_truth_for_noise_free_scans_in_room_b() {
    let map = apartment_like();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    // Three poses in room B (x 4.05-7.95, y 5.55-8.95), each with its own seed: 3 of 3 must
    // have a proposal within 0.2 m and 10 deg among 20 poses drawn from the 60-beam scan the
    // filter would prepare.
    let truths = [
        Pose2::new(5.0, 7.0, 0.3),
        Pose2::new(6.5, 6.3, 2.0),
        Pose2::new(6.2, 7.9, -1.2),
    ];
    for (k, truth) in truths.iter().enumerate() {
        let scan = synth_scan(&map, truth, &mount, 360);
        let base = BaseScan::from_prepared(&PreparedScan::new(&scan, &mount, 60));
        let batch = proposal.propose(&base, 20, &mut filter_rng(100 + k as u64));
        assert_eq!(batch.poses.len(), 20);
        let best = batch
            .poses
            .iter()
            .map(|p| (p.distance(truth), p.heading_error(truth)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap();
        let hits = batch
            .poses
            .iter()
            .filter(|p| near(p, truth, 0.2, TEN_DEG))
            .count();
        println!("truth {truth:?}: {hits}/20 within 0.2 m and 10 deg, closest {best:?}");
        assert!(hits >= 1, "no proposal near {truth:?}; closest {best:?}");
    }
}

#[test]
fn proposes_both_rooms_when_the_map_has_an_exact_translate_symmetry() {
    let map = twin_rooms();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    for (k, truth) in [Pose2::new(2.0, 1.8, 0.7), Pose2::new(1.2, 2.6, -2.5)]
        .iter()
        .enumerate()
    {
        let twin = Pose2::new(truth.x + TWIN_OFFSET, truth.y, truth.theta);
        let scan = synth_scan(&map, truth, &mount, 360);
        let base = BaseScan::new(&scan, &mount);
        let batch = proposal.propose(&base, 40, &mut filter_rng(7 + k as u64));
        let in_first = batch
            .poses
            .iter()
            .filter(|p| near(p, truth, 0.2, TEN_DEG))
            .count();
        let in_twin = batch
            .poses
            .iter()
            .filter(|p| near(p, &twin, 0.2, TEN_DEG))
            .count();
        println!("truth {truth:?}: {in_first} near it, {in_twin} near its twin, of 40");
        assert!(in_first >= 1 && in_twin >= 1, "{in_first} / {in_twin}");
    }
}

#[test]
fn a_scan_in_room_a_is_proposed_in_rooms_a_and_c() {
    // A and C are translates by 8 m but for their doorways (10 cm apart), so a scan taken in
    // A fits C nearly as well, and the proposal must keep both: for five seeds, 40 poses each.
    let map = apartment_like();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    let truth = Pose2::new(2.6, 6.4, 1.1);
    let twin = Pose2::new(truth.x + 8.0, truth.y, truth.theta);
    let scan = synth_scan(&map, &truth, &mount, 360);
    let base = BaseScan::from_prepared(&PreparedScan::new(&scan, &mount, 60));
    for seed in 0..5 {
        let batch = proposal.propose(&base, 40, &mut filter_rng(seed));
        let count = |q: &Pose2| {
            batch
                .poses
                .iter()
                .filter(|p| near(p, q, 0.2, TEN_DEG))
                .count()
        };
        let (in_a, in_c) = (count(&truth), count(&twin));
        println!("seed {seed}: {in_a} in A, {in_c} in C, of 40");
        assert!(
            in_a >= 1 && in_c >= 1,
            "seed {seed}: {in_a} in A / {in_c} in C"
        );
    }
}

#[test]
fn an_inverted_offset_sensor_is_inverted_correctly() {
    // Upside down, 20 cm behind and 5 cm left of the base, yawed by 90 degrees: the proposal
    // must return the BASE pose, not the sensor's.
    let map = apartment_like();
    let mount = SensorMount {
        pose: Pose2::new(-0.2, 0.05, std::f64::consts::FRAC_PI_2),
        inverted: true,
    };
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    let truth = Pose2::new(5.6, 6.8, -0.4);
    let scan = synth_scan(&map, &truth, &mount, 360);
    let batch = proposal.propose(&BaseScan::new(&scan, &mount), 20, &mut filter_rng(11));
    let hits = batch
        .poses
        .iter()
        .filter(|p| near(p, &truth, 0.2, TEN_DEG))
        .count();
    assert!(hits >= 1, "{:?}", batch.poses.first());
}

#[test]
fn the_same_seed_gives_the_same_proposals() {
    let map = twin_rooms();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    let scan = synth_scan(&map, &Pose2::new(2.0, 1.8, 0.7), &mount, 360);
    let base = BaseScan::new(&scan, &mount);
    let a = proposal.propose(&base, 10, &mut filter_rng(5));
    let b = proposal.propose(&base, 10, &mut filter_rng(5));
    let c = proposal.propose(&base, 10, &mut filter_rng(6));
    assert_eq!(a, b);
    assert_ne!(a.poses, c.poses);
}

#[test]
fn a_scan_without_returns_proposes_nothing() {
    let map = twin_rooms();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    let mut scan = synth_scan(&map, &Pose2::new(2.0, 1.8, 0.7), &mount, 360);
    scan.ranges.iter_mut().for_each(|r| *r = f32::INFINITY);
    let batch = proposal.propose(&BaseScan::new(&scan, &mount), 10, &mut filter_rng(1));
    assert!(batch.poses.is_empty());
    assert_eq!(batch.candidates, 0);
    // An anchor farther from every obstacle than any free cell: no band, nothing proposed.
    scan.ranges[0] = 11.0;
    let batch = proposal.propose(&BaseScan::new(&scan, &mount), 10, &mut filter_rng(1));
    assert!(batch.poses.is_empty());
}

/// One bad edit of the configuration.
type Edit = fn(&mut FromSensorConfig);

#[test]
fn bad_parameters_are_refused_by_name() {
    let map = twin_rooms();
    let cases: [(&str, Edit); 4] = [
        ("sigma_hit", |c| c.sigma_hit = 0.0),
        ("z_hit + z_rand", |c| c.z_hit = 0.5),
        ("max_beams", |c| c.max_beams = 0),
        ("kappa", |c| c.kappa = f64::NAN),
    ];
    for (name, edit) in cases {
        let mut c = FromSensorConfig::default();
        edit(&mut c);
        let err = FromSensor::new(&map, 12.0, c).unwrap_err();
        assert!(err.to_string().contains(name), "{err}");
    }
    let err = FromSensor::new(&map, 0.0, FromSensorConfig::default()).unwrap_err();
    assert!(err.to_string().contains("laser_max_range"), "{err}");
}

#[test]
fn noisy_ranges_and_a_person_closer_than_any_wall_still_give_the_truth() {
    use localizers::sample_standard_normal;
    let map = apartment_like();
    let mount = front_mount();
    let proposal = FromSensor::new(&map, 12.0, FromSensorConfig::default()).unwrap();
    let truth = Pose2::new(6.0, 7.0, 2.5);
    // The world the scan is taken in has a 0.3 m person 0.45 m in front of the sensor; the
    // localizer's map does not. Ranges get N(0, 0.02^2) noise.
    let sensor = mount.sensor_pose(&truth);
    let (px, py) = (
        sensor.x + 0.6 * sensor.theta.cos(),
        sensor.y + 0.6 * sensor.theta.sin(),
    );
    let mut rects = vec![(px - 0.15, py - 0.15, px + 0.15, py + 0.15)];
    // Rebuild the map's solids from its occupied cells, plus the person.
    let res = map.resolution();
    let o = map.origin();
    for iy in 0..map.height() {
        for ix in 0..map.width() {
            if map.get(ix as i64, iy as i64) == localizers::CellState::Occupied {
                let (x, y) = (o.x + ix as f64 * res, o.y + iy as f64 * res);
                rects.push((x, y, x + res, y + res));
            }
        }
    }
    let world = grid_from_rects((o.x, o.y), 12.4, 9.4, res, &rects);
    let mut scan = synth_scan(&world, &truth, &mount, 360);
    let mut noise = filter_rng(77);
    for r in scan.ranges.iter_mut().filter(|r| r.is_finite()) {
        *r += (0.02 * sample_standard_normal(&mut noise)) as f32;
    }
    let base = BaseScan::from_prepared(&PreparedScan::new(&scan, &mount, 60));
    // The shortest minimum is the person (about 0.45 m), not a wall.
    let first = base.local_minima(2, 0.3, 1)[0];
    assert!(base.beams[first].range < 0.5, "{:?}", base.beams[first]);
    let batch = proposal.propose(&base, 20, &mut filter_rng(12));
    let hits = batch
        .poses
        .iter()
        .filter(|p| near(p, &truth, 0.2, TEN_DEG))
        .count();
    println!("{hits}/20 near the truth with a person and noise");
    assert!(hits >= 1, "{:?}", batch.poses.first());
}
