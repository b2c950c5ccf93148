//! `runs/<scenario>/<trial>/trial.json`: what scoring a trajectory produced elsewhere needs
//! from a simulated trial, written by the runner next to the trial's localizer runs: the task
//! and its criterion, the kidnap time, and per tick the time, the odometry pose, the true pose
//! and the world's events. (Scans and the map are in the bag, `--mcap`, or the JSON log,
//! `--write-logs`.)

use std::path::{Path, PathBuf};

use localizers::Pose2;
use serde::{Deserialize, Serialize};

use crate::log::{LogEvent, SensorLog};
use crate::scoring::LocalizedCriterion;
use crate::spec::TaskKind;

/// The version of `trial.json` this build writes and reads.
pub const TRIAL_SCHEMA_VERSION: u32 = 1;

/// The file name inside a trial's directory.
pub const TRIAL_FILE: &str = "trial.json";

/// One tick of a trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialTick {
    /// Simulated time, seconds (the ROS time of the bag's messages of this tick).
    pub t: f64,
    /// The encoders' odometry pose (`odom` frame).
    pub odom_pose: Pose2,
    /// The base's true pose (`map` frame).
    pub true_pose: Pose2,
    /// Events just before this tick.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<LogEvent>,
}

/// The contents of `trial.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// [`TRIAL_SCHEMA_VERSION`].
    pub schema_version: u32,
    /// Scenario variant name.
    pub scenario: String,
    /// Trial index.
    pub trial: u32,
    /// The task (tracking, global, kidnapped).
    pub task: TaskKind,
    /// When the robot was kidnapped, seconds (kidnapped task).
    pub kidnap_t: Option<f64>,
    /// What counts as localized.
    pub criterion: LocalizedCriterion,
    /// The ticks, in time order.
    pub ticks: Vec<TrialTick>,
}

/// Why a `trial.json` could not be read.
#[derive(Debug, thiserror::Error)]
pub enum TrialError {
    /// Missing or unreadable.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// Not a trial record of this version.
    #[error("{path}:{line}:{column}: {what}")]
    Malformed {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What was expected.
        what: String,
    },
}

impl TrialRecord {
    /// The record of a simulated log.
    pub fn of(log: &SensorLog, task: TaskKind, criterion: LocalizedCriterion) -> TrialRecord {
        TrialRecord {
            schema_version: TRIAL_SCHEMA_VERSION,
            scenario: log.scenario.clone(),
            trial: log.trial,
            task,
            kidnap_t: log.kidnap_t,
            criterion,
            ticks: log
                .ticks
                .iter()
                .map(|k| TrialTick {
                    t: k.t,
                    odom_pose: k.odom_pose,
                    true_pose: k.true_pose,
                    events: k.events.clone(),
                })
                .collect(),
        }
    }

    /// The events of each tick, described as the time series CSV has them.
    pub fn event_descriptions(&self) -> Vec<String> {
        self.ticks
            .iter()
            .map(|t| {
                t.events
                    .iter()
                    .map(LogEvent::describe)
                    .collect::<Vec<_>>()
                    .join(";")
            })
            .collect()
    }

    /// Reads `path`, refusing another schema version.
    pub fn read(path: &Path) -> Result<TrialRecord, TrialError> {
        let text = std::fs::read_to_string(path).map_err(|source| TrialError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let r: TrialRecord = serde_json::from_str(&text).map_err(|e| TrialError::Malformed {
            path: path.to_path_buf(),
            line: e.line(),
            column: e.column(),
            what: format!("not a locbench trial record: {e}"),
        })?;
        if r.schema_version != TRIAL_SCHEMA_VERSION {
            return Err(TrialError::Malformed {
                path: path.to_path_buf(),
                line: 1,
                column: 1,
                what: format!(
                    "schema_version {}, this locbench reads {TRIAL_SCHEMA_VERSION}",
                    r.schema_version
                ),
            });
        }
        Ok(r)
    }
}
