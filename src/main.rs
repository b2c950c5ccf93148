//! `locbench`: the command line of the suite. Thin: every subcommand is a library call into
//! `scenarios`, `world` or `robots` (`commands.rs`, `run.rs`, `merge.rs`); how each ends maps
//! to an exit code in one place (`outcome.rs`).

mod cli;
mod commands;
mod merge;
mod nav2;
mod outcome;
mod partition;
mod run;
mod signals;

use anyhow::Result;
use clap::Parser;
use scenarios::spec::{builtin_all, builtin_suite, expand_file_sweeps, load_file_noted};

use cli::{Cli, Command, MapCommand, RobotCommand, RunArgs};
use outcome::Outcome;

/// Runs the command and exits with its outcome's code (see `outcome.rs`): errors are printed
/// as one clear message, without a backtrace.
fn main() -> std::process::ExitCode {
    outcome::exit_code(real_main())
}

fn real_main() -> Result<Outcome> {
    let cli = Cli::parse();
    match cli.command.unwrap_or(Command::Suite(RunArgs::default())) {
        // `--only` also chooses from the sets beside the default suite (`chapter`).
        Command::Suite(a) => {
            let all = if a.only.is_empty() {
                builtin_suite()?
            } else {
                builtin_all()?
            };
            run::run_scenarios(all, &a)
        }
        Command::Run { files, args } => {
            let mut all = Vec::new();
            let mut notes = Vec::new();
            for f in &files {
                let (sc, n) = load_file_noted(f)?;
                notes.extend(n);
                all.extend(expand_file_sweeps(sc)?);
            }
            nav2::print_notes(&notes);
            run::run_scenarios(all, &args)
        }
        Command::Matrix { fixtures, args } => run::run_matrix(&fixtures, &args),
        Command::Compare(a) => commands::compare_command(&a),
        Command::Report { results, out, png } => commands::report_command(&results, out, png),
        Command::Merge {
            out,
            parts,
            allow_mixed,
        } => merge::merge_command(&out, &parts, allow_mixed).map(|()| Outcome::Success),
        Command::Map { command } => match command {
            MapCommand::Export {
                out,
                resolution,
                door,
                map,
                map_image_dir,
            } => commands::map_export(world::commands::ExportRequest {
                map,
                image_dir: map_image_dir,
                out_dir: out,
                resolution,
                doors: door,
            }),
            MapCommand::Show {
                out,
                door,
                map,
                map_image_dir,
            } => commands::map_show(map.as_deref(), map_image_dir.as_deref(), &out, &door),
        },
        Command::Scan(a) => commands::scan_command(a),
        Command::Score {
            run_dir,
            estimate,
            topic,
            name,
        } => commands::score_command(&run_dir, &estimate, topic.as_deref(), &name),
        Command::Robot {
            command: RobotCommand::Inspect(a),
        } => commands::robot_inspect(&a),
    }
}
