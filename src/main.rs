//! `locbench`: the command line of the suite. Thin: every subcommand is a library call into
//! `scenarios`, `world` or `robots`; bad input exits non-zero with the library's message.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use scenarios::report::{Summary, Tolerances, compare, merge, scorecard};
use scenarios::runner::{Partition, ProgressReporter, Reporter, RunOptions, Silent, prepare, run};
use scenarios::spec::{
    LoadedScenario, apply_set, builtin_suite, expand_file_sweeps, load_file, parse_set,
};

/// Physics-simulated, end-to-end evaluation of 2D LiDAR localizers.
#[derive(Parser)]
#[command(name = "locbench", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run the built-in suite on the Apartment (the default command).
    Suite(RunArgs),
    /// Run scenario files.
    Run {
        /// Scenario YAML files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        #[command(flatten)]
        args: RunArgs,
    },
    /// Compare two summaries; exits 1 when NEW regressed beyond tolerance.
    Compare {
        /// Baseline: a summary.json or a results directory.
        baseline: PathBuf,
        /// New: a summary.json or a results directory.
        new: PathBuf,
        /// Allowed relative increase of the position RMSE.
        #[arg(long, default_value_t = 0.2)]
        rmse_tolerance: f64,
        /// Allowed relative increase of convergence and recovery times.
        #[arg(long, default_value_t = 0.5)]
        time_tolerance: f64,
        /// Allowed relative increase of the update time (not compared unless given).
        #[arg(long)]
        cost_tolerance: Option<f64>,
    },
    /// Merge the results of partitioned runs into one.
    Merge {
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        /// Part results directories (or their summary.json files).
        #[arg(required = true)]
        parts: Vec<PathBuf>,
    },
    /// Maps: export for ROS, render to PNG.
    Map {
        #[command(subcommand)]
        command: MapCommand,
    },
    /// Print the scan a LiDAR at a pose would take, as JSON.
    Scan {
        /// Sensor x, metres.
        #[arg(long, allow_hyphen_values = true)]
        x: f64,
        /// Sensor y, metres.
        #[arg(long, allow_hyphen_values = true)]
        y: f64,
        /// Sensor heading, radians.
        #[arg(long, allow_hyphen_values = true)]
        yaw: f64,
        /// `off` for a noise-free scan.
        #[arg(long, default_value = "on")]
        noise: String,
        /// Door state overrides, `ID=open|closed`.
        #[arg(long)]
        door: Vec<String>,
        /// People placed at random free spots.
        #[arg(long, default_value_t = 0)]
        people: usize,
        /// Seed for people and noise.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// A locbench map file or a ROS map_server YAML (default: the Apartment).
        #[arg(long)]
        map: Option<PathBuf>,
    },
    /// Robots: inspect what is derived from a URDF.
    Robot {
        #[command(subcommand)]
        command: RobotCommand,
    },
}

#[derive(Subcommand)]
enum MapCommand {
    /// Write the map in ROS map_server format (YAML + PGM).
    Export {
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        /// Cell size, metres.
        #[arg(long, default_value_t = 0.05)]
        resolution: f64,
        /// Door state overrides, `ID=open|closed`.
        #[arg(long)]
        door: Vec<String>,
        /// A locbench map file or a ROS map_server YAML (default: the Apartment).
        #[arg(long)]
        map: Option<PathBuf>,
    },
    /// Render a map to PNG.
    Show {
        /// Output PNG.
        #[arg(long)]
        out: PathBuf,
        /// Door state overrides, `ID=open|closed`.
        #[arg(long)]
        door: Vec<String>,
        /// A locbench map file or a ROS map_server YAML (default: the Apartment).
        #[arg(long)]
        map: Option<PathBuf>,
    },
}

#[derive(Subcommand)]
enum RobotCommand {
    /// Print wheel separation, radius, footprint, mass and laser mount derived from a URDF.
    Inspect {
        /// The URDF file (default: the built-in Rusty).
        file: Option<PathBuf>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Args, Clone)]
