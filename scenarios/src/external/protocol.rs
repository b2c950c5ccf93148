//! The external-localizer protocol, version [`PROTOCOL_VERSION`]: one JSON object per line on
//! the process's stdin (from the harness) and stdout (from the localizer), tagged by `type`.
//! `docs/EXTERNAL_PROTOCOL.md` documents every message with its JSON schema; a test checks
//! these types against those schemas.
//!
//! Frames: `odom` poses are in the odom frame, estimates in the map frame, the laser mount in
//! the robot's base frame. Units: metres and radians. JSON has no infinity, so a beam with no
//! return (ROS `+inf`) is `null`.

use serde::{Deserialize, Serialize};

/// The protocol version this harness speaks; a process answering `hello` with another one is
/// refused.
pub const PROTOCOL_VERSION: u32 = 1;

/// A planar pose: metres and radians (counter-clockwise, REP-103).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseMsg {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians.
    pub yaw: f64,
}

/// Which run the process serves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunMsg {
    /// Scenario variant.
    pub scenario: String,
    /// Trial index (0-based).
    pub trial: u32,
    /// The localizer's label in this run.
    pub localizer: String,
}

/// The LiDAR's pose on the robot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MountMsg {
    /// Sensor origin in the base frame, metres.
    pub x: f64,
    /// Sensor origin in the base frame, metres.
    pub y: f64,
    /// Heading of the sensor's zero bearing in the base frame, radians.
    pub yaw: f64,
    /// True when the sensor is mounted upside down: a bearing `b` then points at `yaw - b`.
    pub inverted: bool,
}

/// A scan in `sensor_msgs/LaserScan` conventions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScanMsg {
    /// Bearing of the first beam in the sensor frame, radians.
    pub angle_min: f64,
    /// Bearing step between beams, radians.
    pub angle_increment: f64,
    /// Minimum valid range, metres.
    pub range_min: f64,
    /// Maximum range, metres.
    pub range_max: f64,
    /// Ranges, metres; `null` = no return (`+inf` in ROS).
    pub ranges: Vec<Option<f32>>,
}

/// How the localizer starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum InitMsg {
    /// Global localization: the pose is unknown.
    Global,
    /// Tracking: a Gaussian in the map frame.
    Tracking {
        /// The mean.
        mean: PoseMsg,
        /// Row-major 3x3 covariance over (x, y, yaw), m^2 and rad^2.
        covariance: [f64; 9],
    },
    /// Exactly these hypotheses with equal weights, `[x, y, yaw]` each (a localizer that
    /// cannot represent them answers `error`).
    Particles {
        /// The hypotheses.
        poses: Vec<[f64; 3]>,
    },
}

/// A message from the harness to the localizer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ToLocalizer {
    /// The first message; answered by [`FromLocalizer::Hello`].
    Hello {
        /// [`PROTOCOL_VERSION`].
        protocol_version: u32,
        /// The run.
        run: RunMsg,
        /// A seed for the localizer's random stream (derived from the run's key).
        seed: u64,
    },
    /// The map the localizer is given, written as ROS `map_server` files; answered by
    /// [`FromLocalizer::Ready`].
    Map {
        /// Absolute path of the map YAML.
        yaml: String,
        /// Absolute path of the PGM image beside it.
        image: String,
        /// Cell size, metres.
        resolution: f64,
        /// Lower-left corner of the map `[x, y, yaw]` (yaw always 0).
        origin: [f64; 3],
        /// Columns.
        width: usize,
        /// Rows.
        height: usize,
        /// The LiDAR's mount on the robot.
        laser_mount: MountMsg,
    },
    /// Reset the belief; answered by `ready` or `error`.
    Init(InitMsg),
    /// One scan instant; answered by `estimate` or `none` with the same `seq`.
    Tick {
        /// 0, 1, 2, ... for the ticks of the run.
        seq: u64,
        /// Simulated time of the scan, seconds since the start.
        stamp: f64,
        /// The encoders' odometry pose (odom frame) at the scan.
        odom: PoseMsg,
        /// The scan.
        scan: ScanMsg,
        /// Whether the harness wants the particles in the answer (for plots).
        want_particles: bool,
    },
    /// The run is over; the process should exit (it is killed after a grace period).
    Bye,
}

