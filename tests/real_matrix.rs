//! The real-material matrix on `../shared/fixtures`: every map_server map with every URDF that
//! loads, a short tracking and a short kidnapped scenario each, 4 seeded trials (master seed
//! 1), plain MCL with its defaults. Where a map has enough structure for the default 12 m
//! LiDAR (a median of at least half the beams returning), MCL must track: localized on >= 95 %
//! of the scans in at least 3 of 4 trials. Every pair must simulate without a harness
//! failure. Skips with a message where the fixtures folder is absent (a user's fresh clone).

use std::path::Path;

use scenarios::events::Silent;
use scenarios::real_material::real_material;
use scenarios::runner::{RunOptions, prepare, run};

#[test]
fn mcl_tracks_on_every_structured_real_map_with_every_real_robot() {
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/fixtures");
    if !fixtures.join("maps").is_dir() || !fixtures.join("urdf").is_dir() {
        eprintln!(
            "skipped: {} is absent (the real maps and URDFs live beside the clone in CI)",
            fixtures.display()
        );
        return;
    }
    let mut m = real_material(&fixtures, 4);
    assert!(m.maps.len() >= 4, "maps that loaded: {:?}", m.maps);
    assert!(m.robots.len() >= 4, "robots that loaded: {:?}", m.robots);
    for s in &m.skipped {
        println!("not run: {}: {}", s.file.display(), s.reason);
    }
    for sc in &mut m.scenarios {
        let mcl: Vec<_> = sc
            .localizers()
            .iter()
            .filter(|l| l.name == "mcl")
            .cloned()
            .collect();
        assert_eq!(
            mcl.len(),
            1,
            "{}: the default localizers include mcl",
            sc.spec.name
        );
        sc.spec.localizers = Some(mcl);
    }
    let prepared: Vec<_> = m
        .scenarios
        .iter()
        .map(|sc| prepare(sc).expect("the matrix only lists pairs that prepare"))
        .collect();
    let opts = RunOptions {
        master_seed: 1,
        git_revision: Some("test".into()),
        ..RunOptions::default()
    };
    let summary = run(&prepared, &opts, &Silent);
    let structured: Vec<&str> = m
        .maps
        .iter()
        .filter(|(_, r)| r.has_structure())
        .map(|(n, _)| n.as_str())
        .collect();
    assert!(structured.len() >= 3, "{:?}", m.maps);
    let mut failures = Vec::new();
    for a in &summary.aggregates {
        assert_eq!(a.simulation_failures, 0, "{}: harness failures", a.scenario);
        let map = a.scenario.split('.').next().unwrap_or_default();
        let success = &a.success;
        println!(
            "{} {}: {}/{}",
            a.scenario, a.localizer, success.successes, success.trials
        );
        if a.scenario.ends_with(".tracking") && structured.contains(&map) && success.successes < 3 {
            failures.push(format!(
                "{}: {}/{}",
                a.scenario, success.successes, success.trials
            ));
        }
    }
    assert!(failures.is_empty(), "MCL lost track: {failures:?}");
}
