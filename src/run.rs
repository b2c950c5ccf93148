//! Running scenarios from the command line: the command line's options applied to the
//! scenarios, everything checked before anything runs, the run with its reporters, and what
//! is printed after it.

use anyhow::{Context, Result, bail};
use scenarios::events::{Reporter, Reporters, Silent};
use scenarios::external::ExternalSpec;
use scenarios::report::{
    ProgressReporter, ResultsDir, ResultsDirOptions, ScorecardPrinter, Summary,
};
use scenarios::rosbag::MAX_PUBLISHED_PARTICLES;
use scenarios::runner::{Prepared, RunOptions, prepare, run};
use scenarios::spec::{LoadedScenario, LocalizerEntry, apply_set, is_valid_label, parse_set};
use scenarios::suite::add_localizers;
use scenarios::visual::report::{ReportOptions, write_report};
use scenarios::visual::{ReplayMode, ReplayWriter};

use crate::cli::RunArgs;
use crate::outcome::Outcome;

/// Filters, sweeps and runs `scenarios` with the command line's options, then prints the
/// scorecard (and writes the results directory unless `--no-write`).
pub(crate) fn run_scenarios(scenarios: Vec<LoadedScenario>, a: &RunArgs) -> Result<Outcome> {
    let scenarios = apply_command_line(scenarios, a)?;
    let resolved = crate::partition::resolve(a.partition.as_deref(), a.partition_count)?;
    if !a.quiet
        && let Some((p, source)) = &resolved
    {
        eprintln!("partition {p} ({}: {:?})", source.scheme, source.variables);
    }
    let (partition, partition_source) = resolved.unzip();
    let prepared = check_and_prepare(&scenarios)?;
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
    let started = std::time::Instant::now();
    let replays = ReplayWriter::new(&a.out, a.replay, a.replay_particles);
    let summary = run_with_reporters(&prepared, &opts, a, results.as_ref(), &replays)?;
    if let Some(dir) = results {
        dir.finish()?;
    }
    let (pages, errors) = replays.finish();
    if let Some(e) = errors.first() {
        bail!(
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
        print_footer(&summary, a, started.elapsed().as_secs_f64(), &pages);
    }
    if let Some(r) = report {
        // Printed even with --quiet: it is the one thing to open.
        println!("report: {}", r.index.display());
    }
    Ok(outcome_of(&summary, a))
}

/// `--nav2-params`, `--only`, `--set`, `--localizer-cmd` and `--trials`, in that order.
fn apply_command_line(
    mut scenarios: Vec<LoadedScenario>,
    a: &RunArgs,
) -> Result<Vec<LoadedScenario>> {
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
        add_localizer_cmd(&mut scenarios, line, &a.localizer_name)?;
    }
    if let Some(n) = a.trials {
        if n == 0 {
            bail!("--trials must be at least 1");
        }
        for s in &mut scenarios {
            s.spec.set_trials(n);
        }
    }
    Ok(scenarios)
}

/// `--localizer-cmd LINE`: the process as one more localizer of every scenario, refused now
/// if its program cannot be found.
fn add_localizer_cmd(scenarios: &mut [LoadedScenario], line: &str, name: &str) -> Result<()> {
    let spec = ExternalSpec::new(
        ExternalSpec::split_command_line(line)
            .map_err(|e| anyhow::anyhow!("--localizer-cmd: {e}"))?,
    );
    spec.resolve_program()
        .map_err(|e| anyhow::anyhow!("--localizer-cmd: cannot start {e}"))?;
    let entry = LocalizerEntry::external(name, spec);
    if !is_valid_label(&entry.name) {
        bail!(
            "--localizer-name {:?}: expected a label of letters, digits, `_`, `-`, `.`",
            entry.name
        );
    }
    for s in scenarios {
        add_localizers(s, std::slice::from_ref(&entry), false)?;
    }
    Ok(())
}

/// Everything is checked before anything runs: the values again, now that `--set`,
/// `--nav2-params` and `--localizer-cmd` have had their say, then the geometry.
fn check_and_prepare(scenarios: &[LoadedScenario]) -> Result<Vec<Prepared>> {
    let mut notes = Vec::new();
    for s in scenarios {
        s.validate()?;
        notes.extend(s.localizer_notes());
    }
    crate::nav2::print_notes(&notes);
    Ok(scenarios
        .iter()
        .map(prepare)
        .collect::<Result<Vec<_>, _>>()?)
}

/// Runs on `--jobs` threads with the reporters the options ask for: the progress bar, the
/// results directory and the replay pages when writing, the scorecard unless `--quiet`.
fn run_with_reporters(
    prepared: &[Prepared],
    opts: &RunOptions,
    a: &RunArgs,
    results: Option<&ResultsDir>,
    replays: &ReplayWriter,
) -> Result<Summary> {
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
    let mut reporters: Vec<&dyn Reporter> = vec![bar];
    if let Some(dir) = results {
        // The directory first: a replay page links files it has written.
        reporters.push(dir);
        reporters.push(replays);
    }
    let printer = ScorecardPrinter::new();
    if !a.quiet {
        reporters.push(&printer);
    }
    Ok(pool.install(|| run(prepared, opts, &Reporters(reporters))))
}

/// The line after the scorecard: how many runs, how long, which seed and revision, where.
fn print_footer(summary: &Summary, a: &RunArgs, seconds: f64, pages: &[std::path::PathBuf]) {
    println!(
        "{} runs in {seconds:.1} s (master seed {}, git {}){}",
        summary.runs.len(),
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

/// Success, or the trials that could not be simulated (listed on stderr) unless
/// `--allow-sim-failures`.
fn outcome_of(summary: &Summary, a: &RunArgs) -> Outcome {
    let failed = scenarios::report::scorecard::simulation_failures(summary);
    if failed.is_empty() {
        return Outcome::Success;
    }
    eprint!("{failed}");
    if a.allow_sim_failures {
        Outcome::Success
    } else {
        Outcome::SimulationFailures(summary.simulation_failures().len())
    }
}

/// `locbench matrix DIR`: the real-material matrix of a fixtures folder. Prints each map's
/// structure, the robots, and what is not run with the reason, then runs the rest.
pub(crate) fn run_matrix(fixtures: &std::path::Path, a: &RunArgs) -> Result<Outcome> {
    let m = scenarios::real_material::real_material(fixtures, a.trials.unwrap_or(4));
    if m.maps.is_empty() || m.robots.is_empty() {
        bail!(
            "{}: no map_server map under maps/ or no URDF under urdf/ loads",
            fixtures.display()
        );
    }
    for (name, r) in &m.maps {
        let note = if r.has_structure() {
            ""
        } else {
            " (too open to demand tracking)"
        };
        eprintln!(
            "map {name}: median {:.0}% of beams return within {} m{note}",
            100.0 * r.median_share,
            r.range_m
        );
    }
    eprintln!("robots: {}", m.robots.join(", "));
    for s in &m.skipped {
        eprintln!("not run: {}: {}", s.file.display(), s.reason);
    }
    run_scenarios(m.scenarios, a)
}
