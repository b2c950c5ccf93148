//! Nav2 parameter files in: Nav2's own `nav2_params.yaml` (humble and main, from
//! `../shared/fixtures/nav2/`; skipped with a message where absent) read into `type: nav2_amcl`
//! with every mapped value pinned; wildcard and namespaced blocks; `nav2_params:` in a scenario
//! (relative paths, overrides, refusals); and an end-to-end tracking run.

use std::path::{Path, PathBuf};

use localizers::Nav2Note;
use localizers::PfZKind;
use localizers::{LaserModelType, LocalizerSpec, Nav2AmclConfig, RobotModelType};
use scenarios::events::Silent;
use scenarios::runner::{RunOptions, prepare, run};
use scenarios::spec::{load_file, load_file_noted, parse_nav2_params, read_nav2_params};

fn fixture(name: &str) -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../shared/fixtures/nav2")
        .join(name);
    if p.is_file() {
        Some(p)
    } else {
        println!("SKIP: {} is absent (the shared Nav2 fixtures)", p.display());
        None
    }
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-nav2-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn note_keys(notes: &[Nav2Note]) -> Vec<&str> {
    notes.iter().map(|n| n.key.as_str()).collect()
}

/// Every value of the `amcl` section of Nav2's shipped file, as mapped.
fn assert_nav2_shipped_values(c: &Nav2AmclConfig) {
    assert_eq!([c.alpha1, c.alpha2, c.alpha3, c.alpha4, c.alpha5], [0.2; 5]);
    assert_eq!(c.beam_skip_distance, 0.5);
    assert_eq!(c.beam_skip_error_threshold, 0.9);
    assert_eq!(c.beam_skip_threshold, 0.3);
    assert!(!c.do_beamskip);
    assert_eq!(c.lambda_short, 0.1);
    assert_eq!(c.laser_likelihood_max_dist, 2.0);
    assert_eq!(c.laser_max_range, 100.0);
    assert_eq!(c.laser_min_range, -1.0);
    assert_eq!(c.laser_model_type, LaserModelType::LikelihoodField);
    assert_eq!(c.max_beams, 60);
    assert_eq!(c.max_particles, 2000);
    assert_eq!(c.min_particles, 500);
    assert_eq!(c.pf_err, 0.05);
    assert_eq!((c.pf_z, c.pf_z_kind), (0.99, PfZKind::ZValue));
    assert_eq!(c.recovery_alpha_fast, 0.0);
    assert_eq!(c.recovery_alpha_slow, 0.0);
    assert_eq!(c.resample_interval, 1);
    assert_eq!(c.robot_model_type, RobotModelType::Differential);
    assert_eq!(c.sigma_hit, 0.2);
    assert_eq!(c.update_min_a, 0.2);
    assert_eq!(c.update_min_d, 0.25);
    assert_eq!(c.z_hit, 0.5);
    assert_eq!(c.z_max, 0.05);
    assert_eq!(c.z_rand, 0.5);
    assert_eq!(c.z_short, 0.05);
    assert!(c.kld);
}

#[test]
fn nav2s_main_params_file_maps_every_amcl_value() {
    let Some(f) = fixture("nav2_params_main.yaml") else {
        return;
    };
    let p = read_nav2_params(&f).unwrap();
    assert_nav2_shipped_values(&p.config);
    // The shipped file is Nav2's defaults: the preset must equal it.
    assert_eq!(p.config, Nav2AmclConfig::default());
    assert_eq!(
        note_keys(&p.notes),
        [
            "base_frame_id",
            "global_frame_id",
            "odom_frame_id",
            "random_seed",
            "save_pose_rate",
            "tf_broadcast",
            "transform_tolerance",
            "introspection_mode",
            "scan_topic",
        ]
    );
    assert!(
        p.notes
            .iter()
            .all(|n| n.note.starts_with("has no effect here: "))
    );
}

#[test]
fn nav2s_humble_params_file_maps_every_amcl_value() {
    let Some(f) = fixture("nav2_params_humble.yaml") else {
        return;
    };
    let p = read_nav2_params(&f).unwrap();
    assert_nav2_shipped_values(&p.config);
    assert_eq!(p.config, Nav2AmclConfig::default());
    let keys = note_keys(&p.notes);
    assert_eq!(keys[0], "use_sim_time");
    assert!(!keys.contains(&"random_seed") && !keys.contains(&"introspection_mode"));
    assert!(keys.contains(&"tf_broadcast") && keys.contains(&"transform_tolerance"));
}

