//! `examples/custom_localizer.rs` compiled into this test and run: a localizer implemented
//! outside the crates (dead reckoning) registered with `Suite::localizer` runs beside the
//! scenario's own localizers and is scored like them.

#[path = "../examples/custom_localizer.rs"]
mod example;

#[test]
fn the_library_example_runs_a_custom_localizer() {
    let summary = example::run_example("tracking", 1).expect("the example runs");
    let names: Vec<&str> = summary
        .runs
        .iter()
        .map(|r| r.key.localizer.as_str())
        .collect();
    assert!(names.contains(&"dead_reckoning"), "{names:?}");
    assert!(
        names.contains(&"amcl"),
        "the scenario's own localizers run too: {names:?}"
    );
    let dr = summary
        .runs
        .iter()
        .find(|r| r.key.localizer == "dead_reckoning")
        .unwrap();
    assert_eq!(dr.failure, None);
    assert_eq!(dr.localizer_kind, "custom");
    // Dead reckoning starts at the (noisy) initial mean and drifts with the odometry: a finite,
    // non-zero error at every scan.
    let rmse = dr
        .tracking
        .rmse_position_m
        .expect("an estimate at every scan");
    assert!(rmse > 0.0 && rmse.is_finite(), "{rmse}");
}
