//! A sensor log (and the localizers' tracks) as a rosbag2 directory: `metadata.yaml` plus one
//! MCAP file, which `ros2 bag info` and `ros2 bag play` accept.
//!
//! Time: ROS time is the simulated time, `0 + t` (no epoch offset), so a message's header
//! stamp in seconds is the `t` of `truth.tum` and `timeseries.csv`. Play with `--clock` (or
//! rely on the recorded `/clock`) and `use_sim_time: true`.
//!
//! Frames: `map` -> `odom` is left to the localizer under test; `odom` -> `base_link` is the
//! encoders' odometry (`/tf` and `/odom`); `base_link` -> `laser` is the URDF's mount
//! (`/tf_static`, roll = pi for an upside-down LiDAR, so its clockwise scan is right for ROS
//! tools). `/ground_truth` is the base's true pose in `map`.

use std::path::Path;

use localizers::{CellState, Pose2};

use super::encode::{BagFile, TopicId};
use super::error::RosbagError;
use super::messages::{
    Clock, Covariance6, Header, LaserScan, MapMetaData, OccupancyGrid, Odometry, Pose, PoseStamped,
    PoseWithCovariance, Quaternion, TfMessage, Time, Transform, TransformStamped, Twist,
    TwistWithCovariance, Vector3,
};
use super::metadata::{Durability, metadata_yaml};
use super::names::localizer_topics;
use super::overlays::{estimate_msg, event_markers, particle_msg};
use super::track::Track;
use crate::log::SensorLog;

/// The frames of a locbench bag.
pub const MAP_FRAME: &str = "map";
/// The odometry frame.
pub const ODOM_FRAME: &str = "odom";
/// The robot base frame.
pub const BASE_FRAME: &str = "base_link";
/// The LiDAR frame.
pub const LASER_FRAME: &str = "laser";

fn header(t: f64, frame: &str) -> Header {
    Header {
        stamp: Time::from_secs(t),
        frame_id: frame.to_string(),
    }
}

fn ns(t: f64) -> i64 {
    Time::from_secs(t).nanos()
}

fn v3(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3 { x, y, z }
}

/// `base_link` -> `laser` as the URDF mounts it: yaw, then roll = pi when inverted.
pub fn mount_rotation(yaw: f64, inverted: bool) -> Quaternion {
    if inverted {
        // q_yaw * q_roll(pi) = (cos(yaw/2), sin(yaw/2), 0, 0) as (x, y, z, w).
        let (s, c) = (yaw / 2.0).sin_cos();
        Quaternion {
            x: c,
            y: s,
            z: 0.0,
            w: 0.0,
        }
    } else {
        Quaternion::from_yaw(yaw)
    }
}

/// The map as `nav_msgs/OccupancyGrid` (0 free, 100 occupied, -1 unknown).
pub fn occupancy_grid(map: &localizers::OccupancyGrid, t: f64) -> OccupancyGrid {
    let o = map.origin();
    OccupancyGrid {
        header: header(t, MAP_FRAME),
        info: MapMetaData {
            map_load_time: Time::from_secs(t),
            resolution: map.resolution() as f32,
            width: map.width() as u32,
            height: map.height() as u32,
            origin: Pose::planar(o.x, o.y, o.theta),
        },
        data: map
            .cells()
            .iter()
            .map(|c| match c {
                CellState::Free => 0,
                CellState::Occupied => 100,
                CellState::Unknown => -1,
            })
            .collect(),
    }
}

fn odometry(t: f64, pose: &Pose2, twist: Twist) -> Odometry {
    Odometry {
        header: header(t, ODOM_FRAME),
        child_frame_id: BASE_FRAME.to_string(),
        pose: PoseWithCovariance {
            pose: Pose::planar(pose.x, pose.y, pose.theta),
            covariance: Covariance6([0.0; 36]),
        },
        twist: TwistWithCovariance {
            twist,
            covariance: Covariance6([0.0; 36]),
        },
    }
}

