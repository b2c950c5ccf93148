//! The sensor log: everything a localizer may see (odometry poses, scans, the sensor mount,
//! the map it is given) next to what only the scorer may see (truth, events), recorded once
//! per (scenario, seed) and replayed identically to every localizer.

use std::sync::Arc;

use localizers::{Initialization, LaserScan, OccupancyGrid, Pose2, SensorMount};
use serde::{Deserialize, Serialize};

/// Something that happened in the world, for the scorer and the CSV (localizers never see it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "event")]
pub enum LogEvent {
    /// The robot was teleported (the kidnap); the encoders did not notice.
    Kidnap {
        /// Where it was (map frame).
        from: Pose2,
        /// Where it was put.
        to: Pose2,
    },
    /// A door opened or closed.
    Door {
        /// Door id.
        id: String,
        /// New state.
        open: bool,
    },
    /// A person entered.
    PersonAppeared {
        /// Their name.
        name: String,
    },
    /// A person left.
    PersonLeft {
        /// Their name.
        name: String,
    },
    /// The LiDAR started returning garbage for `duration_s` seconds.
    LidarGlitch {
        /// How long, seconds.
        duration_s: f64,
    },
}

impl LogEvent {
    /// A short description for the CSV (`kidnap to (x y yaw)`, `door room_b closed`, ...).
    pub fn describe(&self) -> String {
        match self {
            LogEvent::Kidnap { to, .. } => {
                format!("kidnap to ({:.2} {:.2} {:.3})", to.x, to.y, to.theta)
            }
            LogEvent::Door { id, open } => {
                format!("door {id} {}", if *open { "open" } else { "closed" })
            }
            LogEvent::PersonAppeared { name } => format!("person {name} appears"),
            LogEvent::PersonLeft { name } => format!("person {name} leaves"),
            LogEvent::LidarGlitch { duration_s } => format!("lidar glitch {duration_s} s"),
        }
    }
}

/// One scan instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tick {
    /// Simulated time, seconds since the start.
    pub t: f64,
    /// The encoders' odometry pose (odom frame) at the scan.
    pub odom_pose: Pose2,
    /// The scan.
    pub scan: LaserScan,
    /// The robot base's true pose (map frame) at the scan.
    pub true_pose: Pose2,
    /// Events since the previous tick.
    pub events: Vec<LogEvent>,
}

/// How a localizer starts on this log.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum StartBelief {
    /// Through [`localizers::Localizer::initialize`].
    Init(Initialization),
    /// Through [`localizers::Localizer::initialize_particles`] (the twin rooms' mirrored pairs).
    Particles(Vec<Pose2>),
}

/// A recorded run of the world, shared read-only by every localizer of a (scenario, seed).
#[derive(Debug, Clone)]
pub struct SensorLog {
    /// Scenario (variant) name.
    pub scenario: String,
    /// Trial index.
    pub trial: u32,
    /// The LiDAR's mount on the robot.
    pub mount: SensorMount,
    /// The map the localizers are given.
    pub map: Arc<OccupancyGrid>,
    /// The initial belief.
    pub start: StartBelief,
    /// Time of the kidnap, seconds, for a kidnapped task.
    pub kidnap_t: Option<f64>,
    /// The ticks, in time order.
    pub ticks: Vec<Tick>,
    /// Physics steps simulated.
    pub physics_steps: u64,
    /// The world as it looked at each tick (doors, people, footprint), for replay pages only.
    pub scene: crate::scene::Scene,
}

impl SensorLog {
    /// The events before each tick, described for the CSV.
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

    /// The log as JSON (everything but the map): for `--write-logs`, to replay or plot
    /// elsewhere.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "scenario": self.scenario,
            "trial": self.trial,
            "mount": self.mount,
            "start": self.start,
            "kidnap_t": self.kidnap_t,
            "physics_steps": self.physics_steps,
            "ticks": self.ticks,
        })
    }
}