/// A message from the localizer to the harness.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum FromLocalizer {
    /// The answer to `hello`.
    Hello {
        /// The protocol version the process speaks.
        protocol_version: u32,
        /// The localizer's own name.
        name: String,
        /// The localizer's own version.
        #[serde(default)]
        version: String,
    },
    /// The answer to `map` and `init`.
    Ready,
    /// The answer to a tick: the estimate in the map frame, valid at that tick's odometry
    /// pose (the last correction composed with the odometry since, as map->odom does in ROS).
    Estimate {
        /// The tick answered.
        seq: u64,
        /// The pose, map frame.
        pose: PoseMsg,
        /// Row-major 3x3 covariance over (x, y, yaw), if known.
        #[serde(default)]
        covariance: Option<[f64; 9]>,
        /// Share of the belief behind the estimate, in [0, 1] (default 1).
        #[serde(default)]
        mass: Option<f64>,
        /// The localizer's own "I am lost" signal.
        #[serde(default)]
        lost: Option<bool>,
        /// Whether this tick ran a measurement update (default true); cost figures count
        /// correcting ticks only.
        #[serde(default)]
        corrected: Option<bool>,
        /// Number of hypotheses held, if the localizer has such a notion.
        #[serde(default)]
        particle_count: Option<usize>,
        /// Weighted hypotheses `[x, y, yaw, weight]`, for plots (when asked for).
        #[serde(default)]
        particles: Option<Vec<[f64; 4]>>,
    },
    /// The answer to a tick when the localizer has no estimate yet.
    None {
        /// The tick answered.
        seq: u64,
    },
    /// The localizer cannot go on (or refuses an `init`): the run is scored as its failure.
    Error {
        /// Why.
        message: String,
    },
}

impl FromLocalizer {
    /// The message's `type` tag, for error messages.
    pub fn tag(&self) -> &'static str {
        match self {
            FromLocalizer::Hello { .. } => "hello",
            FromLocalizer::Ready => "ready",
            FromLocalizer::Estimate { .. } => "estimate",
            FromLocalizer::None { .. } => "none",
            FromLocalizer::Error { .. } => "error",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_have_the_documented_shape() {
        let t = ToLocalizer::Tick {
            seq: 3,
            stamp: 0.3,
            odom: PoseMsg {
                x: 1.0,
                y: 2.0,
                yaw: 0.5,
            },
            scan: ScanMsg {
                angle_min: -1.0,
                angle_increment: 0.5,
                range_min: 0.1,
                range_max: 12.0,
                ranges: vec![Some(1.5), None],
            },
            want_particles: false,
        };
        let j = serde_json::to_string(&t).unwrap();
        assert!(
            j.starts_with(r#"{"type":"tick","seq":3,"stamp":0.3,"#),
            "{j}"
        );
        assert!(j.contains(r#""ranges":[1.5,null]"#), "{j}");
        let init = serde_json::to_string(&ToLocalizer::Init(InitMsg::Global)).unwrap();
        assert_eq!(init, r#"{"type":"init","mode":"global"}"#);
        let back: FromLocalizer = serde_json::from_str(
            r#"{"type":"estimate","seq":3,"pose":{"x":1,"y":2,"yaw":0.5},"lost":true}"#,
        )
        .unwrap();
        assert!(matches!(
            back,
            FromLocalizer::Estimate {
                seq: 3,
                lost: Some(true),
                ..
            }
        ));
        // Unknown keys are refused: a typo must not pass silently.
        assert!(
            serde_json::from_str::<FromLocalizer>(r#"{"type":"none","seq":1,"sqe":2}"#).is_err()
        );
    }
}