/// The body-frame velocity between two odometry poses `dt` apart (zero for dt <= 0).
fn twist_between(prev: &Pose2, cur: &Pose2, dt: f64) -> Twist {
    if dt <= 0.0 {
        return Twist {
            linear: v3(0.0, 0.0, 0.0),
            angular: v3(0.0, 0.0, 0.0),
        };
    }
    let d = prev.inverse().compose(cur);
    Twist {
        linear: v3(d.x / dt, d.y / dt, 0.0),
        angular: v3(0.0, 0.0, d.theta / dt),
    }
}

fn laser_scan(t: f64, s: &localizers::LaserScan, scan_time: f64) -> LaserScan {
    let n = s.ranges.len();
    LaserScan {
        header: header(t, LASER_FRAME),
        angle_min: s.angle_min as f32,
        angle_max: s.bearing(n.saturating_sub(1)) as f32,
        angle_increment: s.angle_increment as f32,
        time_increment: 0.0,
        scan_time: scan_time as f32,
        range_min: s.range_min as f32,
        range_max: s.range_max as f32,
        ranges: s.ranges.clone(),
        intensities: Vec::new(),
    }
}

/// Writes `log` and `tracks` as the rosbag2 directory `dir` (created; an existing
/// `metadata.yaml` there is replaced). The MCAP file is `<dir name>_0.mcap`. Each track must
/// have one step per tick.
pub fn write_rosbag2(dir: &Path, log: &SensorLog, tracks: &[Track]) -> Result<(), RosbagError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source: std::io::Error| RosbagError::Io { path, source }
    };
    for tr in tracks {
        if tr.steps.len() != log.ticks.len() {
            return Err(RosbagError::TrackLength {
                path: dir.to_path_buf(),
                name: tr.name.clone(),
                expected: log.ticks.len(),
                got: tr.steps.len(),
            });
        }
    }
    let names = localizer_topics(dir, tracks)?;
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let stem = dir.file_name().and_then(|n| n.to_str()).unwrap_or("bag");
    let file_name = format!("{stem}_0.mcap");
    let mcap_path = dir.join(&file_name);
    let mut bag = BagFile::create(&mcap_path)?;
    let topics = Topics::open(&mut bag, &names)?;
    write_static(&mut bag, &topics, log)?;
    let mut marker_id = 0;
    for i in 0..log.ticks.len() {
        write_tick(&mut bag, &topics, log, tracks, i, &mut marker_id)?;
    }
    let (topics, first, last) = bag.finish()?;
    let yaml = metadata_yaml(&file_name, first, last, &topics);
    let meta = dir.join("metadata.yaml");
    crate::report::files::write_atomic(&meta, yaml.as_bytes()).map_err(io(&meta))
}

/// The bag's topics, opened in the order `ros2 bag info` lists them.
struct Topics {
    clock: TopicId,
    tf: TopicId,
    tf_static: TopicId,
    map: TopicId,
    odom: TopicId,
    scan: TopicId,
    truth: TopicId,
    events: TopicId,
    /// Each track's estimate and particle topics.
    tracks: Vec<(TopicId, TopicId)>,
}

impl Topics {
    fn open(bag: &mut BagFile, names: &[(String, String)]) -> Result<Topics, RosbagError> {
        use Durability::{TransientLocal, Volatile};
        let clock = bag.topic("/clock", "rosgraph_msgs/msg/Clock", Volatile)?;
        let tf = bag.topic("/tf", "tf2_msgs/msg/TFMessage", Volatile)?;
        let tf_static = bag.topic("/tf_static", "tf2_msgs/msg/TFMessage", TransientLocal)?;
        let map = bag.topic("/map", "nav_msgs/msg/OccupancyGrid", TransientLocal)?;
        let odom = bag.topic("/odom", "nav_msgs/msg/Odometry", Volatile)?;
        let scan = bag.topic("/scan", "sensor_msgs/msg/LaserScan", Volatile)?;
        let truth = bag.topic("/ground_truth", "geometry_msgs/msg/PoseStamped", Volatile)?;
        let events = bag.topic(
            "/locbench/events",
            "visualization_msgs/msg/MarkerArray",
            Volatile,
        )?;
        let mut track_topics = Vec::new();
        for (pose, particles) in names {
            let p = bag.topic(
                pose,
                "geometry_msgs/msg/PoseWithCovarianceStamped",
                Volatile,
            )?;
            let c = bag.topic(particles, "geometry_msgs/msg/PoseArray", Volatile)?;
            track_topics.push((p, c));
        }
        Ok(Topics {
            clock,
            tf,
            tf_static,
            map,
            odom,
            scan,
            truth,
            events,
            tracks: track_topics,
        })
    }
}

