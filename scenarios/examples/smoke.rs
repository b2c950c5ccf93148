//! Times one simulation and one replay per localizer of a built-in scenario:
//! `cargo run --release -p scenarios --example smoke -- tracking`.
fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "tracking".into());
    let sc = scenarios::spec::builtin(&name)
        .expect("builtin")
        .expect("valid");
    let p = scenarios::runner::prepare(&sc).expect("prepare");
    let t0 = std::time::Instant::now();
    let log = scenarios::runner::simulate(&p, 1, 0).expect("simulate");
    println!(
        "simulated {} ticks ({} steps) in {:.2?}",
        log.ticks.len(),
        log.physics_steps,
        t0.elapsed()
    );
    for e in sc.localizers() {
        let t0 = std::time::Instant::now();
        let key = scenarios::results::RunKey {
            scenario: sc.spec.name.clone(),
            trial: 0,
            localizer: e.name.clone(),
        };
        let r = scenarios::runner::replay_entry(&log, e, &key, 7, &sc.spec.regions, None);
        let score = scenarios::scoring::score_tracking(&r.steps, &sc.spec.criterion);
        println!(
            "{:>20}: {:.2?} failure={:?} rmse={:?} lost={:.1}s",
            e.name,
            t0.elapsed(),
            r.failure,
            score.rmse_position_m,
            score.time_lost_s
        );
    }
}
