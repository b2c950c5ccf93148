//! The command line's grammar (clap): subcommands and the shared run options.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

/// Physics-simulated, end-to-end evaluation of 2D LiDAR localizers.
#[derive(Parser)]
#[command(name = "locbench", version, about)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands; none given means `suite`.
#[derive(Subcommand)]
pub(crate) enum Command {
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
    /// Run the real-material matrix: a short tracking and a short kidnapped scenario for
    /// every map_server map (`maps/**/*.yaml`) and every URDF (`urdf/*.urdf`) of a folder; what
    /// does not load is listed with the reason.
    Matrix {
        /// The folder holding `maps/` and `urdf/` (e.g. `../shared/fixtures`).
        fixtures: PathBuf,
        #[command(flatten)]
        args: RunArgs,
    },
    /// Compare two summaries; exits 1 when NEW regressed beyond tolerance.
    Compare(CompareArgs),
    /// Write the report page `index.html` (and `plots/`) of a results directory.
    Report {
        /// The results directory (as `suite --out` writes it).
        results: PathBuf,
        /// Where to write `index.html` and `plots/` (default: the results directory).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Also write every chart as PNG beside its SVG.
        #[arg(long)]
        png: bool,
    },
    /// Merge the results of partitioned runs into one, after checking that every part 1..N
    /// of one job is there.
    Merge {
        /// Output directory (not one of the parts, nor inside one).
        #[arg(long)]
        out: PathBuf,
        /// Part results directories (or their summary.json files), or one directory holding
        /// the part directories.
        #[arg(required = true)]
        parts: Vec<PathBuf>,
        /// Merge parts run at different git revisions (recorded as "mixed").
        #[arg(long)]
        allow_mixed: bool,
    },
    /// Maps: export for ROS, render to PNG.
    Map {
        #[command(subcommand)]
        command: MapCommand,
    },
    /// Print the scan a LiDAR at a pose would take, as JSON.
    Scan(ScanArgs),
    /// Score a trajectory produced elsewhere (TUM, MCAP, .db3 or a rosbag2 directory)
    /// against a trial's truth; it joins the results like any other localizer.
    Score {
        /// The trial directory (`results/runs/<scenario>/<trial>`), or a results directory
        /// holding one trial.
        run_dir: PathBuf,
        /// The trajectory file or bag.
        #[arg(long)]
        estimate: PathBuf,
        /// The bag topic (default `/amcl_pose`; `/tf` for map -> odom).
        #[arg(long)]
        topic: Option<String>,
        /// The localizer label its results get.
        #[arg(long, default_value = "external")]
        name: String,
    },
    /// Robots: inspect what is derived from a URDF.
    Robot {
        #[command(subcommand)]
        command: RobotCommand,
    },
}

/// `locbench compare BASELINE NEW`.
#[derive(Args)]
pub(crate) struct CompareArgs {
    /// Baseline: a summary.json or a results directory.
    pub baseline: PathBuf,
    /// New: a summary.json or a results directory.
    pub new: PathBuf,
    /// Tolerances from a YAML file (`rmse_share`, `rmse_floor_m`, `time_share`,
    /// `time_floor_s`, `false_alarm_share`, `false_alarm_floor_per_min`, `cost_share`,
    /// `alpha`); the flags below override it.
    #[arg(long, value_name = "FILE.yaml")]
    pub tolerances: Option<PathBuf>,
    /// Allowed relative increase of the position RMSE (default 0.2).
    #[arg(long)]
    pub rmse_tolerance: Option<f64>,
    /// Allowed relative increase of convergence, recovery and detection times (default
    /// 0.5).
    #[arg(long)]
    pub time_tolerance: Option<f64>,
    /// Allowed relative increase of the update time (not compared unless given).
    #[arg(long)]
    pub cost_tolerance: Option<f64>,
    /// Also write the comparison as an HTML page: both side by side, regressions marked.
    #[arg(long, value_name = "FILE.html")]
    pub html: Option<PathBuf>,
}

/// `locbench scan`.
#[derive(Args)]
pub(crate) struct ScanArgs {
    /// Sensor x, metres.
    #[arg(long, allow_hyphen_values = true)]
    pub x: f64,
    /// Sensor y, metres.
    #[arg(long, allow_hyphen_values = true)]
    pub y: f64,
    /// Sensor heading, radians.
    #[arg(long, allow_hyphen_values = true)]
    pub yaw: f64,
    /// `off` for a noise-free scan.
    #[arg(long, default_value = "on")]
    pub noise: String,
    /// Door state overrides, `ID=open|closed`.
    #[arg(long, value_name = "ID=open|closed", value_parser = door_override)]
    pub door: Vec<(String, bool)>,
    /// People placed at random free spots.
    #[arg(long, default_value_t = 0)]
    pub people: usize,
    /// Seed for people and noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A locbench map file or a ROS map_server YAML (default: the Apartment).
    #[arg(long)]
    pub map: Option<PathBuf>,
    /// Read a ROS map's image from DIR (the file name its YAML gives) instead of the path the
    /// YAML names.
    #[arg(long, value_name = "DIR")]
    pub map_image_dir: Option<PathBuf>,
}

