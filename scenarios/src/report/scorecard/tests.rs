//! The scorecard's tests.

use super::format::{median, table, times};
use super::*;
use crate::results::{SimulationFailure, SimulationFailureKind, Summary, TaskKind};
use crate::scoring::Spread;

#[test]
fn table_aligns_columns() {
    let t = table(&["a", "bbb"], &[vec!["xxxx".into(), "y".into()]]);
    assert_eq!(t, "  a     bbb\n  ----  ---\n  xxxx  y\n");
}

#[test]
fn censored_median_prints_never() {
    let s = Spread::of(&[None, None, Some(1.0)]);
    assert_eq!(times(&s, 1), "never / never / 1.0");
    assert_eq!(median(&s, 0), "never");
    assert_eq!(median(&Spread::of(&[]), 0), "-");
    assert_eq!(median(&Spread::of(&[Some(2.0), None, Some(3.0)]), 1), "3.0");
}

/// Guards the denominators: a trial whose world could not be simulated used to be scored
/// as a failure of every localizer (2 of the 50 kidnaps, published as 48/50 for filters
/// that recovered 48 of 48); now it is counted apart and named.
/// Guards the intervals against copies: six twin-room trials that differed only in
/// their seeds' unused streams gave a deterministic localizer six identical runs, scored
/// 6/6 [0.61-1.00] as if they were six samples. A run that repeats an earlier trial step
/// for step is now counted once and shown as repeated.
#[test]
fn a_repeated_trial_is_counted_once() {
    use crate::results::RunResult;
    use crate::scoring::StepRecord;
    use localizers::Pose2;
    let steps: Vec<StepRecord> = (0..50)
        .map(|i| StepRecord {
            estimate: Some(Pose2::new(1.0, 2.0, 0.0)),
            mass: 1.0,
            ..StepRecord::without_estimate(i as f64 * 0.1, Pose2::new(1.0, 2.0, 0.0))
        })
        .collect();
    let mut other = steps.clone();
    other[7].estimate = Some(Pose2::new(1.0 + 1e-12, 2.0, 0.0));
    let run = RunResult::tracking_for_test;
    let runs = vec![
        run(0, &steps),
        run(1, &steps),
        run(2, &steps),
        run(3, &other),
    ];
    let s = Summary::from_runs(runs, 7, "g".into(), None);
    let a = s.aggregate("s", "l").unwrap();
    assert_eq!((a.runs, a.repeated_trials), (2, 2));
    assert_eq!((a.success.successes, a.success.trials), (2, 2));
    assert!(scorecard(&s).contains("2 (+2 repeated)"));
}