struct RunArgs {
    /// Master seed every random stream derives from.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Results directory.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Keep results in memory only (no results directory).
    #[arg(long)]
    no_write: bool,
    /// Skip per-run CSV and TUM files.
    #[arg(long)]
    no_series: bool,
    /// Also write each simulated sensor log (JSON) under `logs/`.
    #[arg(long)]
    write_logs: bool,
    /// Reuse finished runs found in the results directory.
    #[arg(long)]
    resume: bool,
    /// Worker threads (default: all cores).
    #[arg(long, short = 'j')]
    jobs: Option<usize>,
    /// Run a stable share `hash:M/N` of the simulations.
    #[arg(long)]
    partition: Option<String>,
    /// Parameter sweep `key=v1,v2,...` (repeatable), e.g. `mcl.max_particles=256,512`.
    #[arg(long = "set")]
    sets: Vec<String>,
    /// Override every scenario's trial count.
    #[arg(long)]
    trials: Option<u32>,
    /// Only scenarios whose name starts with one of these.
    #[arg(long)]
    only: Vec<String>,
    /// No progress bar and no scorecard (CI).
    #[arg(long, short = 'q')]
    quiet: bool,
}

impl Default for RunArgs {
    fn default() -> Self {
        RunArgs::parse_from::<[&str; 0], &str>([])
    }
}

impl RunArgs {
    fn parse_from<I: IntoIterator<Item = T>, T: Into<std::ffi::OsString> + Clone>(it: I) -> Self {
        #[derive(Parser)]
        struct Wrap {
            #[command(flatten)]
            a: RunArgs,
        }
        Wrap::parse_from(std::iter::once("locbench".into()).chain(it.into_iter().map(Into::into))).a
    }
}

fn run_scenarios(mut scenarios: Vec<LoadedScenario>, a: &RunArgs) -> Result<()> {
    if !a.only.is_empty() {
        scenarios.retain(|s| a.only.iter().any(|o| s.seed_name.starts_with(o.as_str())));
        if scenarios.is_empty() {
            bail!("--only {:?} matches no scenario", a.only);
        }
    }
    for s in &a.sets {
        let set = parse_set(s).map_err(anyhow::Error::msg)?;
        scenarios = apply_set(scenarios, &set).map_err(anyhow::Error::msg)?;
    }
    if let Some(n) = a.trials {
        if n == 0 {
            bail!("--trials must be at least 1");
        }
        for s in &mut scenarios {
            s.spec.trials.value = n;
        }
    }
    let partition = a
        .partition
        .as_deref()
        .map(Partition::parse)
        .transpose()
        .map_err(anyhow::Error::msg)?;
    // Everything is checked before anything runs.
    let prepared = scenarios
        .iter()
        .map(prepare)
        .collect::<Result<Vec<_>, _>>()?;
    let opts = RunOptions {
        master_seed: a.seed,
        partition,
        out_dir: (!a.no_write).then(|| a.out.clone()),
        resume: a.resume,
        write_series: !a.no_series,
        git_revision: None,
        write_logs: a.write_logs,
    };
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(j) = a.jobs {
        pool = pool.num_threads(j.max(1));
    }
    let pool = pool.build().context("starting worker threads")?;
    let progress;
    let reporter: &dyn Reporter = if a.quiet {
        &Silent
    } else {
        progress = ProgressReporter::new();
        &progress
    };
    let started = std::time::Instant::now();
    let summary = pool.install(|| run(&prepared, &opts, reporter))?;
    if !a.quiet {
        print!("{}", scorecard(&summary));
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
    }
    Ok(())
}

fn read_summary(p: &Path) -> Result<Summary> {
    let file = if p.is_dir() {
        p.join("summary.json")
    } else {
        p.to_path_buf()
    };
    let text = std::fs::read_to_string(&file)
        .with_context(|| format!("{}: cannot read", file.display()))?;
    Summary::from_json(&text, &file.display().to_string()).map_err(anyhow::Error::msg)
}

