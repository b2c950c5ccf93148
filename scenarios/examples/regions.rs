//! Prints the region masses of a built-in scenario's first localizer over time:
//! `cargo run -p scenarios --example regions -- twin_rooms`.
fn main() {
    let name = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "twin_rooms".into());
    let sc = scenarios::spec::builtin(&name)
        .expect("builtin")
        .expect("valid");
    let p = scenarios::runner::prepare(&sc).expect("prepare");
    let log = scenarios::runner::simulate(&p, 1, 0).expect("simulate");
    let e = &sc.localizers()[0];
    let key = scenarios::results::RunKey {
        scenario: sc.spec.name.clone(),
        trial: 0,
        localizer: e.name.clone(),
    };
    let r = scenarios::runner::replay_entry(&log, e, &key, 7, &sc.spec.regions, None);
    for s in r.steps.iter().step_by(10) {
        println!(
            "t={:5.1} true=({:.2},{:.2}) est={:?} mass={:.2} regions={:?} n={}",
            s.t,
            s.true_pose.x,
            s.true_pose.y,
            s.estimate
                .map(|e| (format!("{:.2}", e.x), format!("{:.2}", e.y))),
            s.mass,
            s.region_mass,
            s.particle_count
        );
    }
}
