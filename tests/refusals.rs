//! Values a localizer (or the world) would refuse are refused by `locbench run` before
//! anything is simulated: exit code 2, the message at the value's own `file:line:column` and
//! field, no results directory written. One case per class of check (range, ordering,
//! finiteness, enum, nested block, combination, defaults, world blocks). These used to load,
//! run every trial, score the localizer as failed at every run, and exit 0.
//!
//! And the one value that stopped being refused: equal recovery gains (the chapter's blind
//! detector) run, with a printed note.

use std::path::PathBuf;
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-refuse-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A valid tiny tracking scenario; `extra` is appended as its last top-level lines (line 10 on).
fn scenario(extra: &str) -> String {
    format!(
        "name: refuse\ntrials: 1\nduration_s: 2\nroute:\n  waypoints: [[2.0, 3.0], [3.75, 3.2]]\n  max_speed_mps: 0.5\ntask: {{type: tracking}}\nlocalizers:\n  - {{name: ok, spec: {{type: mcl, max_particles: 100}}}}\n{extra}"
    )
}

/// Runs `locbench run` on `text`; returns (exit code, stderr, whether --out was created).
fn run(name: &str, text: &str) -> (Option<i32>, String, bool) {
    let d = tmp(name);
    let file = d.join("s.yaml");
    std::fs::write(&file, text).unwrap();
    let out = d.join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_locbench"))
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .args(["-q", "--replay", "none", "--no-report"])
        .output()
        .expect("runs the binary");
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
        out.exists(),
    )
}

/// The 1-based `line:column` of the value of the first `key: ` from line 10 on.
fn value_at(text: &str, key: &str) -> String {
    let needle = format!("{key}: ");
    for (i, line) in text.lines().enumerate().skip(9) {
        if let Some(c) = line.find(&needle) {
            return format!("{}:{}", i + 1, c + needle.len() + 1);
        }
    }
    panic!("no {needle:?} in {text}")
}

/// Asserts a refusal at the value of the key `at` naming `field`, with `expected` in the
/// message.
fn refused(name: &str, entry: &str, at: &str, field: &str, expected: &str) {
    let text = scenario(entry);
    let at = value_at(&text, at);
    let (code, err, wrote) = run(name, &text);
    assert_eq!(code, Some(2), "{name}: {err}");
    assert!(
        err.contains(&format!("s.yaml:{at}: field `{field}`")),
        "{name}: {err}"
    );
    assert!(err.contains(expected), "{name}: {err}");
    assert!(!wrote, "{name}: a results directory was written");
}

#[test]
fn a_value_out_of_range_is_refused_at_its_line() {
    refused(
        "kappa",
        "  - name: b\n    spec:\n      type: mcl\n      kappa: 0.5\n",
        "kappa",
        "localizers[1].spec.kappa",
        "a finite tempering exponent >= 1, found 0.5",
    );
    refused(
        "zero_particles",
        "  - name: b\n    spec: {type: mcl, max_particles: 0}\n",
        "max_particles",
        "localizers[1].spec.max_particles",
        "at least 1 particle",
    );
    refused(
        "grid_cell",
        "  - name: b\n    spec: {type: grid, xy_resolution: -0.2}\n",
        "xy_resolution",
        "localizers[1].spec.xy_resolution",
        "found -0.2",
    );
    refused(
        "phi",
        "  - name: b\n    spec: {type: mixture_mcl, phi: 1.5}\n",
        "phi",
        "localizers[1].spec.phi",
        "a share in [0, 1)",
    );
}

#[test]
fn an_ordering_is_refused_at_the_later_value() {
    refused(
        "min_max",
        "  - name: b\n    spec: {type: amcl, max_particles: 100, min_particles: 900}\n",
        "min_particles",
        "localizers[1].spec.min_particles",
        "at most max_particles = 100, found 900",
    );
    refused(
        "alphas",
        "  - name: b\n    spec: {type: amcl, recovery_alpha_fast: 0.001, recovery_alpha_slow: 0.1}\n",
        "recovery_alpha_slow",
        "localizers[1].spec.recovery_alpha_slow",
        "a gain <= recovery_alpha_fast = 0.001",
    );
}

#[test]
fn a_non_finite_value_is_refused() {
    refused(
        "nan",
        "  - name: b\n    spec: {type: mcl, sigma_hit: .nan}\n",
        "sigma_hit",
        "localizers[1].spec.sigma_hit",
        "found NaN",
    );
}

#[test]
fn an_unknown_enum_value_is_refused() {
    let (code, err, wrote) = run(
        "enum",
        &scenario("  - name: b\n    spec: {type: mcl, laser_model_type: laser}\n"),
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("s.yaml:11:"), "{err}");
    assert!(err.contains("laser_model_type"), "{err}");
    assert!(!wrote);
}

#[test]
fn a_nested_block_and_a_combination_are_refused_by_name() {
    refused(
        "from_sensor",
        "  - name: b\n    spec: {type: amcl, injector: from_sensor, from_sensor: {z_hit: 2.0}}\n",
        "z_hit",
        "localizers[1].spec.from_sensor.z_hit",
        "a weight in [0, 1]",
    );
    refused(
        "beamskip",
        "  - name: b\n    spec: {type: mcl, laser_model_type: beam, do_beamskip: true}\n",
        "do_beamskip",
        "localizers[1].spec.do_beamskip",
        "likelihood_field_prob",
    );
}

#[test]
fn a_default_that_conflicts_is_refused_at_its_localizer() {
    // min_particles defaults to 500, above the 100 given: pointed at the spec mapping, said
    // not to be in the file.
    refused(
        "default",
        "  - name: b\n    spec: {type: amcl, max_particles: 100}\n",
        "spec",
        "localizers[1].spec.min_particles",
        "found 500 (not in this file",
    );
}

#[test]
fn world_blocks_without_a_location_of_their_own_are_located() {
    refused(
        "ticks",
        "odometry: {ticks_per_rev: 0}\n",
        "ticks_per_rev",
        "odometry.ticks_per_rev",
        "at least 1",
    );
    // The drive's checks ran at every trial's spawn: each simulation failed instead.
    refused(
        "drive",
        "robot: {drive: {max_acceleration: -1.0}}\n",
        "max_acceleration",
        "robot.drive.max_acceleration",
        "a drive this robot accepts",
    );
}

#[test]
fn equal_recovery_gains_run_with_a_note() {
    let (code, err, wrote) = run(
        "blind",
        &scenario(
            "  - name: b\n    spec: {type: amcl, recovery_alpha_fast: 0.05, recovery_alpha_slow: 0.05}\n",
        ),
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(wrote);
    assert!(
        err.contains("note: refuse: localizer b: recovery_alpha_fast = recovery_alpha_slow = 0.05")
            && err.contains("blind by construction"),
        "{err}"
    );
}

/// The pre-run check accepts what it must: the built-in crowd scenario's sweep variants,
/// whose labelled names (`crowd[crowd.people=5]`) a scenario file's `name` may not have. The
/// first version of the check refused them, and with them `locbench` itself.
#[test]
fn sweep_variants_pass_the_pre_run_check() {
    let o = Command::new(env!("CARGO_BIN_EXE_locbench"))
        .args([
            "suite",
            "--only",
            "crowd",
            "--trials",
            "1",
            "--no-write",
            "-q",
        ])
        .output()
        .expect("runs the binary");
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}