/// `locbench map ...`.
#[derive(Subcommand)]
pub(crate) enum MapCommand {
    /// Write the map in ROS map_server format (YAML + PGM).
    Export {
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        /// Cell size, metres (default: an imported map's own, else 0.05). A map imported at
        /// another cell size is resampled: a cell is occupied if any source cell in it is,
        /// else free if most are, else unknown; the files are then named NAME_<R>m.
        #[arg(long)]
        resolution: Option<f64>,
        /// Door state overrides, `ID=open|closed`.
        #[arg(long, value_name = "ID=open|closed", value_parser = door_override)]
        door: Vec<(String, bool)>,
        /// A locbench map file or a ROS map_server YAML (default: the Apartment).
        #[arg(long)]
        map: Option<PathBuf>,
        /// Read a ROS map's image from DIR (the file name its YAML gives) instead of the path
        /// the YAML names (map_saver often writes absolute paths of another machine).
        #[arg(long, value_name = "DIR")]
        map_image_dir: Option<PathBuf>,
    },
    /// Render a map to PNG.
    Show {
        /// Output PNG.
        #[arg(long)]
        out: PathBuf,
        /// Door state overrides, `ID=open|closed`.
        #[arg(long, value_name = "ID=open|closed", value_parser = door_override)]
        door: Vec<(String, bool)>,
        /// A locbench map file or a ROS map_server YAML (default: the Apartment).
        #[arg(long)]
        map: Option<PathBuf>,
        /// Read a ROS map's image from DIR (the file name its YAML gives) instead of the path
        /// the YAML names (map_saver often writes absolute paths of another machine).
        #[arg(long, value_name = "DIR")]
        map_image_dir: Option<PathBuf>,
    },
}

/// `locbench robot ...`.
#[derive(Subcommand)]
pub(crate) enum RobotCommand {
    /// Print wheel separation, radius, footprint, mass and laser mount derived from a URDF,
    /// and where each came from (urdf, option or fallback).
    Inspect(InspectArgs),
}

/// `locbench robot inspect`'s file and overrides (the same as a scenario's `robot:` block).
#[derive(Args)]
pub(crate) struct InspectArgs {
    /// The URDF file (default: the built-in Rusty).
    pub file: Option<PathBuf>,
    /// Print JSON (errors too, on stderr).
    #[arg(long)]
    pub json: bool,
    /// The laser link, when the URDF has several (a scenario's `laser_link:`).
    #[arg(long, value_name = "NAME")]
    pub laser_link: Option<String>,
    /// The two drive joints, left first (a scenario's `drive_joints: [LEFT, RIGHT]`).
    #[arg(long, value_name = "LEFT,RIGHT", value_parser = joint_pair)]
    pub drive_joints: Option<(String, String)>,
    /// A circular footprint of this radius, m (a scenario's `footprint_radius_m:`).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub footprint_radius: Option<f64>,
    /// Every drive wheel's radius, m (a scenario's `wheel_radius_m:`).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub wheel_radius: Option<f64>,
    /// Distance between the left and right wheels, m (a scenario's `wheel_separation_m:`).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub wheel_separation: Option<f64>,
}

/// `LEFT,RIGHT` into its two joint names.
fn joint_pair(s: &str) -> Result<(String, String), String> {
    match s.split_once(',') {
        Some((l, r)) if !l.trim().is_empty() && !r.trim().is_empty() && !r.contains(',') => {
            Ok((l.trim().to_string(), r.trim().to_string()))
        }
        _ => Err(format!(
            "{s:?}: expected two joint names separated by a comma, left first (LEFT,RIGHT)"
        )),
    }
}