const LAYERED: &str = r#"
/**:
  ros__parameters:
    use_sim_time: True
    max_particles: 1000
    other_nodes_param: 3
amcl:
  ros__parameters:
    max_particles: 1500
    do_beamskip: True
    laser_model_type: likelihood_field_prob
    initial_pose: {x: 1.0, y: 2.0, z: 0.0, yaw: 0.5}
robot1:
  amcl:
    ros__parameters:
      min_particles: 100
/robot2/amcl:
  ros__parameters:
    pf_z: 3
    robot_model_type: "nav2_amcl::OmniMotionModel"
controller_server:
  ros__parameters:
    not_amcl: 1
"#;

#[test]
fn wildcard_and_namespaced_blocks_apply_in_file_order() {
    let p = parse_nav2_params(LAYERED, Path::new("layered.yaml")).unwrap();
    let c = &p.config;
    assert_eq!(
        c.max_particles, 1500,
        "the amcl block after the wildcard wins"
    );
    assert!(c.do_beamskip, "Python-style True");
    assert_eq!(c.laser_model_type, LaserModelType::LikelihoodFieldProb);
    assert_eq!(c.min_particles, 100, "nested namespace");
    assert_eq!(c.pf_z, 3.0, "an integer for a double, as a raw z");
    assert_eq!(c.robot_model_type, RobotModelType::Omni);
    assert_eq!(
        note_keys(&p.notes),
        [
            "use_sim_time",
            "other_nodes_param",
            "initial_pose.x",
            "initial_pose.y",
            "initial_pose.z",
            "initial_pose.yaw",
        ]
    );
    assert!(p.notes[1].note.contains("wildcard"), "{:?}", p.notes[1]);
    assert_eq!(
        p.note_lines()[0],
        "layered.yaml: `use_sim_time` has no effect here: every clock here is the simulation's"
    );
    // A later wildcard block wins over an earlier amcl block.
    let later = "amcl:\n  ros__parameters:\n    max_beams: 30\n/**:\n  ros__parameters:\n    max_beams: 90\n";
    let p = parse_nav2_params(later, Path::new("l.yaml")).unwrap();
    assert_eq!(p.config.max_beams, 90);
}

#[test]
fn bad_params_files_are_refused_naming_file_key_and_expectation() {
    let e = |text: &str| {
        parse_nav2_params(text, Path::new("p.yaml"))
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        e("amcl:\n  ros__parameters:\n    laser_max_beams: 30\n"),
        "p.yaml: `amcl.ros__parameters.laser_max_beams`: unknown AMCL parameter \
         `laser_max_beams` (not a Nav2 amcl parameter in humble or main)"
    );
    assert_eq!(
        e("/robot1/amcl:\n  ros__parameters:\n    max_particles: lots\n"),
        "p.yaml: `/robot1/amcl.ros__parameters.max_particles`: parameter `max_particles`: \
         expected a non-negative integer, found the string \"lots\""
    );
    assert_eq!(
        e("amcl:\n  ros__parameters:\n    do_beamskip: 1\n"),
        "p.yaml: `amcl.ros__parameters.do_beamskip`: parameter `do_beamskip`: expected a bool \
         (true/false, True/False), found the integer 1"
    );
    assert_eq!(
        e("bt_navigator:\n  ros__parameters:\n    x: 1\n"),
        "p.yaml: no `amcl: ros__parameters:` section (nor a `/**: ros__parameters:` one)"
    );
    let missing = read_nav2_params(Path::new("/nonexistent/nav2.yaml"))
        .unwrap_err()
        .to_string();
    assert!(
        missing.starts_with("/nonexistent/nav2.yaml: cannot read"),
        "{missing}"
    );
}

fn scenario(localizers: &str) -> String {
    format!(
        "name: nav2_short\ntrials: 2\nduration_s: 8\nlidar: {{noise: {{sigma_hit: 0.01}}}}\n\
         route:\n  waypoints: [[2.0, 3.0], [3.75, 3.2], [3.75, 4.75], [5.5, 4.75]]\n  \
         max_speed_mps: 0.5\n\
         task: {{type: tracking, initial_sigma_xy_m: 0.05, initial_sigma_yaw_deg: 2}}\n\
         localizers:\n{localizers}"
    )
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_scenario_reads_nav2_params_relative_to_itself_with_overrides() {
    let d = tmp("relative");
    write(
        &d,
        "p.yaml",
        "amcl:\n  ros__parameters:\n    max_particles: 1200\n    min_particles: 400\n    tf_broadcast: false\n",
    );
    let sc = write(
        &d,
        "s.yaml",
        &scenario(
            "  - {name: a, spec: {nav2_params: p.yaml}}\n  - {name: b, spec: {type: nav2_amcl, nav2_params: p.yaml, max_particles: 900, chi_rej: 0.5, z_rand: 0.4}}\n",
        ),
    );
    let (loaded, notes) = load_file_noted(&sc).unwrap();
    let l = loaded.localizers();
    let Some(LocalizerSpec::Nav2Amcl(a)) = &l[0].spec else {
        panic!("{:?}", l[0])
    };
    assert_eq!((a.max_particles, a.min_particles), (1200, 400));
    assert_eq!(a.laser_model_type, LaserModelType::LikelihoodField);
    let Some(LocalizerSpec::Nav2Amcl(b)) = &l[1].spec else {
        panic!("{:?}", l[1])
    };
    assert_eq!(
        (b.max_particles, b.min_particles),
        (900, 400),
        "the spec's key wins"
    );
    assert_eq!(b.chi_rej, Some(0.5));
    // One note per read (the CLI prints each distinct line once).
    assert_eq!(notes.len(), 2);
    assert!(notes[0].ends_with("p.yaml: `tf_broadcast` has no effect here: there is no tf tree to publish map -> odom to"), "{notes:?}");
}

#[test]
fn bad_nav2_params_in_a_scenario_are_refused_naming_both_files() {
    let d = tmp("refusals");
    write(
        &d,
        "bad.yaml",
        "amcl:\n  ros__parameters:\n    z_hit: high\n",
    );
    write(&d, "ok.yaml", "amcl:\n  ros__parameters:\n    z_hit: 0.6\n");
    let err = |locs: &str| {
        let sc = write(&d, "s.yaml", &scenario(locs));
        load_file(&sc).unwrap_err().to_string()
    };
    let s = d.join("s.yaml").display().to_string();
    let e = err("  - {name: a, spec: {nav2_params: missing.yaml}}\n");
    assert!(e.starts_with(&format!("{s}:10:")), "{e}");
    assert!(e.contains("field `localizers[0].spec.nav2_params`"), "{e}");
    assert!(e.contains("missing.yaml: cannot read"), "{e}");
    let e = err("  - {name: a, spec: {nav2_params: bad.yaml}}\n");
    assert!(
        e.contains("bad.yaml: `amcl.ros__parameters.z_hit`: parameter `z_hit`: expected a number, found the string \"high\""),
        "{e}"
    );
    assert!(e.starts_with(&s), "{e}");
    // `nav2_params` belongs to nav2_amcl: with another type first it is that type's unknown
    // key; with the type after it, the type is refused.
    let e = err("  - {name: a, spec: {type: amcl, nav2_params: bad.yaml}}\n");
    assert!(
        e.contains("field `localizers[0].spec.nav2_params`: unknown field `nav2_params`"),
        "{e}"
    );
    let e = err("  - {name: a, spec: {nav2_params: ok.yaml, type: amcl}}\n");
    assert!(e.contains("field `localizers[0].spec.type`"), "{e}");
    assert!(e.contains("remove `type: amcl`"), "{e}");
    let e = err("  - name: a\n    spec:\n      nav2_params: ok.yaml\n      max_particles: lots\n");
    assert!(e.starts_with(&format!("{s}:13:")), "{e}");
    assert!(e.contains("localizers[0].spec.max_particles"), "{e}");
}

#[test]
fn nav2s_own_params_file_tracks_a_short_loop_end_to_end() {
    let Some(f) = fixture("nav2_params_main.yaml") else {
        return;
    };
    let d = tmp("e2e");
    let sc = write(
        &d,
        "s.yaml",
        &scenario(&format!(
            "  - {{name: nav2, spec: {{nav2_params: {}}}}}\n",
            f.display()
        )),
    );
    let loaded = load_file(&sc).unwrap();
    let p = prepare(&loaded).unwrap();
    let opts = RunOptions {
        master_seed: 3,
        git_revision: Some("test".into()),
        ..RunOptions::default()
    };
    let s = run(&[p], &opts, &Silent);
    assert_eq!(s.runs.len(), 2);
    // Tracks: every run localized (0.3 m, 10 deg) at >= 90% of its 80 scans, RMSE < 0.3 m.
    for r in &s.runs {
        assert!(r.failure.is_none(), "{:?}", r.failure);
        assert_eq!(r.steps, 80);
        assert!(
            r.tracking.localized_share >= 0.9,
            "{:?}: {:?}",
            r.key,
            r.tracking
        );
    }
    let a = s.aggregate("nav2_short", "nav2").unwrap();
    let rmse = a.rmse_position_m.max.unwrap();
    assert!(rmse < 0.3, "rmse {rmse} m");
}
