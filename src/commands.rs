//! What each subcommand does besides running scenarios (`run.rs`) and merging (`merge.rs`):
//! one function per command, each a few library calls into `scenarios`, `world` or `robots`
//! that returns how it ended. Exit codes are decided in `outcome.rs` only.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use scenarios::report::{Summary, Tolerances, compare};
use scenarios::results::READABLE_SCHEMA_VERSIONS;

use crate::cli::{CompareArgs, InspectArgs, ScanArgs};
use crate::outcome::Outcome;

/// `locbench compare`: the tolerances from the file and the flags, the comparison printed (and
/// drawn with `--html`); regressions are the outcome.
pub(crate) fn compare_command(a: &CompareArgs) -> Result<Outcome> {
    let mut t = match &a.tolerances {
        Some(f) => Tolerances::from_yaml_file(f)?,
        None => Tolerances::default(),
    };
    t.rmse_share = a.rmse_tolerance.unwrap_or(t.rmse_share);
    t.time_share = a.time_tolerance.unwrap_or(t.time_share);
    t.cost_share = a.cost_tolerance.or(t.cost_share);
    t.validate()
        .map_err(|e| anyhow::anyhow!("tolerances: {e}"))?;
    let (b, n) = read_summaries_to_compare(&a.baseline, &a.new)?;
    let c = compare(&b, &n, &t);
    print!("{}", c.render());
    if let Some(file) = &a.html {
        scenarios::visual::report::write_compare_page(&b, &n, &c, file)?;
        println!("comparison page: {}", file.display());
    }
    Ok(if c.regressions.is_empty() {
        Outcome::Success
    } else {
        Outcome::Regressions
    })
}

/// `locbench report`: the report page of a results directory, with the files it expected and
/// did not find named.
pub(crate) fn report_command(results: &Path, out: Option<PathBuf>, png: bool) -> Result<Outcome> {
    let out = out.unwrap_or_else(|| results.to_path_buf());
    let r = scenarios::visual::report::write_report(
        results,
        &out,
        &scenarios::visual::report::ReportOptions {
            png,
            ..Default::default()
        },
    )?;
    if !r.missing.is_empty() {
        eprintln!(
            "{}: {} expected files are missing (listed on the page), e.g. {}",
            results.display(),
            r.missing.len(),
            r.missing[0]
        );
    }
    println!("report: {}", r.index.display());
    Ok(Outcome::Success)
}

/// `locbench map export`: the map in ROS map_server form; says so on stderr when the map is
/// resampled to another cell size.
pub(crate) fn map_export(req: world::commands::ExportRequest) -> Result<Outcome> {
    let e = world::commands::map_export(&req)?;
    if let Some(own) = e.resampled_from {
        eprintln!("resampling from {own} m to {} m", e.resolution);
    }
    println!("{}\n{}", e.yaml.display(), e.pgm.display());
    Ok(Outcome::Success)
}

/// `locbench map show`: the map as a PNG.
pub(crate) fn map_show(
    map: Option<&Path>,
    image_dir: Option<&Path>,
    out: &Path,
    doors: &[(String, bool)],
) -> Result<Outcome> {
    world::commands::map_show(map, image_dir, out, doors)?;
    println!("{}", out.display());
    Ok(Outcome::Success)
}

/// `locbench scan`: one scan at a pose, as JSON.
pub(crate) fn scan_command(a: ScanArgs) -> Result<Outcome> {
    if a.noise != "on" && a.noise != "off" {
        bail!("--noise {:?}: expected on or off", a.noise);
    }
    let s = world::commands::scan(&world::commands::ScanRequest {
        map: a.map,
        image_dir: a.map_image_dir,
        pose: world::Pose2::new(a.x, a.y, a.yaw),
        noise: a.noise == "on",
        doors: a.door,
        people: a.people,
        seed: a.seed,
    })?;
    println!("{}", s.to_json());
    Ok(Outcome::Success)
}

/// `locbench score`: a trajectory produced elsewhere scored against a trial's truth.
pub(crate) fn score_command(
    run_dir: &Path,
    estimate: &Path,
    topic: Option<&str>,
    name: &str,
) -> Result<Outcome> {
    let s = scenarios::imported::score_external(run_dir, estimate, topic, name)?;
    println!("{}", describe_scored(&s));
    Ok(Outcome::Success)
}