/// Options shared by `suite` and `run`.
#[derive(Args, Clone)]
pub(crate) struct RunArgs {
    /// Master seed every random stream derives from.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Results directory.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Keep results in memory only (no results directory).
    #[arg(long)]
    pub no_write: bool,
    /// Skip per-run CSV and TUM files.
    #[arg(long)]
    pub no_series: bool,
    /// Also write each simulated sensor log (JSON) under `logs/`.
    #[arg(long)]
    pub write_logs: bool,
    /// Also write each trial as a ROS 2 bag (MCAP) under `runs/<scenario>/<trial>/bag/`.
    #[arg(long)]
    pub mcap: bool,
    /// Reuse finished runs found in the results directory.
    #[arg(long)]
    pub resume: bool,
    /// Which trials get a replay page `runs/<scenario>/<trial>/replay.html`: `failed` (a
    /// trial where any localizer's run did not succeed), `all` or `none`.
    #[arg(long, default_value = "failed", value_name = "none|failed|all")]
    pub replay: scenarios::visual::ReplayMode,
    /// Particles per localizer per frame kept on replay pages.
    #[arg(long, default_value_t = scenarios::visual::DEFAULT_REPLAY_PARTICLES)]
    pub replay_particles: usize,
    /// Exit 0 even when some trial's world could not be simulated (such trials are always
    /// left out of the scores; without this flag the run ends with exit code 2 naming them).
    #[arg(long)]
    pub allow_sim_failures: bool,
    /// Do not write the report page `index.html` at the end.
    #[arg(long)]
    pub no_report: bool,
    /// Also write the report's charts as PNG beside their SVG files.
    #[arg(long)]
    pub png: bool,
    /// Worker threads (default: all cores).
    #[arg(long, short = 'j')]
    pub jobs: Option<usize>,
    /// Run a stable share `hash:M/N` of the simulations, or `env`: the share the scheduler's
    /// array variables say (Slurm, Kubernetes Indexed Job, AWS Batch, GitLab `parallel:`).
    #[arg(long)]
    pub partition: Option<String>,
    /// With `--partition env`: the number of parts, for schedulers that do not export it
    /// (Kubernetes: the Job's `spec.completions`).
    #[arg(long)]
    pub partition_count: Option<u32>,
    /// Parameter sweep `key=v1,v2,...` (repeatable), e.g. `mcl.max_particles=256,512`.
    #[arg(long = "set")]
    pub sets: Vec<String>,
    /// Override every scenario's trial count.
    #[arg(long)]
    pub trials: Option<u32>,
    /// Only scenarios whose name starts with one of these.
    #[arg(long)]
    pub only: Vec<String>,
    /// Add an external localizer process to every scenario, e.g. `"python3 my_loc.py --flag"`
    /// (split like a shell; it speaks the protocol in docs/EXTERNAL_PROTOCOL.md).
    #[arg(long)]
    pub localizer_cmd: Option<String>,
    /// The label of the `--localizer-cmd` localizer in results.
    #[arg(long, default_value = "external", requires = "localizer_cmd")]
    pub localizer_name: String,
    /// No progress bar and no scorecard (CI).
    #[arg(long, short = 'q')]
    pub quiet: bool,
    /// Also run, in every scenario, an AMCL localizer named `nav2` configured from this Nav2
    /// parameter file (its `amcl: ros__parameters:` section; keys without effect here are
    /// printed as notes).
    #[arg(long, value_name = "NAV2_PARAMS_YAML")]
    pub nav2_params: Option<PathBuf>,
}

/// Parses a `--door` value, `ID=open` or `ID=closed`, into the door's id and whether it is
/// open.
fn door_override(value: &str) -> Result<(String, bool), String> {
    match value.split_once('=') {
        Some((id, "open")) if !id.is_empty() => Ok((id.to_string(), true)),
        Some((id, "closed")) if !id.is_empty() => Ok((id.to_string(), false)),
        _ => Err("expected ID=open or ID=closed".into()),
    }
}

impl Default for RunArgs {
    fn default() -> Self {
        RunArgs::parse_from::<[&str; 0], &str>([])
    }
}

impl RunArgs {
    /// Parses run options alone (the defaults of `suite` with no arguments).
    pub(crate) fn parse_from<I: IntoIterator<Item = T>, T: Into<std::ffi::OsString> + Clone>(
        it: I,
    ) -> Self {
        #[derive(Parser)]
        struct Wrap {
            #[command(flatten)]
            a: RunArgs,
        }
        Wrap::parse_from(std::iter::once("locbench".into()).chain(it.into_iter().map(Into::into))).a
    }
}

#[cfg(test)]
mod tests {
    use clap::Parser;

    use super::{Cli, Command, ScanArgs, door_override};

    #[test]
    fn door_arguments_parse_and_bad_ones_are_refused() {
        assert_eq!(door_override("room_b=closed"), Ok(("room_b".into(), false)));
        assert_eq!(door_override("x=open"), Ok(("x".into(), true)));
        for bad in ["room_b=ajar", "=open", "room_b", "a=b=open"] {
            assert!(door_override(bad).is_err(), "{bad}");
        }
        let cli = Cli::try_parse_from([
            "locbench",
            "scan",
            "--x",
            "6",
            "--y",
            "4.75",
            "--yaw",
            "0",
            "--door",
            "room_b=closed",
            "--door",
            "x=open",
        ])
        .unwrap();
        let Some(Command::Scan(ScanArgs { door, .. })) = cli.command else {
            panic!("not a scan");
        };
        assert_eq!(
            door,
            vec![("room_b".to_string(), false), ("x".to_string(), true)]
        );
        assert!(
            Cli::try_parse_from(["locbench", "map", "show", "--out", "a.png", "--door", "q"])
                .is_err()
        );
    }
}
