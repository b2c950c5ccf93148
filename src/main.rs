//! `locbench`: the command line of the suite. Thin: every subcommand is a library call into
//! `scenarios`, `world` or `robots`; bad input exits non-zero with the library's message.

mod cli;
mod merge;
mod nav2;
mod partition;
mod run;
mod signals;

use anyhow::{Result, bail};
use clap::Parser;
use scenarios::report::{Tolerances, compare};
use scenarios::spec::{builtin_all, builtin_suite, expand_file_sweeps, load_file_noted};

use cli::{Cli, Command, MapCommand, RobotCommand, RunArgs};
use run::{read_summaries_to_compare, run_scenarios};

/// Runs the command; errors are printed as one clear message (no backtrace) and exit 2,
/// `compare` regressions exit 1, a run stopped by SIGTERM / SIGINT 143 / 130.
fn main() -> std::process::ExitCode {
    match real_main() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            if let Some(i) = e.downcast_ref::<signals::Interrupted>() {
                eprintln!("{i}");
                return std::process::ExitCode::from(i.code);
            }
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<()> {
    let cli = Cli::parse();
    match cli.command.unwrap_or(Command::Suite(RunArgs::default())) {
        // `--only` also chooses from the sets beside the default suite (`chapter`).
        Command::Suite(a) => {
            let all = if a.only.is_empty() {
                builtin_suite()
            } else {
                builtin_all()
            };
            run_scenarios(all.map_err(anyhow::Error::msg)?, &a)
        }
        Command::Run { files, args } => {
            let mut all = Vec::new();
            let mut notes = Vec::new();
            for f in &files {
                let (sc, n) = load_file_noted(f)?;
                notes.extend(n);
                all.extend(expand_file_sweeps(sc).map_err(anyhow::Error::msg)?);
            }
            nav2::print_notes(&notes);
            run_scenarios(all, &args)
        }
        Command::Compare {
            baseline,
            new,
            tolerances,
            rmse_tolerance,
            time_tolerance,
            cost_tolerance,
            html,
        } => {
            let mut t = match &tolerances {
                Some(f) => Tolerances::from_yaml_file(f)?,
                None => Tolerances::default(),
            };
            t.rmse_share = rmse_tolerance.unwrap_or(t.rmse_share);
            t.time_share = time_tolerance.unwrap_or(t.time_share);
            t.cost_share = cost_tolerance.or(t.cost_share);
            t.validate()
                .map_err(|e| anyhow::anyhow!("tolerances: {e}"))?;
            let (b, n) = read_summaries_to_compare(&baseline, &new)?;
            let c = compare(&b, &n, &t);
            print!("{}", c.render());
            if let Some(file) = &html {
                scenarios::visual::report::write_compare_page(&b, &n, &c, file)?;
                println!("comparison page: {}", file.display());
            }
            if !c.regressions.is_empty() {
                std::process::exit(1);
            }
            Ok(())
        }
        Command::Report { results, out, png } => {
            let out = out.unwrap_or_else(|| results.clone());
            let r = scenarios::visual::report::write_report(
                &results,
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
            Ok(())
        }
        Command::Merge {
            out,
            parts,
            allow_mixed,
        } => merge::merge_command(&out, &parts, allow_mixed),
        Command::Map {
            command:
                MapCommand::Export {
                    out,
                    resolution,
                    door,
                    map,
                },
        } => {
            let (yaml, pgm) = world::commands::map_export(map.as_deref(), &out, resolution, &door)?;
            println!("{}\n{}", yaml.display(), pgm.display());
            Ok(())
        }
        Command::Map {
            command: MapCommand::Show { out, door, map },
        } => {
            world::commands::map_show(map.as_deref(), &out, &door)?;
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
            let s = world::commands::scan(&world::commands::ScanRequest {
                map,
                pose: world::Pose2::new(x, y, yaw),
                noise: noise == "on",
                doors: door,
                people,
                seed,
            })?;
            println!("{}", s.to_json());
            Ok(())
        }
        Command::Score {
            run_dir,
            estimate,
            topic,
            name,
        } => {
            let s =
                scenarios::imported::score_external(&run_dir, &estimate, topic.as_deref(), &name)?;
            println!("{}", run::describe_scored(&s));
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