/// `locbench robot inspect`: what is derived from a URDF (or the built-in Rusty), with the
/// command line's overrides. With `--json` a refusal is JSON on stderr too
/// (`{"error": {"kind", "message"}}`), so a script reads one format either way.
pub(crate) fn robot_inspect(a: &InspectArgs) -> Result<Outcome> {
    let options = robots::UrdfOptions {
        base_link: None,
        drive_joints: a.drive_joints.clone().map(|(l, r)| [l, r]),
        laser_link: a.laser_link.clone(),
        footprint: a.footprint_radius.map(|radius| {
            vec![robots::FootprintShape::Circle {
                x: 0.0,
                y: 0.0,
                radius,
            }]
        }),
        wheel_radius: a.wheel_radius,
        wheel_separation: a.wheel_separation,
    };
    let model = match &a.file {
        Some(f) => robots::RobotModel::from_urdf_file(f, &options),
        None if options != robots::UrdfOptions::default() => {
            bail!(
                "the overrides (--laser-link, --drive-joints, --footprint-radius, --wheel-*) need a URDF file"
            )
        }
        None => Ok(robots::RobotModel::rusty()),
    };
    let model = match model {
        Ok(m) => m,
        Err(e) if a.json => {
            let v = serde_json::json!({"error": {"kind": e.kind(), "message": e.to_string()}});
            eprintln!("{}", serde_json::to_string_pretty(&v)?);
            return Err(crate::outcome::Reported.into());
        }
        Err(e) => return Err(e.into()),
    };
    let report = robots::inspect::report(&model);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!("{report}");
    }
    Ok(Outcome::Success)
}

/// The text of `summary.json` in a results directory, or of the file itself.
fn summary_text(p: &Path) -> Result<(std::path::PathBuf, String)> {
    let file = if p.is_dir() {
        p.join("summary.json")
    } else {
        p.to_path_buf()
    };
    let text = std::fs::read_to_string(&file)
        .with_context(|| format!("{}: cannot read", file.display()))?;
    Ok((file, text))
}

/// Reads the two summaries `compare` is given, refusing two schema versions first unless this
/// build reads both (2 and 3 differ only in how a failure is stored): other versions' fields
/// mean different things, so a comparison across them would flag or hide changes the
/// localizer did not make.
pub(crate) fn read_summaries_to_compare(base: &Path, new: &Path) -> Result<(Summary, Summary)> {
    let (bf, bt) = summary_text(base)?;
    let (nf, nt) = summary_text(new)?;
    if let (Ok(b), Ok(n)) = (
        Summary::schema_version_of(&bt),
        Summary::schema_version_of(&nt),
    ) && b != n
        && !(READABLE_SCHEMA_VERSIONS.contains(&b) && READABLE_SCHEMA_VERSIONS.contains(&n))
    {
        bail!(
            "cannot compare {} (schema_version {b}) with {} (schema_version {n}): the scores of \
             two schema versions are not comparable; re-run the baseline with this locbench \
             (schema_version {})",
            bf.display(),
            nf.display(),
            scenarios::report::SCHEMA_VERSION
        );
    }
    Ok((
        Summary::from_json_readable(&bt, &bf.display().to_string())?,
        Summary::from_json_readable(&nt, &nf.display().to_string())?,
    ))
}

/// One line per figure of a `locbench score` result.
pub(crate) fn describe_scored(s: &scenarios::imported::Scored) -> String {
    let r = &s.result;
    let opt = |v: Option<f64>, unit: &str| v.map_or("-".to_string(), |x| format!("{x:.3} {unit}"));
    let mut out = format!(
        "{} ({}): {} scans, position RMSE {}, heading RMSE {}, lost {:.1} s, success {}",
        r.key.path(),
        s.from,
        r.steps,
        opt(r.tracking.rmse_position_m, "m"),
        opt(r.tracking.rmse_heading_deg, "deg"),
        r.tracking.time_lost_s,
        r.success()
    );
    if let Some(g) = r.global {
        out += &format!(
            "\nglobal: converged after {}",
            opt(g.time_to_converge_s, "s")
        );
    }
    if let Some(k) = r.kidnap {
        out += &format!("\nkidnap: recovered after {}", opt(k.recovery_time_s, "s"));
    }
    out + &format!(
        "\nwrote {} and {}",
        s.run_dir.display(),
        s.summary_path.display()
    )
}
