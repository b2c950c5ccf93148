//! Reading a localizer's trajectory from a file produced elsewhere: a TUM file, an MCAP file,
//! a rosbag2 sqlite3 file (`.db3`), or a rosbag2 directory (its `metadata.yaml` names the
//! storage and the files). From a bag the topic is chosen: by default `/amcl_pose` (Nav2
//! AMCL's `geometry_msgs/PoseWithCovarianceStamped`; `PoseStamped` and `Odometry` topics are
//! read the same way); `/tf` takes the `map` -> `odom` transforms, to be composed with
//! odometry. When the default `/amcl_pose` is absent but `/tf` carries `map` -> `odom`, that is
//! used, and [`ReadTrajectory::from`] says so.

use std::path::Path;

use serde::Deserialize;

use super::decode::{pose_stream, transforms};
use super::error::{Location, TrajectoryError};
use super::mcap_file::read_mcap;
use super::raw::RawBag;
use super::sqlite::read_db3;
use super::tum::read_tum;
use super::types::{EstimateSource, ReadTrajectory};

/// The topic read when none is given.
pub const DEFAULT_TOPIC: &str = "/amcl_pose";

#[derive(Deserialize)]
struct Metadata {
    rosbag2_bagfile_information: Info,
}

#[derive(Deserialize)]
struct Info {
    storage_identifier: String,
    relative_file_paths: Vec<String>,
}

fn bag_files(dir: &Path) -> Result<Vec<std::path::PathBuf>, TrajectoryError> {
    let meta = dir.join("metadata.yaml");
    let text = std::fs::read_to_string(&meta).map_err(|e| {
        TrajectoryError::at(
            &meta,
            Location::File,
            format!("cannot read (a rosbag2 directory has one): {e}"),
        )
    })?;
    let m: Metadata = serde_saphyr::from_str(&text).map_err(|e| {
        TrajectoryError::at(
            &meta,
            Location::Field("rosbag2_bagfile_information".into()),
            format!("expected storage_identifier and relative_file_paths: {e}"),
        )
    })?;
    let info = m.rosbag2_bagfile_information;
    if info.storage_identifier != "mcap" && info.storage_identifier != "sqlite3" {
        return Err(TrajectoryError::at(
            &meta,
            Location::Field("rosbag2_bagfile_information.storage_identifier".into()),
            format!("`{}`, expected mcap or sqlite3", info.storage_identifier),
        ));
    }
    if info.relative_file_paths.is_empty() {
        return Err(TrajectoryError::at(
            &meta,
            Location::Field("rosbag2_bagfile_information.relative_file_paths".into()),
            "empty, expected at least one file",
        ));
    }
    Ok(info
        .relative_file_paths
        .iter()
        .map(|f| dir.join(f))
        .collect())
}

fn read_bag_file(file: &Path, wanted: &[&str]) -> Result<RawBag, TrajectoryError> {
    match file.extension().and_then(|e| e.to_str()) {
        Some("mcap") => read_mcap(file, wanted),
        Some("db3") => read_db3(file, wanted),
        _ => Err(TrajectoryError::at(
            file,
            Location::File,
            "expected a .mcap or .db3 bag file",
        )),
    }
}

/// Reads the trajectory in `path`: TUM unless it is a directory, `.mcap` or `.db3`.
/// `topic` only applies to bags (default [`DEFAULT_TOPIC`]).
pub fn read_trajectory(
    path: &Path,
    topic: Option<&str>,
) -> Result<ReadTrajectory, TrajectoryError> {
    let ext = path.extension().and_then(|e| e.to_str());
    let files = if path.is_dir() {
        bag_files(path)?
    } else if matches!(ext, Some("mcap") | Some("db3")) {
        vec![path.to_path_buf()]
    } else {
        return Ok(ReadTrajectory {
            source: EstimateSource::Poses(read_tum(path)?),
            from: "TUM".into(),
        });
    };
    let want = topic.unwrap_or(DEFAULT_TOPIC);
    let wanted = [want, "/tf", "/odom"];
    let mut bag = RawBag::default();
    for f in &files {
        bag.extend(read_bag_file(f, &wanted)?);
    }
    // Errors below name the bag as the user gave it.
    let has_map_odom =
        |bag: &RawBag| -> Result<bool, TrajectoryError> {
            Ok(bag.type_of("/tf").is_some()
                && !transforms(bag, "/tf", "map", "odom", path)?.is_empty())
        };
    if want == "/tf" || (topic.is_none() && bag.type_of(want).is_none() && has_map_odom(&bag)?) {
        let map_to_odom = transforms(&bag, "/tf", "map", "odom", path)?;
        if map_to_odom.is_empty() {
            return Err(TrajectoryError::at(
                path,
                Location::File,
                "no map -> odom transform on /tf",
            ));
        }
        let odom = match bag.type_of("/odom") {
            Some(_) => Some(pose_stream(&bag, "/odom", path)?).filter(|o| !o.is_empty()),
            None => None,
        };
        let from = if want == "/tf" {
            "/tf".to_string()
        } else {
            format!("/tf (no {want} in the bag)")
        };
        return Ok(ReadTrajectory {
            source: EstimateSource::MapToOdom { map_to_odom, odom },
            from,
        });
    }
    if bag.type_of(want).is_none() {
        let names: Vec<&str> = bag.topics.iter().map(|(t, _)| t.as_str()).collect();
        return Err(TrajectoryError::at(
            path,
            Location::File,
            format!("no topic {want} (topics: {})", names.join(", ")),
        ));
    }
    let poses = pose_stream(&bag, want, path)?;
    if poses.is_empty() {
        return Err(TrajectoryError::at(
            path,
            Location::File,
            format!("topic {want} has no messages"),
        ));
    }
    Ok(ReadTrajectory {
        source: EstimateSource::Poses(poses),
        from: want.to_string(),
    })
}
