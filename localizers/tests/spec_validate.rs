//! `LocalizerSpec::validate` (what a scenario loader calls before anything is simulated)
//! refuses exactly what `build` refuses, naming the same parameter, for one value of every
//! class: range, ordering, finiteness, nested block, combination. Before it existed a scenario
//! loaded with any of these, and every run of the localizer failed at build time.
//!
//! Also: equal recovery gains (the chapter's blind detector) build, carry a note, and never
//! inject.

mod pf_support;

use std::sync::Arc;

use localizers::{Initialization, LocalizerError, LocalizerSpec, Pose2, build};
use pf_support::{asymmetric_map, mount, synth_scan};

fn spec(json: &str) -> LocalizerSpec {
    serde_json::from_str(json).unwrap_or_else(|e| panic!("{json}: {e}"))
}

fn refused_name(r: Result<(), LocalizerError>) -> Option<String> {
    match r {
        Ok(()) => None,
        Err(LocalizerError::InvalidParameter { name, .. }) => Some(name),
        Err(other) => Some(format!("other: {other}")),
    }
}

/// (spec, the parameter it must be refused for; `None`: valid).
const CASES: &[(&str, Option<&str>)] = &[
    (r#"{"type": "mcl"}"#, None),
    (r#"{"type": "amcl"}"#, None),
    (r#"{"type": "mixture_mcl"}"#, None),
    (r#"{"type": "grid"}"#, None),
    (r#"{"type": "nav2_amcl"}"#, None),
    (r#"{"type": "mcl", "kappa": 0.5}"#, Some("kappa")),
    (
        r#"{"type": "mcl", "max_particles": 0}"#,
        Some("max_particles"),
    ),
    (
        r#"{"type": "amcl", "max_particles": 100, "min_particles": 900}"#,
        Some("min_particles"),
    ),
    (
        r#"{"type": "amcl", "recovery_alpha_fast": 0.001, "recovery_alpha_slow": 0.1}"#,
        Some("recovery_alpha_slow"),
    ),
    (
        r#"{"type": "amcl", "recovery_alpha_fast": 1.5, "recovery_alpha_slow": 1.5}"#,
        Some("recovery_alpha_fast"),
    ),
    (r#"{"type": "mcl", "alpha1": -0.1}"#, Some("alpha1")),
    (r#"{"type": "mcl", "sigma_hit": 0.0}"#, Some("sigma_hit")),
    (
        r#"{"type": "mcl", "z_rand": 0.9}"#,
        Some("z_hit + z_short + z_max + z_rand"),
    ),
    (
        r#"{"type": "mcl", "laser_model_type": "beam", "do_beamskip": true}"#,
        Some("do_beamskip"),
    ),
    (
        r#"{"type": "amcl", "injector": "from_sensor", "from_sensor": {"z_hit": 2.0}}"#,
        Some("from_sensor.z_hit"),
    ),
    (r#"{"type": "mixture_mcl", "phi": 1.0}"#, Some("phi")),
    (
        r#"{"type": "mixture_mcl", "kde": {"min_bandwidth_xy": -1.0}}"#,
        Some("kde.min_bandwidth_xy"),
    ),
    (
        r#"{"type": "grid", "xy_resolution": -0.2}"#,
        Some("xy_resolution"),
    ),
    // The sensor proposal needs a range of its own; the measurement model takes <= 0 as
    // "the scan's".
    (
        r#"{"type": "mixture_mcl", "laser_max_range": -1.0}"#,
        Some("laser_max_range"),
    ),
    (
        r#"{"type": "amcl", "injector": "from_sensor", "laser_max_range": 0.0}"#,
        Some("laser_max_range"),
    ),
    (r#"{"type": "amcl", "laser_max_range": -1.0}"#, None),
    // The beam model ignores the likelihood field's parameters.
    (
        r#"{"type": "mcl", "laser_model_type": "beam", "laser_likelihood_max_dist": 0.0}"#,
        None,
    ),
];

#[test]
fn validate_refuses_what_build_refuses_by_the_same_name() {
    let map = Arc::new(asymmetric_map(0.05));
    for (json, want) in CASES {
        let s = spec(json);
        let v = refused_name(s.validate());
        assert_eq!(v.as_deref(), *want, "validate {json}");
        let b = refused_name(build(&s, map.clone(), mount(), 1).map(|_| ()));
        // `build` runs `validate` first; a nested name is spelled as the spec spells it.
        assert_eq!(b, v, "build {json}");
    }
}

#[test]
fn nan_is_refused_wherever_a_number_is_read() {
    for field in [
        "kappa",
        "sigma_hit",
        "alpha3",
        "pf_err",
        "update_min_d",
        "z_hit",
    ] {
        let mut s = match spec(r#"{"type": "amcl"}"#) {
            LocalizerSpec::Amcl(c) => c,
            _ => unreachable!(),
        };
        match field {
            "kappa" => s.kappa = f64::NAN,
            "sigma_hit" => s.sigma_hit = f64::NAN,
            "alpha3" => s.alpha3 = f64::NAN,
            "pf_err" => s.pf_err = f64::NAN,
            "update_min_d" => s.update_min_d = f64::NAN,
            _ => s.z_hit = f64::NAN,
        }
        let r = LocalizerSpec::Amcl(s).validate();
        assert!(r.is_err(), "{field} = NaN accepted");
    }
}

#[test]
fn equal_recovery_gains_are_a_blind_detector_that_never_injects() {
    let s = spec(r#"{"type": "amcl", "recovery_alpha_fast": 0.1, "recovery_alpha_slow": 0.1}"#);
    assert!(s.validate().is_ok());
    let notes = s.notes();
    assert_eq!(notes.len(), 1);
    assert!(notes[0].contains("blind by construction"), "{notes:?}");
    assert!(spec(r#"{"type": "amcl"}"#).notes().is_empty());
    // A drive where the scans turn to garbage half-way: the usual gains inject, these never.
    let map = Arc::new(asymmetric_map(0.05));
    let run = |s: &LocalizerSpec| {
        let mut l = build(s, map.clone(), mount(), 3).unwrap();
        let start = Pose2::new(1.0, 2.5, 0.0);
        l.initialize(&Initialization::Tracking {
            mean: start,
            covariance: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.003]],
        })
        .unwrap();
        let mut injected = 0;
        for i in 0..45 {
            let p = Pose2::new(1.0 + 0.05 * i as f64, 2.5, 0.0);
            let mut scan = synth_scan(&map, &mount(), &p, 180, 0.0, None);
            // Ten scans of garbage: two corrections at update_min_d 0.25 m.
            if (20..30).contains(&i) {
                for r in &mut scan.ranges {
                    *r = 0.3;
                }
            }
            let d = l.update(&p, &scan, false).unwrap();
            injected += d.injected;
            assert!(d.p_inject.unwrap_or(0.0) >= 0.0);
            if s.notes().is_empty() {
                continue;
            }
            assert_eq!(d.p_inject.unwrap_or(0.0), 0.0, "blind at scan {i}");
        }
        injected
    };
    assert_eq!(run(&s), 0);
    assert!(run(&spec(r#"{"type": "amcl"}"#)) > 0);
}