/// The laser's mount on `/tf_static` and the map on `/map`, both at the first tick.
fn write_static(bag: &mut BagFile, topics: &Topics, log: &SensorLog) -> Result<(), RosbagError> {
    let t0 = log.ticks.first().map_or(0.0, |k| k.t);
    let m = log.mount;
    let mount_tf = TfMessage {
        transforms: vec![TransformStamped {
            header: header(t0, BASE_FRAME),
            child_frame_id: LASER_FRAME.to_string(),
            transform: Transform {
                translation: v3(m.pose.x, m.pose.y, 0.0),
                rotation: mount_rotation(m.pose.theta, m.inverted),
            },
        }],
    };
    bag.write(topics.tf_static, ns(t0), &mount_tf)?;
    bag.write(topics.map, ns(t0), &occupancy_grid(&log.map, t0))?;
    Ok(())
}

/// Tick `i`: the clock, odom -> base_link, the odometry, the scan, the ground truth, the
/// events since the last tick, and each track's estimate and particles.
fn write_tick(
    bag: &mut BagFile,
    topics: &Topics,
    log: &SensorLog,
    tracks: &[Track],
    i: usize,
    marker_id: &mut i32,
) -> Result<(), RosbagError> {
    let tick = &log.ticks[i];
    let (t, at) = (tick.t, ns(tick.t));
    let prev = i.checked_sub(1).map(|j| &log.ticks[j]);
    let dt = prev.map_or(0.0, |p| t - p.t);
    let o = tick.odom_pose;
    bag.write(
        topics.clock,
        at,
        &Clock {
            clock: Time::from_secs(t),
        },
    )?;
    let odom_tf = TransformStamped {
        header: header(t, ODOM_FRAME),
        child_frame_id: BASE_FRAME.to_string(),
        transform: Transform {
            translation: v3(o.x, o.y, 0.0),
            rotation: Quaternion::from_yaw(o.theta),
        },
    };
    bag.write(
        topics.tf,
        at,
        &TfMessage {
            transforms: vec![odom_tf],
        },
    )?;
    let twist = prev.map_or(twist_between(&o, &o, 0.0), |p| {
        twist_between(&p.odom_pose, &o, dt)
    });
    bag.write(topics.odom, at, &odometry(t, &o, twist))?;
    let scan_time = if dt > 0.0 { dt } else { 0.1 };
    bag.write(topics.scan, at, &laser_scan(t, &tick.scan, scan_time))?;
    let p = tick.true_pose;
    let gt = PoseStamped {
        header: header(t, MAP_FRAME),
        pose: Pose::planar(p.x, p.y, p.theta),
    };
    bag.write(topics.truth, at, &gt)?;
    if !tick.events.is_empty() {
        let arr = event_markers(t, &tick.true_pose, &tick.events, marker_id);
        bag.write(topics.events, at, &arr)?;
    }
    for (tr, (pose_topic, cloud_topic)) in tracks.iter().zip(&topics.tracks) {
        let step = &tr.steps[i];
        if let Some(e) = &step.estimate {
            bag.write(*pose_topic, at, &estimate_msg(t, e))?;
        }
        if let Some(ps) = &step.particles {
            bag.write(*cloud_topic, at, &particle_msg(t, ps))?;
        }
    }
    Ok(())
}