fn copy_dir(from: &Path, to: &Path) -> Result<()> {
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

/// Runs the command; errors are printed as one clear message (no backtrace) and exit 2,
/// `compare` regressions exit 1.
fn main() -> std::process::ExitCode {
    match real_main() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<()> {
    let cli = Cli::parse();
    match cli.command.unwrap_or(Command::Suite(RunArgs::default())) {
        Command::Suite(a) => run_scenarios(builtin_suite().map_err(anyhow::Error::msg)?, &a),
        Command::Run { files, args } => {
            let mut all = Vec::new();
            for f in &files {
                let sc = load_file(f)?;
                all.extend(expand_file_sweeps(sc).map_err(anyhow::Error::msg)?);
            }
            run_scenarios(all, &args)
        }
        Command::Compare {
            baseline,
            new,
            rmse_tolerance,
            time_tolerance,
            cost_tolerance,
        } => {
            let b = read_summary(&baseline)?;
            let n = read_summary(&new)?;
            let c = compare(
                &b,
                &n,
                &Tolerances {
                    rmse_share: rmse_tolerance,
                    time_share: time_tolerance,
                    cost_share: cost_tolerance,
                },
            );
            print!("{}", c.render());
            if !c.regressions.is_empty() {
                std::process::exit(1);
            }
            Ok(())
        }
        Command::Merge { out, parts } => {
            let summaries = parts
                .iter()
                .map(|p| read_summary(p))
                .collect::<Result<Vec<_>>>()?;
            let merged = merge(&summaries).map_err(anyhow::Error::msg)?;
            for p in &parts {
                let runs = if p.is_dir() {
                    p.join("runs")
                } else {
                    p.with_file_name("runs")
                };
                if runs.is_dir() {
                    copy_dir(&runs, &out.join("runs"))?;
                }
            }
            let path = out.join("summary.json");
            scenarios::report::files::write_atomic(&path, &serde_json::to_vec_pretty(&merged)?)
                .with_context(|| format!("{}: cannot write", path.display()))?;
            println!(
                "merged {} parts, {} runs into {}",
                parts.len(),
                merged.runs.len(),
                path.display()
            );
            Ok(())
        }
        Command::Map {
            command:
                MapCommand::Export {
                    out,
                    resolution,
                    door,
                    map,
                },
        } => {
            let doors = world::commands::parse_door_overrides(&door)?;
            let (yaml, pgm) =
                world::commands::map_export(map.as_deref(), &out, resolution, &doors)?;
            println!("{}\n{}", yaml.display(), pgm.display());
            Ok(())
        }
        Command::Map {
            command: MapCommand::Show { out, door, map },
        } => {
            let doors = world::commands::parse_door_overrides(&door)?;
            world::commands::map_show(map.as_deref(), &out, &doors)?;
            println!("{}", out.display());
            Ok(())
        }
        Command::Scan {
            x,
            y,
            yaw,
            noise,
            door,
            people,
            seed,
            map,
        } => {
            if noise != "on" && noise != "off" {
                bail!("--noise {noise:?}: expected on or off");
            }
            let doors = world::commands::parse_door_overrides(&door)?;
            let s = world::commands::scan(&world::commands::ScanRequest {
                map,
                pose: world::Pose2::new(x, y, yaw),
                noise: noise == "on",
                doors,
                people,
                seed,
            })?;
            println!("{}", s.to_json());
            Ok(())
        }
        Command::Robot {
            command: RobotCommand::Inspect { file, json },
        } => {
            let model = match &file {
                Some(f) => robots::RobotModel::from_urdf_file(f, &robots::UrdfOptions::default())?,
                None => robots::RobotModel::rusty(),
            };
            let report = robots::inspect::report(&model);
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                println!("{report}");
            }
            Ok(())
        }
    }
}
