//! Reading bags back, and malformed bags reported at their offset, row or field.

use std::path::{Path, PathBuf};

use super::error::Location;
use super::mcap_file::parse_mcap;
use super::source::read_trajectory;
use super::sqlite::read_db3;
use super::types::EstimateSource;
use crate::rosbag::encode::{BagFile, to_cdr};
use crate::rosbag::messages::{
    Covariance6, Header, Pose, PoseWithCovariance, PoseWithCovarianceStamped, Time,
};
use crate::rosbag::metadata::Durability;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("locbench-traj-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn amcl_pose(t: f64, x: f64) -> PoseWithCovarianceStamped {
    PoseWithCovarianceStamped {
        header: Header {
            stamp: Time::from_secs(t),
            frame_id: "map".into(),
        },
        pose: PoseWithCovariance {
            pose: Pose::planar(x, 2.0, 0.5),
            covariance: Covariance6([0.0; 36]),
        },
    }
}

/// An MCAP with three `/amcl_pose` messages and, when `bad`, one payload of the wrong type.
fn bag(dir: &Path, bad: bool) -> PathBuf {
    let path = dir.join("est.mcap");
    let mut b = BagFile::create(&path).unwrap();
    let topic = "geometry_msgs/msg/PoseWithCovarianceStamped";
    let p = b.topic("/amcl_pose", topic, Durability::Volatile).unwrap();
    for i in 0..3 {
        let t = 0.1 * (i + 1) as f64;
        if bad && i == 2 {
            b.write(p, Time::from_secs(t).nanos(), &Time::from_secs(t))
                .unwrap();
        } else {
            b.write(p, Time::from_secs(t).nanos(), &amcl_pose(t, i as f64))
                .unwrap();
        }
    }
    b.finish().unwrap();
    path
}

#[test]
fn mcap_poses_read_back_at_their_stamps() {
    let d = tmp("ok");
    let r = read_trajectory(&bag(&d, false), None).unwrap();
    assert_eq!(r.from, "/amcl_pose");
    let EstimateSource::Poses(ps) = r.source else {
        panic!("poses")
    };
    assert_eq!(ps.len(), 3);
    assert_eq!((ps[2].t, ps[2].pose.x, ps[2].pose.y), (0.3, 2.0, 2.0));
    assert!((ps[2].pose.theta - 0.5).abs() < 1e-15);
    let e = read_trajectory(&bag(&d, false), Some("/pose")).unwrap_err();
    assert!(
        e.to_string()
            .contains("no topic /pose (topics: /amcl_pose)"),
        "{e}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn malformed_mcap_names_the_offset() {
    let d = tmp("bad");
    let path = bag(&d, false);
    let bytes = std::fs::read(&path).unwrap();
    let f = Path::new("x.mcap");
    let mut b = bytes.clone();
    b[1] = b'X';
    let e = parse_mcap(&b, f, &["/amcl_pose"]).unwrap_err();
    assert_eq!(e.location, Location::Offset(0));
    assert!(
        e.to_string()
            .starts_with("x.mcap: at byte offset 0: not an MCAP file"),
        "{e}"
    );
    // The first record (the header, at offset 8) claims more bytes than the file has.
    let mut b = bytes.clone();
    b[9..17].copy_from_slice(&(1u64 << 40).to_le_bytes());
    let e = parse_mcap(&b, f, &["/amcl_pose"]).unwrap_err();
    assert_eq!(e.location, Location::Offset(8));
    assert!(e.what.contains("claims 1099511627776 bytes"), "{e}");
    // Cut short: the walk stops at the record it cannot finish.
    let e = parse_mcap(&bytes[..bytes.len() - 20], f, &["/amcl_pose"]).unwrap_err();
    assert!(
        matches!(e.location, Location::Offset(o) if o > 8 && o < bytes.len() as u64),
        "{e}"
    );
    // A payload that is not a PoseWithCovarianceStamped: named at its chunk's offset.
    let e = read_trajectory(&bag(&d, true), None).unwrap_err();
    assert!(matches!(e.location, Location::Offset(_)), "{e}");
    assert!(
        e.what
            .starts_with("/amcl_pose (geometry_msgs/msg/PoseWithCovarianceStamped): CDR:"),
        "{e}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn sqlite_bag_reads_and_names_the_bad_row() {
    let d = tmp("db3");
    let path = d.join("bag_0.db3");
    let db = rusqlite::Connection::open(&path).unwrap();
    db.execute_batch(
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, \
         serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);
         CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, \
         timestamp INTEGER NOT NULL, data BLOB NOT NULL);
         INSERT INTO topics VALUES (1, '/amcl_pose', 'geometry_msgs/msg/PoseWithCovarianceStamped', 'cdr', '');",
    )
    .unwrap();
    let good = to_cdr(&amcl_pose(0.5, 4.0)).unwrap();
    db.execute("INSERT INTO messages VALUES (1, 1, 500000000, ?1)", [&good])
        .unwrap();
    drop(db);
    std::fs::write(
        d.join("metadata.yaml"),
        "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n  relative_file_paths:\n    - bag_0.db3\n",
    )
    .unwrap();
    let r = read_trajectory(&d, None).unwrap();
    assert_eq!(
        r.source,
        EstimateSource::Poses(vec![crate::trajectory::StampedPose {
            t: 0.5,
            pose: localizers::Pose2::new(4.0, 2.0, Pose::planar(0.0, 0.0, 0.5).orientation.yaw()),
        }])
    );
    let db = rusqlite::Connection::open(&path).unwrap();
    db.execute(
        "INSERT INTO messages VALUES (2, 1, 600000000, ?1)",
        [&good[..10]],
    )
    .unwrap();
    drop(db);
    let e = read_trajectory(&d, None).unwrap_err();
    assert_eq!(e.location, Location::Row(2), "{e}");
    assert_eq!(read_db3(&path, &[]).unwrap().topics.len(), 1);
    std::fs::write(
        d.join("metadata.yaml"),
        "rosbag2_bagfile_information:\n  storage_identifier: rosbag_v1\n  relative_file_paths: [a]\n",
    )
    .unwrap();
    let e = read_trajectory(&d, None).unwrap_err();
    assert!(
        e.to_string().contains(
            "metadata.yaml: field `rosbag2_bagfile_information.storage_identifier`: `rosbag_v1`"
        ),
        "{e}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}
