//! The grid localizer through the crate's front door: a serde `LocalizerSpec` and `build`.

mod grid_support;

use std::sync::Arc;

use grid_support::{apartment, mount, odom_of, scan_at};
use localizers::{GridConfig, Initialization, LocalizerError, LocalizerSpec, Pose2, build};

#[test]
fn a_grid_spec_builds_a_working_grid_localizer() {
    let spec: LocalizerSpec = serde_json::from_str(
        r#"{"type": "grid", "xy_resolution": 0.3, "yaw_resolution": 0.2617993877991494,
            "max_beams": 12}"#,
    )
    .expect("spec");
    let LocalizerSpec::Grid(cfg) = &spec else {
        panic!("not a grid spec: {spec:?}")
    };
    assert_eq!(cfg.max_beams, 12);
    assert_eq!(cfg.yaw_bins(), 24);
    assert_eq!(cfg.kidnap_floor, GridConfig::default().kidnap_floor);
    assert_eq!(spec.kind(), "grid");
    let map = apartment();
    let mut loc = build(&spec, Arc::new(map.clone()), mount(), 7).expect("build");
    assert_eq!(loc.name(), "grid");
    let p = Pose2::new(5.5, 3.0, 3.0);
    loc.initialize(&Initialization::Tracking {
        mean: p,
        covariance: [[0.04, 0.0, 0.0], [0.0, 0.04, 0.0], [0.0, 0.0, 0.01]],
    })
    .expect("init");
    let d = loc
        .update(&odom_of(&p), &scan_at(&map, &mount(), &p), true)
        .expect("update");
    assert!(d.corrected && d.particle_count > 0);
    assert!(
        d.particles
            .as_ref()
            .is_some_and(|v| v.len() >= d.particle_count)
    );
    assert!(loc.estimate().unwrap().pose.distance(&p) < 0.3);
}

#[test]
fn grid_specs_refuse_unknown_fields_and_bad_values() {
    let unknown = serde_json::from_str::<LocalizerSpec>(r#"{"type": "grid", "xy_res": 0.3}"#);
    assert!(unknown.is_err(), "unknown field accepted");
    let spec: LocalizerSpec =
        serde_json::from_str(r#"{"type": "grid", "yaw_resolution": 0.3}"#).expect("parses");
    match build(&spec, Arc::new(apartment()), mount(), 0) {
        Err(LocalizerError::InvalidParameter { name, .. }) => assert_eq!(name, "yaw_resolution"),
        Err(e) => panic!("wrong error {e}"),
        Ok(_) => panic!("a 0.3 rad bin does not divide the circle"),
    }
}
