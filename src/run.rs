//! Running scenarios from the command line, and reading result directories back.

use std::path::Path;

use anyhow::{Context, Result, bail};
use scenarios::events::{Reporter, Reporters, Silent};
use scenarios::external::ExternalSpec;
use scenarios::report::{
    ProgressReporter, ResultsDir, ResultsDirOptions, ScorecardPrinter, Summary,
};
use scenarios::rosbag::MAX_PUBLISHED_PARTICLES;
use scenarios::runner::{RunOptions, prepare, run};
use scenarios::spec::{LoadedScenario, LocalizerEntry, apply_set, is_valid_label, parse_set};
use scenarios::suite::add_localizers;
use scenarios::visual::report::{ReportOptions, write_report};
use scenarios::visual::{ReplayMode, ReplayWriter};

use crate::cli::RunArgs;
use crate::outcome::Outcome;

/// Filters, sweeps and runs `scenarios` with the command line's options, then prints the
/// scorecard (and writes the results directory unless `--no-write`).
pub(crate) fn run_scenarios(mut scenarios: Vec<LoadedScenario>, a: &RunArgs) -> Result<Outcome> {
    if let Some(p) = &a.nav2_params {
        crate::nav2::add_nav2_localizer(&mut scenarios, p)?;
    }
    if !a.only.is_empty() {
        scenarios.retain(|s| a.only.iter().any(|o| s.seed_name.starts_with(o.as_str())));
        if scenarios.is_empty() {
            bail!("--only {:?} matches no scenario", a.only);
        }
    }
    for s in &a.sets {
        let set = parse_set(s)?;
        scenarios = apply_set(scenarios, &set)?;
    }
    if let Some(line) = &a.localizer_cmd {
        let spec = ExternalSpec::new(
            ExternalSpec::split_command_line(line)
                .map_err(|e| anyhow::anyhow!("--localizer-cmd: {e}"))?,
        );
        spec.resolve_program()
            .map_err(|e| anyhow::anyhow!("--localizer-cmd: cannot start {e}"))?;
        let entry = LocalizerEntry {
            name: a.localizer_name.clone(),
            spec: None,
            external: Some(spec),
            custom: None,
        };
        if !is_valid_label(&entry.name) {
            bail!(
                "--localizer-name {:?}: expected a label of letters, digits, `_`, `-`, `.`",
                entry.name
            );
        }
        for s in &mut scenarios {
            add_localizers(s, std::slice::from_ref(&entry), false)?;
        }
    }
    if let Some(n) = a.trials {
        if n == 0 {
            bail!("--trials must be at least 1");
        }
        for s in &mut scenarios {
            s.spec.trials.value = n;
        }
    }
    let resolved = crate::partition::resolve(a.partition.as_deref(), a.partition_count)?;
    if !a.quiet
        && let Some((p, source)) = &resolved
    {
        eprintln!("partition {p} ({}: {:?})", source.scheme, source.variables);
    }
    let (partition, partition_source) = resolved.unzip();
    // Everything is checked before anything runs: the values again, now that --set,
    // --nav2-params and --localizer-cmd have had their say, then the geometry.
    let mut notes = Vec::new();
    for s in &scenarios {
        s.validate()?;
        notes.extend(s.localizer_notes());
    }
    crate::nav2::print_notes(&notes);
    let prepared = scenarios
        .iter()
        .map(prepare)
        .collect::<Result<Vec<_>, _>>()?;
    let stop = crate::signals::Stop::install()?;
    let results = (!a.no_write).then(|| {
        ResultsDir::new(
            &a.out,
            ResultsDirOptions {
                write_series: !a.no_series,
                write_logs: a.write_logs,
                write_mcap: a.mcap,
            },
        )
    });
    let mut opts = RunOptions {
        master_seed: a.seed,
        partition,
        partition_source,
        cancel: Some(stop.cancel.clone()),
        finished: match &results {
            Some(dir) if a.resume => dir.finished_runs(),
            _ => Vec::new(),
        },
        git_revision: None,
        record_particles: None,
    };
    if results.is_some() && a.replay != ReplayMode::None {
        opts.record_at_least(a.replay_particles);
    }
    if results.is_some() && a.mcap {
        opts.record_at_least(MAX_PUBLISHED_PARTICLES);
    }
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(j) = a.jobs {
        pool = pool.num_threads(j.max(1));
    }
    let pool = pool.build().context("starting worker threads")?;
    let progress;
    let bar: &dyn Reporter = if a.quiet {
        &Silent
    } else {
        progress = ProgressReporter::new();
        &progress
    };
    let replays = ReplayWriter::new(&a.out, a.replay, a.replay_particles);
    let mut reporters: Vec<&dyn Reporter> = vec![bar];
    if let Some(dir) = &results {
        // The directory first: a replay page links files it has written.
        reporters.push(dir);
        reporters.push(&replays);
    }
    let printer = ScorecardPrinter::new();
    if !a.quiet {
        reporters.push(&printer);
    }
    let started = std::time::Instant::now();
    let summary = pool.install(|| run(&prepared, &opts, &Reporters(reporters)));
    if let Some(dir) = results {
        dir.finish()?;
    }
    let (pages, errors) = replays.finish();
    if let Some(e) = errors.first() {
        anyhow::bail!(
            "writing replay pages failed ({} of them): {e}",
            errors.len()
        );
    }
    let out_dir = (!a.no_write).then(|| a.out.clone());
    if summary.interrupted {
        return Err(stop.interrupted(summary.runs.len(), out_dir).into());
    }
    let report = match (&out_dir, a.no_report) {
        (Some(out), false) => {
            let o = ReportOptions {
                png: a.png,
                ..ReportOptions::default()
            };
            Some(write_report(out, out, &o)?)
        }
        _ => None,
    };
    if !a.quiet {
        println!(
            "{} runs in {:.1} s (master seed {}, git {}){}",
            summary.runs.len(),
            started.elapsed().as_secs_f64(),
            summary.master_seed,
            summary.git_revision,
            if a.no_write {
                String::new()
            } else {
                format!("; results in {}", a.out.display())
            }
        );
        if !pages.is_empty() {
            println!(
                "{} replay pages (runs/<scenario>/<trial>/replay.html), e.g. {}",
                pages.len(),
                pages[0].display()
            );
        }
    }
    if let Some(r) = report {
        // Printed even with --quiet: it is the one thing to open.
        println!("report: {}", r.index.display());
    }
    let failed = scenarios::report::scorecard::simulation_failures(&summary);
    if !failed.is_empty() {
        eprint!("{failed}");
        if !a.allow_sim_failures {
            return Ok(Outcome::SimulationFailures(
                summary.simulation_failures().len(),
            ));
        }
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

/// Reads the two summaries `compare` is given, refusing two schema versions first: their
/// fields mean different things (the scores of one version are not the other's), so a
/// comparison across them would flag or hide changes the localizer did not make.
pub(crate) fn read_summaries_to_compare(base: &Path, new: &Path) -> Result<(Summary, Summary)> {
    let (bf, bt) = summary_text(base)?;
    let (nf, nt) = summary_text(new)?;
    if let (Ok(b), Ok(n)) = (
        Summary::schema_version_of(&bt),
        Summary::schema_version_of(&nt),
    ) && b != n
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
        Summary::from_json(&bt, &bf.display().to_string())?,
        Summary::from_json(&nt, &nf.display().to_string())?,
    ))
}

/// Copies the directory tree `from` into `to` (for `merge`: the parts' per-run files).
pub(crate) fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).with_context(|| format!("{}: cannot create", to.display()))?;
    for e in std::fs::read_dir(from).with_context(|| format!("{}: cannot read", from.display()))? {
        let e = e?;
        let dest = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_dir(&e.path(), &dest)?;
        } else {
            std::fs::copy(e.path(), &dest)
                .with_context(|| format!("{}: cannot copy", dest.display()))?;
        }
    }
    Ok(())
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