#[test]
fn a_failed_simulation_is_in_no_localizer_s_denominator() {
    use crate::results::{RunKey, RunResult};
    use crate::scoring::{LocalizedCriterion, StepRecord};
    use localizers::Pose2;
    let c = LocalizedCriterion::default();
    let key = |trial| RunKey {
        scenario: "k".into(),
        trial,
        localizer: "amcl".into(),
    };
    // Two trials tracked perfectly for 5 s (at different places: distinct experiments),
    // one that could not be simulated.
    let steps = |t: u32| -> Vec<StepRecord> {
        let p = Pose2::new(1.0 + f64::from(t), 2.0, 0.0);
        (0..50)
            .map(|i| StepRecord {
                estimate: Some(p),
                mass: 1.0,
                ..StepRecord::without_estimate(i as f64 * 0.1, p)
            })
            .collect()
    };
    let ok = |t| {
        RunResult::score(
            key(t),
            TaskKind::Tracking,
            "amcl",
            "d".into(),
            &steps(t),
            None,
            None,
            None,
            &c,
        )
    };
    let failed = RunResult::simulation_failed(
        key(2),
        TaskKind::Tracking,
        "amcl",
        "d".into(),
        SimulationFailure {
            kind: SimulationFailureKind::Tour,
            message: "no reachable goal for the random tour".into(),
        },
        &c,
    );
    assert!(!failed.success());
    let s = Summary::from_runs(vec![ok(0), ok(1), failed], 7, "g".into(), None);
    let a = s.aggregate("k", "amcl").unwrap();
    assert_eq!((a.runs, a.simulation_failures, a.failures), (2, 1, 0));
    assert_eq!((a.success.successes, a.success.trials), (2, 2));
    let card = scorecard(&s);
    assert!(card.contains("2 (+1 sim failed)"), "{card}");
    // The title says the criterion the runs were scored with.
    assert!(
        card.contains(
            "TRACKING (localized = within 0.3 m and 10 deg; success = localized >= 95% of scans"
        ),
        "{card}"
    );
    let mut strict = LocalizedCriterion {
        max_position_error_m: 0.1,
        hold_s: 3.0,
        ..c
    };
    let r = |k, c: &LocalizedCriterion| {
        RunResult::score(
            key(k),
            TaskKind::Kidnapped,
            "amcl",
            "d".into(),
            &steps(k),
            None,
            None,
            Some(1.0),
            c,
        )
    };
    let ks = Summary::from_runs(vec![r(0, &strict), r(1, &strict)], 7, "g".into(), None);
    let kc = scorecard(&ks);
    let title = "KIDNAPPED (localized = within 0.1 m and 10 deg; recovered = localized again \
                     and staying so 3 s";
    assert!(kc.contains(title), "{kc}");
    assert_eq!(ks.aggregates[0].criterion, Some(strict));
    strict.hold_s = 1.0;
    let mut other = r(1, &c);
    other.key.scenario = "k2".into();
    let mixed = Summary::from_runs(vec![r(0, &strict), other], 7, "g".into(), None);
    assert!(scorecard(&mixed).contains("criteria differ by scenario"));
    assert!(
        card.contains("k trial 2 (master seed 7): no reachable goal for the random tour"),
        "{card}"
    );
}

#[test]
fn cost_table_takes_peaks_and_shares_over_a_label_s_runs() {
    use crate::results::{RunKey, RunResult};
    use crate::scoring::{LocalizedCriterion, StepRecord};
    use localizers::Pose2;
    // Two runs of `amcl`: 10 scans each, 5 resp. 10 corrected at 1 ms resp. 3 ms, 100
    // resp. 400 particles, 1 MiB resp. 3 MiB; one run of `grid` with no memory figure.
    let run = |scenario: &str, loc: &str, corrected: usize, ms: f64, n: usize, mem| {
        let steps: Vec<StepRecord> = (0..10)
            .map(|i| StepRecord {
                t: i as f64 * 0.1,
                true_pose: Pose2::new(0.0, 0.0, 0.0),
                estimate: Some(Pose2::new(0.0, 0.0, 0.0)),
                mass: 1.0,
                p_inject: None,
                lost_signal: false,
                update_ms: ms,
                corrected: i < corrected,
                particle_count: n,
                region_mass: None,
                telemetry: Default::default(),
            })
            .collect();
        let key = RunKey {
            scenario: scenario.into(),
            trial: 0,
            localizer: loc.into(),
        };
        RunResult::score(
            key,
            TaskKind::Tracking,
            "amcl",
            "d".into(),
            &steps,
            None,
            mem,
            None,
            &LocalizedCriterion::default(),
        )
    };
    let s = Summary::from_runs(
        vec![
            run("a", "amcl", 5, 1.0, 100, Some(1 << 20)),
            run("b", "amcl", 10, 3.0, 400, Some(3 << 20)),
            run("a", "grid", 10, 2.0, 50, None),
        ],
        1,
        "g".into(),
        None,
    );
    let t = cost_table(&s);
    let amcl = t
        .lines()
        .find(|l| l.trim_start().starts_with("amcl"))
        .unwrap();
    let cells: Vec<&str> = amcl
        .split("  ")
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .collect();
    assert_eq!(
        cells,
        ["amcl", "2", "75%", "2.00 / 3.00", "250 / 400", "3.00"],
        "{t}"
    );
    let grid = t
        .lines()
        .find(|l| l.trim_start().starts_with("grid"))
        .unwrap();
    assert!(grid.trim_end().ends_with('-'), "{t}");
    // The aggregate carries the same peaks for summary.json readers.
    let agg = s.aggregate("b", "amcl").unwrap();
    assert_eq!((agg.particles_max, agg.corrected_share), (400, 1.0));
}
